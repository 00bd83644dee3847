grove_library(learn TORCH grove::reward grove::env)
