# The renderer: engine state -> pixels through one OpenGL 3.3 core path (window or OSMesa).
# GL functions are loaded at run time through the context (render/gl_api.h): no libGL link.
# From engine/reward and engine/sim only header-only seams (FrameSource, the body-state
# layout) are used, so neither (nor LibTorch) is linked here.
grove_library(render grove::model PkgConfig::OSMESA PkgConfig::TOMLPP assimp::assimp ${OpenCV_LIBS}
              nlohmann_json::nlohmann_json)
target_include_directories(grove_render PUBLIC ${OpenCV_INCLUDE_DIRS})
