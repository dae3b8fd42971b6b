add_library(aerocosim_tools compare.cpp launcher.cpp log_analysis.cpp log_compare.cpp log_export.cpp model_probe.cpp omni_model_probe.cpp sweep.cpp)
target_include_directories(aerocosim_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_tools PUBLIC aerocosim_plant aerocosim_sensors aerocosim_controller aerocosim_logger
  nlohmann_json::nlohmann_json)

add_executable(aerocosim main.cpp)
target_link_libraries(aerocosim PRIVATE aerocosim_tools CLI11::CLI11)
install(TARGETS aerocosim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
