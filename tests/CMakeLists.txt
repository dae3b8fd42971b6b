include(GoogleTest)

add_executable(test_models models/test_pvtol_arm_model.cpp)
target_link_libraries(test_models PRIVATE aerocosim_models GTest::gtest_main)
gtest_discover_tests(test_models)

add_executable(test_control controller/test_dfl_law.cpp controller/test_flatness_map.cpp)
target_link_libraries(test_control PRIVATE aerocosim_control aerocosim_cosim GTest::gtest_main)
target_compile_definitions(test_control PRIVATE AEROCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_control)

add_executable(test_cosim cosim/test_scenario.cpp cosim/test_bus.cpp cosim/test_true_parameters.cpp)
target_link_libraries(test_cosim PRIVATE aerocosim_cosim GTest::gtest_main)
target_compile_definitions(test_cosim PRIVATE AEROCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_cosim)

add_executable(test_plant plant/test_ode_integrator.cpp)
target_link_libraries(test_plant PRIVATE aerocosim_plant GTest::gtest_main)
gtest_discover_tests(test_plant)

# End-to-end: drive the real command line (its processes must be built first).
add_executable(test_integration integration/test_runs.cpp integration/test_model_cli.cpp integration/test_sweep.cpp
  integration/test_sensors.cpp)
target_include_directories(test_integration PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_integration PRIVATE aerocosim_models aerocosim_lcmtypes nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_integration PRIVATE
  AEROCOSIM_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
  AEROCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AEROCOSIM_TEST_OUT_DIR="${PROJECT_BINARY_DIR}/test-runs")
add_dependencies(test_integration aerocosim aerocosim-plant aerocosim-sensor aerocosim-controller aerocosim-logger)
gtest_discover_tests(test_integration PROPERTIES TIMEOUT 300)

add_test(NAME Replay.LcmLogplayerReplaysARunLog
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/replay_with_lcm_logplayer.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Replay.LcmLogplayerReplaysARunLog PROPERTIES TIMEOUT 120)

# lcm-spy decodes every channel only if the jar holds every type.
add_test(NAME Types.JarHoldsEveryMessageType
         COMMAND ${CMAKE_COMMAND} -DJAR=${PROJECT_BINARY_DIR}/share/aerocosim/aerocosim_types.jar
                 -DLCM_DIR=${PROJECT_SOURCE_DIR}/lcmtypes -P ${CMAKE_CURRENT_SOURCE_DIR}/check_types_jar.cmake)

add_test(NAME Runs.ConcurrentRunsOnOneBusKeepApart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/concurrent_runs_share_a_bus.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.ConcurrentRunsOnOneBusKeepApart PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The omnidirectional MAV model (paper 001): dynamics two ways, invariants, equilibria.
add_executable(test_omni_mav models/test_omni_mav_dynamics.cpp)
target_link_libraries(test_omni_mav PRIVATE aerocosim_models GTest::gtest_main)
gtest_discover_tests(test_omni_mav)

# The omni MAV's DFL + backstepping controller (paper 001, Sec. IV-V): exactness, guard, closed loop.
add_executable(test_omni_control controller/test_omni_dfl_controller.cpp)
target_include_directories(test_omni_control PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_omni_control PRIVATE aerocosim_omni_control GTest::gtest_main)
gtest_discover_tests(test_omni_control)
