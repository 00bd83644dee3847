grove_library(track grove::robot grove::env grove::learn)
