grove_library(plan grove::env)
