# Control math (pure) and the controller component.
add_library(aerocosim_control composite_trajectory.cpp outer_loop.cpp dfl_structure.cpp dfl_law.cpp flatness_map.cpp
            flat_output_spline.cpp flat_output_plan.cpp)
target_include_directories(aerocosim_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_control PUBLIC aerocosim_models PRIVATE nlohmann_json::nlohmann_json)

add_library(aerocosim_controller controller_component.cpp)
target_link_libraries(aerocosim_controller PUBLIC aerocosim_vehicles)

add_executable(aerocosim-controller main.cpp)
target_link_libraries(aerocosim-controller PRIVATE aerocosim_controller)
install(TARGETS aerocosim-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The omnidirectional MAV's DFL + backstepping law on SE(3) (paper 001, Sec. IV): pure math.
add_library(aerocosim_omni_control omni/omni_dfl_controller.cpp omni/omni_closed_loop.cpp)
target_include_directories(aerocosim_omni_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_omni_control PUBLIC aerocosim_models)
