grove_library(model PkgConfig::TINYXML2 assimp::assimp PkgConfig::EIGEN3 nlohmann_json::nlohmann_json)
