grove_library(env grove::sim)
