# The plant process host: integrates any vehicle's plant model in lockstep.
add_library(aerocosim_plant plant_component.cpp)
target_include_directories(aerocosim_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_plant PUBLIC aerocosim_vehicles aerocosim_integrators)
add_executable(aerocosim-plant main.cpp)
target_link_libraries(aerocosim-plant PRIVATE aerocosim_plant)
install(TARGETS aerocosim-plant RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
