# The SDK that `cmake --install` puts in the prefix, for components built outside this tree
# (examples/cpp_controller, docs/vehicles.md "Add a controller"): the headers of the runtime, the
# models, the control laws and the vehicle packages (each under include/aerocosim/ as it is
# included here: "cosim/lockstep.h", "aerocosim/tick_t.hpp"), their static libraries, and the
# package `find_package(aerocosim)` reads, whose targets are
#   aerocosim::vehicles  the built-in vehicle packages, with everything below them
#   aerocosim::cosim     the runtime alone (bus, lockstep, scenarios, process main)
#   aerocosim::control, aerocosim::models, aerocosim::lcmtypes
include(CMakePackageConfigHelpers)
set(sdk_targets aerocosim_models aerocosim_control aerocosim_cosim aerocosim_build_info aerocosim_lcmtypes
                aerocosim_lcm_type_sources aerocosim_vehicles)
foreach(t ${sdk_targets})
  string(REPLACE "aerocosim_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
endforeach()
set(sdk_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/aerocosim)
install(TARGETS ${sdk_targets} EXPORT aerocosimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}/aerocosim)
install(EXPORT aerocosimTargets NAMESPACE aerocosim:: DESTINATION ${sdk_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/aerocosimConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/sdk/aerocosimConfig.cmake INSTALL_DESTINATION ${sdk_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sdk/aerocosimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sdk/aerocosimConfig.cmake ${PROJECT_BINARY_DIR}/sdk/aerocosimConfigVersion.cmake
        DESTINATION ${sdk_cmake_dir})
# The vehicles' command-line folders (cli/) belong to the `aerocosim` tool, not to the SDK.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cosim ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/controller
                  ${PROJECT_SOURCE_DIR}/vehicles
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerocosim FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE)
install(DIRECTORY ${PROJECT_BINARY_DIR}/lcmtypes/gen/cpp/aerocosim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerocosim)
