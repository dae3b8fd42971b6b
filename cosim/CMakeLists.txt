# The co-simulation runtime (knows no vehicle): scenarios, vehicle seam and registry, bus seam,
# lockstep protocol, seeding.
add_library(aerocosim_cosim
  scenario.cpp
  channels.cpp
  run_identity.cpp
  bus.cpp
  lockstep.cpp
  process_loop.cpp
  progress.cpp
  vehicle_registry.cpp
  process_main.cpp)
target_include_directories(aerocosim_cosim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_cosim PUBLIC aerocosim_lcmtypes aerocosim_models yaml-cpp CLI11::CLI11 nlohmann_json::nlohmann_json)
