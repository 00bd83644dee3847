# The renderer: engine state -> pixels through one OpenGL 3.3 core path (window or OSMesa).
grove_library(render grove::sim grove::reward PkgConfig::OSMESA assimp::assimp ${OpenCV_LIBS})
