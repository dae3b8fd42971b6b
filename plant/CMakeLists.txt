add_library(aerocosim_plant ode_integrator.cpp plant_component.cpp)
target_include_directories(aerocosim_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_plant PUBLIC aerocosim_vehicles
  SUNDIALS::arkode_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
add_executable(aerocosim-plant main.cpp)
target_link_libraries(aerocosim-plant PRIVATE aerocosim_plant)
install(TARGETS aerocosim-plant RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
