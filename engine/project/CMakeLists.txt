grove_library(project grove::env PkgConfig::TOMLPP nlohmann_json::nlohmann_json)
