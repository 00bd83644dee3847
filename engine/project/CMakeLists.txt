grove_library(project grove::learn grove::plan grove::eval grove::pose grove::reward grove::env PkgConfig::TOMLPP nlohmann_json::nlohmann_json)
