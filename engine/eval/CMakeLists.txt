# Metrics over runs and models (reward distance, matrix score, rating sessions, skill checks).
grove_library(eval grove::reward)
