grove_library(sim grove::model PkgConfig::ODE Threads::Threads)
# ode_normalization_keeps() must round exactly as ODE's own (baseline x86-64, no FMA) build
# does, also when someone builds with -march=native.
set_source_files_properties(ode_quaternion.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
