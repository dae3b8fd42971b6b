# The build's provenance (version, git revision and dirty flag, build type and day): generated at
# every build, rewritten only when it changed (cmake/build_info.cmake), so the revision is that of
# the tree being built and an unchanged tree relinks nothing.
set(build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/gen/build_info.cpp)
add_custom_target(aerocosim_build_info_gen
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${build_info_cpp} -DVERSION=${PROJECT_VERSION}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${build_info_cpp}
  COMMENT "build info: version, git revision")
add_library(aerocosim_build_info STATIC ${build_info_cpp})
add_dependencies(aerocosim_build_info aerocosim_build_info_gen)
target_include_directories(aerocosim_build_info PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aerocosim>)

# The co-simulation runtime (knows no vehicle): scenarios, vehicle seam and registry, bus seam,
# lockstep protocol, seeding.
add_library(aerocosim_cosim
  scenario.cpp
  channels.cpp
  run_identity.cpp
  transport.cpp
  direct_transport.cpp
  lcm_channel_filter.cpp
  subscription_table.cpp
  udpm_transport.cpp
  bus.cpp
  name_keeping_decode.cpp
  protocol_floor.cpp
  lockstep.cpp
  process_loop.cpp
  realtime.cpp
  progress.cpp
  vehicle_registry.cpp
  vehicle_commands.cpp
  output_file.cpp
  lcm_log_reader.cpp
  run_log.cpp
  lcm_type_catalog.cpp
  named_state.cpp
  process_main.cpp
  provenance.cpp
  verbosity.cpp)
target_include_directories(aerocosim_cosim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aerocosim>)
target_link_libraries(aerocosim_cosim PUBLIC aerocosim_build_info aerocosim_lcmtypes aerocosim_lcm_type_sources yaml-cpp Eigen3::Eigen CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog)
