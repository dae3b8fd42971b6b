# Integrators of any first-order system: SUNDIALS (CVODE) behind one adapter, and the plant's
# own fixed-step explicit Runge-Kutta with ARKODE's tables.
add_library(aerocosim_integrators explicit_tableaus.cpp fixed_step_rk.cpp ode_integrator.cpp)
target_include_directories(aerocosim_integrators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_integrators PUBLIC aerocosim_cosim
  SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
# The RK sums vectorize only with epilogues, which -O2's very cheap cost model refuses; the
# vector code computes the same roundings (no reassociation).
set_source_files_properties(fixed_step_rk.cpp PROPERTIES COMPILE_OPTIONS "-fvect-cost-model=dynamic")
