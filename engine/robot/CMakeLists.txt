grove_library(robot TORCH grove::sim grove::model)
