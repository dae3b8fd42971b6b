# Vehicle packages: what the framework needs from each vehicle (scenario section, true
# parameters, plant model, measurement map, control laws, analysis), behind cosim/vehicle.h.
if(NOT AEROCOSIM_PREBUILT_VEHICLES)
  add_library(aerocosim_vehicles builtin_vehicles.cpp)
  target_include_directories(aerocosim_vehicles PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aerocosim>)
  target_link_libraries(aerocosim_vehicles PUBLIC aerocosim_cosim aerocosim_control aerocosim_models)
endif()
# The vehicles' own commands (cosim/vehicle_commands.h: model probes, planners, comparison
# tables), linked by the `aerocosim` tool only; each vehicle's cli/ folder adds its sources.
add_library(aerocosim_vehicle_commands builtin_vehicle_commands.cpp)
target_include_directories(aerocosim_vehicle_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_vehicle_commands PUBLIC aerocosim_vehicles CLI11::CLI11 nlohmann_json::nlohmann_json)
aerocosim_add_vehicle_folders()
