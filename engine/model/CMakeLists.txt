grove_library(model PkgConfig::TINYXML2 assimp::assimp PkgConfig::EIGEN3)
