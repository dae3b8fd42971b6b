add_library(aerocosim_plant explicit_tableaus.cpp fixed_step_rk.cpp ode_integrator.cpp plant_component.cpp)
target_include_directories(aerocosim_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_plant PUBLIC aerocosim_vehicles
  SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
add_executable(aerocosim-plant main.cpp)
target_link_libraries(aerocosim-plant PRIVATE aerocosim_plant)
install(TARGETS aerocosim-plant RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
