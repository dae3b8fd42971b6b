# One folder per command family; each registers its commands (tools/cli/command.h).
add_library(aerocosim_tools
  cli/cli_util.cpp cli/command.cpp cli/vehicle_commands.cpp
  run/run_commands.cpp run/launcher.cpp run/scenario_catalog.cpp run/scenario_overrides.cpp run/rerun_controller.cpp
  analysis/analysis_commands.cpp analysis/log_analysis.cpp analysis/log_compare.cpp analysis/log_export.cpp
  analysis/run_info.cpp analysis/run_series.cpp analysis/compare.cpp analysis/mcap_export.cpp
  interchange/mcap_writer.cpp interchange/message_json.cpp interchange/scene_json.cpp
  animate/animate_command.cpp animate/animation.cpp
  report/report_command.cpp report/report.cpp report/report_plots.cpp report/report_tables.cpp
  reproduce/paper_file.cpp reproduce/design_curve.cpp reproduce/row_verdict.cpp reproduce/reproduce.cpp reproduce/reproduce_command.cpp
  sweep/sweep_command.cpp sweep/sweep.cpp sweep/sweep_collect.cpp sweep/sweep_file.cpp sweep/sweep_plan.cpp
  sweep/sweep_point.cpp sweep/sweep_progress.cpp sweep/sweep_slurm.cpp
  bench/bench_command.cpp bench/bench.cpp
  live/live_commands.cpp live/java_tool.cpp live/replay.cpp live/foxglove_bridge.cpp)
target_include_directories(aerocosim_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_tools PUBLIC aerocosim_plant aerocosim_sensors aerocosim_controller aerocosim_logger
  aerocosim_vehicle_commands CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::ZSTD ZLIB::ZLIB Boost::headers)
# Scenarios by name are also looked for in the source tree this build came from.
set_source_files_properties(run/scenario_catalog.cpp PROPERTIES COMPILE_DEFINITIONS AEROCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(aerocosim cli/main.cpp)
target_link_libraries(aerocosim PRIVATE aerocosim_tools CLI11::CLI11)
install(TARGETS aerocosim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `aerocosim animate` puts three.js (from npm, pinned in animate/web/package-lock.json) and its
# player into every page: both go to <build>/share/aerocosim/web (and, installed, the prefix's).
find_program(AEROCOSIM_NPM npm)
set(web_src ${CMAKE_CURRENT_SOURCE_DIR}/animate/web)
set(web_out ${PROJECT_BINARY_DIR}/share/aerocosim/web)
if(AEROCOSIM_NPM)
  add_custom_command(
    OUTPUT ${web_out}/three.min.js
    COMMAND ${CMAKE_COMMAND} -E make_directory ${web_out}/npm
    COMMAND ${CMAKE_COMMAND} -E copy ${web_src}/package.json ${web_src}/package-lock.json ${web_out}/npm/
    COMMAND ${AEROCOSIM_NPM} ci --no-audit --no-fund --prefix ${web_out}/npm
    COMMAND ${CMAKE_COMMAND} -E copy ${web_out}/npm/node_modules/three/build/three.min.js ${web_out}/three.min.js
    COMMAND ${CMAKE_COMMAND} -E copy ${web_out}/npm/node_modules/three/LICENSE ${web_out}/three.LICENSE
    DEPENDS ${web_src}/package.json ${web_src}/package-lock.json
    COMMENT "npm ci: three.js for aerocosim animate")
  add_custom_command(
    OUTPUT ${web_out}/player.js
    COMMAND ${CMAKE_COMMAND} -E copy ${web_src}/player.js ${web_out}/player.js
    DEPENDS ${web_src}/player.js)
  add_custom_target(aerocosim_animate_web ALL DEPENDS ${web_out}/three.min.js ${web_out}/player.js)
  install(FILES ${web_out}/three.min.js ${web_out}/three.LICENSE ${web_out}/player.js
          DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim/web)
else()
  message(WARNING "npm not found: aerocosim animate will have no three.js (apt-get install npm; scripts/setup.sh)")
endif()
