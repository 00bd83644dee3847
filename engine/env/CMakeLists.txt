grove_library(env grove::sim nlohmann_json::nlohmann_json)
