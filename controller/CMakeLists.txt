# The control laws (pure math: no LCM, no files) in one library: the math shared by vehicles in
# common/, each vehicle's laws in controller/<vehicle>/.
add_library(aerocosim_control common/outer_loop.cpp)
target_include_directories(aerocosim_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aerocosim>)
target_link_libraries(aerocosim_control PUBLIC aerocosim_models PRIVATE nlohmann_json::nlohmann_json)
aerocosim_add_vehicle_folders()

# The controller process host: runs any vehicle's law (cosim/vehicle.h's ControllerCore).
add_library(aerocosim_controller controller_component.cpp)
target_link_libraries(aerocosim_controller PUBLIC aerocosim_vehicles)

add_executable(aerocosim-controller main.cpp)
target_link_libraries(aerocosim-controller PRIVATE aerocosim_controller)
install(TARGETS aerocosim-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The first stage of a split controller (controller.processes: split): one executable per stage
# name a vehicle declares (cosim/vehicle.h ControllerStage), from one source.
foreach(stage reference outer)
  add_executable(aerocosim-${stage} stage_main.cpp)
  target_compile_definitions(aerocosim-${stage} PRIVATE AEROCOSIM_STAGE_NAME="${stage}")
  target_link_libraries(aerocosim-${stage} PRIVATE aerocosim_controller)
  install(TARGETS aerocosim-${stage} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
