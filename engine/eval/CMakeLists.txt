grove_library(eval grove::reward)
