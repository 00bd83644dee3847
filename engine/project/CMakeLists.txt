grove_library(project grove::learn grove::plan grove::eval PkgConfig::TOMLPP nlohmann_json::nlohmann_json)
