# The planar quadrotor (the PVTOL without its arm): pure math, Eigen only, no I/O.
target_sources(aerocosim_models PRIVATE model.cpp)
