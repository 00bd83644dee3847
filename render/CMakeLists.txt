# The renderer: engine state -> pixels through one OpenGL 3.3 core path (window or OSMesa).
# Jobs composed from it (the render batch, trajectory videos) live in app/media/.
# GL functions are loaded at run time through the context (render/gl_api.h): no libGL link.
# engine/sim is linked for its trajectory CSV format only; from engine/reward only the
# header-only FrameSource seam is used, so LibTorch never reaches the renderer.
grove_library(render grove::sim PkgConfig::OSMESA assimp::assimp ${OpenCV_LIBS}
              nlohmann_json::nlohmann_json)
target_include_directories(grove_render PUBLIC ${OpenCV_INCLUDE_DIRS})
