# reward_distance needs nothing; add deps here as other metrics land.
grove_library(eval)
