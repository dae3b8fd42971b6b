include(GoogleTest)

# One GoogleTest executable: its sources (paths under tests/, which mirror the source folders),
# the libraries it links, and
#   E2E       it drives the real command line: the processes are built first, it is told where
#             they are (AEROCOSIM_BIN_DIR, AEROCOSIM_TEST_OUT_DIR) and its tests get 300 s each
#   TIMEOUT   seconds per test (default: ctest's)
# Every test is told AEROCOSIM_SOURCE_DIR (scenarios, plans) and may include tests/ headers.
# Sources are relative to the folder whose CMakeLists.txt calls it.
set(AEROCOSIM_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
function(aerocosim_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "E2E" "TIMEOUT" "SOURCES;LIBS;DEFINITIONS")
  add_executable(${name} ${arg_SOURCES})
  target_include_directories(${name} PRIVATE ${AEROCOSIM_TESTS_DIR})
  target_link_libraries(${name} PRIVATE ${arg_LIBS})
  target_compile_definitions(${name} PRIVATE AEROCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${arg_DEFINITIONS})
  set(timeout ${arg_TIMEOUT})
  if(arg_E2E)
    target_compile_definitions(${name} PRIVATE AEROCOSIM_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
                               AEROCOSIM_TEST_OUT_DIR="${PROJECT_BINARY_DIR}/test-runs")
    add_dependencies(${name} aerocosim aerocosim-plant aerocosim-sensor aerocosim-controller aerocosim-logger)
    if(NOT timeout)
      set(timeout 300)
    endif()
  endif()
  if(timeout)
    gtest_discover_tests(${name} PROPERTIES TIMEOUT ${timeout})
  else()
    gtest_discover_tests(${name})
  endif()
endfunction()

# gtest's main with the vehicles registered (scenarios name their vehicle).
add_library(aerocosim_test_main STATIC test_main.cpp)
target_link_libraries(aerocosim_test_main PUBLIC aerocosim_vehicles GTest::gtest)

# Each vehicle's tests, in the folders that mirror its sources (tests/models/<vehicle>/,
# tests/controller/<vehicle>/, tests/vehicles/<vehicle>/), each with its CMakeLists.txt.
foreach(vehicle IN LISTS AEROCOSIM_VEHICLES)
  foreach(layer models controller vehicles)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/${vehicle}/CMakeLists.txt)
      add_subdirectory(${layer}/${vehicle})
    endif()
  endforeach()
endforeach()

# cosim/: scenarios, the bus, the in-process transport, the runtime off the hot path (no
# allocation per tick in steady state).
aerocosim_add_gtest(test_cosim SOURCES cosim/test_scenario.cpp cosim/test_bus.cpp cosim/test_name_keeping_decode.cpp
                                      cosim/test_run_log.cpp cosim/test_tick_samples.cpp cosim/test_verdict.cpp
                                      cosim/test_lcm_type_catalog.cpp cosim/test_reference_sample.cpp
                    LIBS aerocosim_test_main)
aerocosim_add_gtest(test_cosim_inprocess
                    SOURCES cosim/test_steady_state_allocations.cpp cosim/test_direct_transport.cpp
                            cosim/test_direct_transport_checks.cpp
                    LIBS aerocosim_plant aerocosim_sensors aerocosim_controller aerocosim_logger aerocosim_test_main
                    TIMEOUT 300)
# The bus under hostile traffic, refused sends and failing handlers (memq, no privileges).
aerocosim_add_gtest(test_bus_hostile SOURCES cosim/test_bus_hostile.cpp LIBS aerocosim_cosim GTest::gtest_main)

# integrators/ and plant/: the fixed-step RK and CVODE on systems with known solutions; the plant
# component with good and bad commands.
aerocosim_add_gtest(test_integrators SOURCES integrators/test_ode_integrator.cpp integrators/test_fixed_step_rk.cpp
                    LIBS aerocosim_integrators aerocosim_test_main SUNDIALS::arkode_shared)
aerocosim_add_gtest(test_plant SOURCES plant/test_plant_component.cpp LIBS aerocosim_plant aerocosim_test_main)

# tools/: the command line's habits (did you mean, shortest numbers, output files, --set key paths).
aerocosim_add_gtest(test_tools SOURCES tools/cli/test_cli_util.cpp tools/live/test_replay_url.cpp tools/report/test_report_tables.cpp
                                      tools/report/test_label_stacking.cpp
                            tools/reproduce/test_row_verdict.cpp tools/reproduce/test_paper_file.cpp
                            tools/reproduce/test_design_curve.cpp
                    LIBS aerocosim_tools aerocosim_test_main)

# End-to-end: drive the real command line.
aerocosim_add_gtest(test_integration E2E
                    SOURCES integration/test_runs.cpp integration/test_sweep.cpp integration/test_sensors.cpp
                            integration/test_logs.cpp integration/test_bus_counts.cpp
                            integration/test_rerun_controller.cpp integration/test_bench.cpp
                            integration/test_realtime.cpp integration/test_split_controller.cpp
                    LIBS aerocosim_models aerocosim_lcmtypes nlohmann_json::nlohmann_json GTest::gtest_main)
# The real command line as a person uses it: --version and provenance, info, --set, scenarios
# by name, usage errors, export's output file.
aerocosim_add_gtest(test_cli E2E SOURCES integration/test_cli.cpp
                    LIBS nlohmann_json::nlohmann_json GTest::gtest_main
                    DEFINITIONS AEROCOSIM_VERSION="${PROJECT_VERSION}" AEROCOSIM_BUILD_DIR="${PROJECT_BINARY_DIR}"
                                AEROCOSIM_CMAKE_COMMAND="${CMAKE_COMMAND}")
# What a hostile user types: logs of two runs or written twice, a controller without references,
# a full disk, two launches into one --out, non-finite model inputs, edited throw plans.
aerocosim_add_gtest(test_hostile_inputs E2E SOURCES integration/test_hostile_inputs.cpp
                    LIBS aerocosim_cosim nlohmann_json::nlohmann_json GTest::gtest_main)
# Every log reader (file, run, analyze, info, export, report's series, diff, and the commands) on
# 10,000 damaged copies of two real logs: no crash or hang, damage said, exits as documented.
aerocosim_add_gtest(test_log_fuzz E2E SOURCES integration/test_log_fuzz.cpp
                    LIBS aerocosim_tools aerocosim_test_main)
# Results a person reads: the tidy export (same columns for every case, units, held references,
# --channels, --every, --csv) and the HTML report rendered in headless Chromium (a screenshot is
# kept as test-runs/report-screenshot.png).
aerocosim_add_gtest(test_results E2E SOURCES integration/test_export.cpp integration/test_report.cpp
                    LIBS nlohmann_json::nlohmann_json GTest::gtest_main)
# `aerocosim reproduce pvtol|omni --quick`: every figure and table of the paper has a row, each
# verdict computed from the runs, each contradiction with its cause.
aerocosim_add_gtest(test_reproduce E2E SOURCES integration/test_reproduce.cpp
                    LIBS nlohmann_json::nlohmann_json GTest::gtest_main)

add_test(NAME Replay.LcmLogplayerReplaysARunLog
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/replay_with_lcm_logplayer.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Replay.LcmLogplayerReplaysARunLog PROPERTIES TIMEOUT 120)

# lcm-spy decodes every channel only if the jar holds every type.
add_test(NAME Types.JarHoldsEveryMessageType
         COMMAND ${CMAKE_COMMAND} -DJAR=${PROJECT_BINARY_DIR}/share/aerocosim/aerocosim_types.jar
                 -DLCM_DIR=${PROJECT_SOURCE_DIR}/lcmtypes -P ${CMAKE_CURRENT_SOURCE_DIR}/check_types_jar.cmake)

# Halves of a split run with one --run-id but two scenarios: both stop before tick 0, naming the difference.
add_test(NAME Runs.SplitRunHalvesMustLoadTheSameScenario
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/split_run_scenarios_must_agree.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.SplitRunHalvesMustLoadTheSameScenario PROPERTIES TIMEOUT 120)

add_test(NAME Runs.ConcurrentRunsOnOneBusKeepApart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/concurrent_runs_share_a_bus.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.ConcurrentRunsOnOneBusKeepApart PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME Runs.TwinLaunchesOnOneBusKeepApart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/concurrent_runs_share_a_bus.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} 7 7)
set_tests_properties(Runs.TwinLaunchesOnOneBusKeepApart PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The same over real udpm, in a private network namespace (root; skipped otherwise): what
# made liblcm abort (ringbuffer.c:212) must not.
# And the runtime's own udpm transport against liblcm's: the wire both ways, the kernel filter.
add_executable(test_bus_udpm cosim/test_bus_udpm.cpp cosim/test_udpm_transport.cpp)
target_link_libraries(test_bus_udpm PRIVATE aerocosim_cosim GTest::gtest_main)
target_include_directories(test_bus_udpm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME Bus.UdpmSurvivesGarbageAndFailingHandlers
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/bus_udpm_in_netns.sh $<TARGET_FILE:test_bus_udpm>)
set_tests_properties(Bus.UdpmSurvivesGarbageAndFailingHandlers PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60
                     ENVIRONMENT GTEST_FILTER=BusUdpm.*)
add_test(NAME Bus.OwnUdpmTransportSpeaksLiblcmsWire
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/bus_udpm_in_netns.sh $<TARGET_FILE:test_bus_udpm>)
set_tests_properties(Bus.OwnUdpmTransportSpeaksLiblcmsWire PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60
                     ENVIRONMENT GTEST_FILTER=Udpm*)

# A stray program spraying malformed datagrams on every channel during a multi-process run.
add_executable(aerocosim-test-garbage integration/garbage_sender.cpp)
target_link_libraries(aerocosim-test-garbage PRIVATE aerocosim_vehicles)
add_test(NAME Runs.HostileTrafficLeavesPayloadsUnchanged
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/hostile_traffic_during_a_run.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:aerocosim-test-garbage>)
set_tests_properties(Runs.HostileTrafficLeavesPayloadsUnchanged PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# Kernel-level loss (nftables in the test's namespace): refused sends (output hook) and silent
# loss (input hook), 1 % and 5 % of the run's datagrams.
foreach(hook output input)
  foreach(one_in 100 20)
    add_test(NAME Runs.NftablesLoss_${hook}_1in${one_in}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/nft_loss_during_a_run.sh ${PROJECT_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR} ${hook} ${one_in})
    set_tests_properties(Runs.NftablesLoss_${hook}_1in${one_in} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  endforeach()
endforeach()

# No namespace to be had (a container): --netns falls back to host loopback multicast.
add_test(NAME Runs.WithoutNamespacesFallsBackToHostLoopback
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/netns_fallback.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.WithoutNamespacesFallsBackToHostLoopback PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# A component stopped mid-run, SIGTERM and SIGKILL to the launcher: clean ends, nothing left.
add_test(NAME Runs.StoppedComponentAndSignalsEndTheRunCleanly
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/stop_and_kill.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.StoppedComponentAndSignalsEndTheRunCleanly PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

# An earlier log of the same scenario and seed replayed onto the bus during a run: ignored.
add_test(NAME Runs.ReplayOfAnEarlierLogDuringARunIsIgnored
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/replay_during_a_run.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.ReplayOfAnEarlierLogDuringARunIsIgnored PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# Under AddressSanitizer + UBSan (-DAEROCOSIM_SANITIZE=ON, a separate build tree; run by
# scripts/sanitize.sh): the tests that take hostile input (scenario and YAML parsing, the bus and
# lockstep under malformed traffic, the plant component with bad commands, udpm garbage) and one
# short multi-process run with the log readers. Any sanitizer report fails the test.
if(AEROCOSIM_SANITIZE)
  set(sanitizer_env
    "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  foreach(exe test_cosim test_bus_hostile test_plant)
    add_test(NAME Sanitize.${exe} COMMAND ${exe})
  endforeach()
  add_test(NAME Sanitize.test_bus_udpm
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/bus_udpm_in_netns.sh $<TARGET_FILE:test_bus_udpm>)
  add_test(NAME Sanitize.MultiProcessRunAndLogReaders
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sanitized_run.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  set_tests_properties(Sanitize.test_cosim Sanitize.test_bus_hostile Sanitize.test_plant Sanitize.test_bus_udpm
                       Sanitize.MultiProcessRunAndLogReaders
                       PROPERTIES LABELS sanitize ENVIRONMENT "${sanitizer_env}" TIMEOUT 600)
  set_tests_properties(Sanitize.test_bus_udpm PROPERTIES SKIP_RETURN_CODE 77)
  # The log readers' fuzz test on 2,000 of its damaged copies (10,000 in the Release suite).
  add_test(NAME Sanitize.test_log_fuzz COMMAND test_log_fuzz)
  set_tests_properties(Sanitize.test_log_fuzz PROPERTIES LABELS sanitize TIMEOUT 900
                       ENVIRONMENT "${sanitizer_env};AEROCOSIM_FUZZ_COPIES=2000")
  # What those tests need, as one target (one make call builds it with full parallelism).
  add_custom_target(sanitize_tests)
  add_dependencies(sanitize_tests test_cosim test_bus_hostile test_plant test_bus_udpm test_log_fuzz
                   aerocosim aerocosim-plant aerocosim-sensor aerocosim-controller aerocosim-logger)
endif()

# A component alive but making no progress (a busy loop, a blocked call; AEROCOSIM_TEST_STALL):
# noticed within about a second of lockstep.hang_after_s, named with its tick, the run stopped.
add_test(NAME Runs.HungComponentIsNamedAndTheRunStopped
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/hang_during_a_run.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.HungComponentIsNamedAndTheRunStopped PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)

# Soak (not in the suite: scripts/soak.sh builds and runs it): many in-process runs in one
# process with the resident memory checked.
add_executable(soak_inprocess EXCLUDE_FROM_ALL soak/soak_inprocess.cpp)
target_link_libraries(soak_inprocess PRIVATE aerocosim_tools)

# The Python log reader (python/aerocosim_log) on a real run, against `aerocosim export` and
# `aerocosim info`. Debian's python3 first: numpy for it comes from python3-numpy.
find_program(AEROCOSIM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(AEROCOSIM_PYTHON3 python3)
if(AEROCOSIM_PYTHON3)
  add_test(NAME Python.LogReaderMatchesTheExport
           COMMAND ${AEROCOSIM_PYTHON3} -m unittest -v test_aerocosim_log
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.LogReaderMatchesTheExport PROPERTIES TIMEOUT 120 ENVIRONMENT
    "PYTHONPATH=${AEROCOSIM_PYTHON_DIR};AEROCOSIM_BIN=${PROJECT_BINARY_DIR}/bin/aerocosim;AEROCOSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # The vehicles' named state for lcm-spy (PVTOL_STATE, OMNI_STATE) against the truth and the export.
  add_test(NAME Python.NamedStateIsTheTruthByName
           COMMAND ${AEROCOSIM_PYTHON3} -m unittest -v test_named_state
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.NamedStateIsTheTruthByName PROPERTIES TIMEOUT 120 ENVIRONMENT
    "PYTHONPATH=${AEROCOSIM_PYTHON_DIR};AEROCOSIM_BIN=${PROJECT_BINARY_DIR}/bin/aerocosim")
  # The same reader on 10,000 damaged copies of real logs (tests/python/test_log_fuzz.py).
  add_test(NAME Python.LogReaderOnDamagedCopies
           COMMAND ${AEROCOSIM_PYTHON3} -m unittest -v test_log_fuzz
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.LogReaderOnDamagedCopies PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${AEROCOSIM_PYTHON_DIR};AEROCOSIM_BIN=${PROJECT_BINARY_DIR}/bin/aerocosim;AEROCOSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
else()
  message(WARNING "no python3: the Python log reader's test is not run")
endif()

# `aerocosim replay` onto a private bus: a listener hears every message byte for byte, the
# timing follows --speed, URLs that could leave the host are refused.
add_executable(aerocosim-test-listener integration/bus_listener.cpp)
target_link_libraries(aerocosim-test-listener PRIVATE PkgConfig::LCM)
if(AEROCOSIM_PYTHON3)
  add_test(NAME Replay.PublishesTheLogByteForByte
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/replay_onto_a_bus.sh ${PROJECT_BINARY_DIR}/bin
                   ${AEROCOSIM_PYTHON3} $<TARGET_FILE:aerocosim-test-listener>)
  set_tests_properties(Replay.PublishesTheLogByteForByte PROPERTIES TIMEOUT 120)
endif()

# `aerocosim logplayer-gui` under Xvfb: the window comes up (screenshot kept in
# test-artifacts/logplayer-gui.png) and plays the run onto the test's bus.
if(AEROCOSIM_PYTHON3)
  add_test(NAME Replay.LogplayerGuiShowsAWindowAndPlays
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/logplayer_gui_under_xvfb.sh ${PROJECT_BINARY_DIR}/bin
                   ${AEROCOSIM_PYTHON3} $<TARGET_FILE:aerocosim-test-listener> ${PROJECT_BINARY_DIR}/test-artifacts)
  set_tests_properties(Replay.LogplayerGuiShowsAWindowAndPlays PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# Real time and the message contract: the Java and the Python controller examples in the C++
# controller's place over udpm, in real time (misses counted, jitter reported), in lockstep and in
# a sweep (--controller-cmd).
if(AEROCOSIM_JAVA_EXAMPLES_JAR AND AEROCOSIM_PYTHON3)
  add_test(NAME Runs.JavaControllerInRealTimeAndLockstep
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/external_controller_run.sh ${PROJECT_BINARY_DIR}/bin
                   ${AEROCOSIM_PYTHON3}
                   "java -cp ${AEROCOSIM_JAVA_EXAMPLES_JAR}:${PROJECT_BINARY_DIR}/share/aerocosim/aerocosim_types.jar:/usr/share/java/lcm.jar HoverController")
  set_tests_properties(Runs.JavaControllerInRealTimeAndLockstep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endif()
if(AEROCOSIM_PYTHON3)
  add_test(NAME Runs.PythonControllerInRealTimeAndLockstep
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/external_controller_run.sh ${PROJECT_BINARY_DIR}/bin
                   ${AEROCOSIM_PYTHON3}
                   "${AEROCOSIM_PYTHON3} ${PROJECT_SOURCE_DIR}/examples/python/hover_controller.py")
  set_tests_properties(Runs.PythonControllerInRealTimeAndLockstep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180
                       ENVIRONMENT "PYTHONPATH=${AEROCOSIM_PYTHON_DIR}")
  # The installed SDK: examples/cpp_controller builds against it in a temporary prefix and flies.
  if(NOT AEROCOSIM_SANITIZE)  # that tree installs no SDK (cmake/sdk.cmake)
    add_test(NAME Sdk.AControllerOfItsOwnBuildsAgainstTheInstallAndFlies
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sdk_builds_a_controller.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${AEROCOSIM_PYTHON3})
    set_tests_properties(Sdk.AControllerOfItsOwnBuildsAgainstTheInstallAndFlies PROPERTIES TIMEOUT 600)
  endif()
  # The Python participant (python/aerocosim_bus) without a network, then against liblcm itself.
  add_test(NAME Python.BusDatagramsAndLockstepRules
           COMMAND ${AEROCOSIM_PYTHON3} -m unittest -v test_aerocosim_bus
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.BusDatagramsAndLockstepRules PROPERTIES TIMEOUT 60 ENVIRONMENT
                       "PYTHONPATH=${AEROCOSIM_PYTHON_DIR}")
  add_test(NAME Bus.PythonAndLiblcmHearEachOther
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/python_bus_speaks_lcm.sh ${PROJECT_BINARY_DIR}/bin
                   ${AEROCOSIM_PYTHON3} $<TARGET_FILE:aerocosim-test-listener>)
  set_tests_properties(Bus.PythonAndLiblcmHearEachOther PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# `aerocosim animate` in headless Chromium: loads from file://, draws, two frames differ.
add_test(NAME Animate.PlaysInHeadlessChromiumAndTheVehicleMoves
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/animate_in_chromium.sh ${PROJECT_BINARY_DIR}/bin
                 ${PROJECT_BINARY_DIR}/test-artifacts)
set_tests_properties(Animate.PlaysInHeadlessChromiumAndTheVehicleMoves PROPERTIES TIMEOUT 180)

# The README's recipe block, every line in order from a clean directory (shorter runs).
if(AEROCOSIM_PYTHON3 AND NOT AEROCOSIM_SANITIZE)
  add_test(NAME Readme.TheRecipesRunInOrderFromACleanDirectory
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/readme_recipes_run_in_order.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${AEROCOSIM_PYTHON3})
  set_tests_properties(Readme.TheRecipesRunInOrderFromACleanDirectory PROPERTIES TIMEOUT 600)
endif()

# The formats' official readers (npm; pinned in tests/node/package-lock.json), installed into the
# build tree once, for the tests that read what we write with them.
find_program(AEROCOSIM_NODE node)
find_program(AEROCOSIM_NPM npm)
if(AEROCOSIM_NODE AND AEROCOSIM_NPM)
  set(node_dir ${PROJECT_BINARY_DIR}/node)
  add_test(NAME Node.InstallTheFormatsOfficialReaders
           COMMAND sh -c "mkdir -p '${node_dir}' && cp '${CMAKE_CURRENT_SOURCE_DIR}/node/package.json' \
                          '${CMAKE_CURRENT_SOURCE_DIR}/node/package-lock.json' \
                          '${CMAKE_CURRENT_SOURCE_DIR}/node/check_mcap_export.mjs' \
                          '${CMAKE_CURRENT_SOURCE_DIR}/node/check_foxglove_bridge.mjs' '${node_dir}/' && \
                          cd '${node_dir}' && '${AEROCOSIM_NPM}' ci --no-audit --no-fund")
  set_tests_properties(Node.InstallTheFormatsOfficialReaders PROPERTIES FIXTURES_SETUP node_readers TIMEOUT 300)
  add_test(NAME Export.McapIsReadByTheOfficialReader
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/mcap_export_read_by_mcap_core.sh ${PROJECT_BINARY_DIR}/bin
                   ${node_dir} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Export.McapIsReadByTheOfficialReader PROPERTIES FIXTURES_REQUIRED node_readers TIMEOUT 180)
  add_test(NAME Live.FoxgloveBridgeIsReadByTheOfficialClient
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/foxglove_bridge_serves_a_replay.sh ${PROJECT_BINARY_DIR}/bin
                   ${node_dir})
  set_tests_properties(Live.FoxgloveBridgeIsReadByTheOfficialClient PROPERTIES FIXTURES_REQUIRED node_readers
                       TIMEOUT 120)
  add_test(NAME Live.RunAndReplayServeFoxgloveWhileTheyRun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/run_and_replay_with_foxglove.sh ${PROJECT_BINARY_DIR}/bin
                   ${node_dir})
  set_tests_properties(Live.RunAndReplayServeFoxgloveWhileTheyRun PROPERTIES FIXTURES_REQUIRED node_readers
                       TIMEOUT 180)
else()
  message(WARNING "node or npm not found (scripts/setup.sh installs them): the MCAP export is not read back by @mcap/core")
endif()

# Multi-host: one run split over two network namespaces joined by a veth pair (root; skipped otherwise).
add_test(NAME Runs.SplitOverTwoHostsGivesTheSamePayloads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/multi_host_run.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Runs.SplitOverTwoHostsGivesTheSamePayloads PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME Runs.ASplitControllersPartsOnTwoHostsGiveTheSamePayloads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/multi_host_run.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
                 rc_tracking_split plant,reference,logger sensor,controller)
set_tests_properties(Runs.ASplitControllersPartsOnTwoHostsGiveTheSamePayloads PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# A sweep as a Slurm job array on a one-node Slurm started for the test (root; skipped otherwise).
add_test(NAME Sweep.ThroughASlurmJobArray
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_on_slurm.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(Sweep.ThroughASlurmJobArray PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

# The tree's format is .clang-format's (scripts/check_format.sh names the files that are not).
add_test(NAME Style.SourcesAreFormattedByClangFormat COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh ${PROJECT_SOURCE_DIR})
