grove_library(reward TORCH grove::env nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)
