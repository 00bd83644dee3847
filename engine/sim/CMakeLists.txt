grove_library(sim grove::model PkgConfig::ODE Threads::Threads)
