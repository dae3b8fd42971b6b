add_library(aerocosim_plant explicit_tableaus.cpp fixed_step_rk.cpp ode_integrator.cpp plant_component.cpp)
target_include_directories(aerocosim_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_plant PUBLIC aerocosim_vehicles
  SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
add_executable(aerocosim-plant main.cpp)
target_link_libraries(aerocosim-plant PRIVATE aerocosim_plant)
install(TARGETS aerocosim-plant RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The RK sums vectorize only with epilogues, which -O2's very cheap cost model refuses; the
# vector code computes the same roundings (no reassociation).
set_source_files_properties(fixed_step_rk.cpp PROPERTIES COMPILE_OPTIONS "-fvect-cost-model=dynamic")
