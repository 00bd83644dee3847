grove_library(plan grove::reward grove::env)
