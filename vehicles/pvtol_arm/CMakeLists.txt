# The PVTOL-arm package, its throw planner (vehicles/pvtol_arm/planner/: IPOPT) and its commands (cli/).
if(NOT AEROCOSIM_PREBUILT_VEHICLES)
  target_sources(aerocosim_vehicles PRIVATE config.cpp true_parameters.cpp plant_model.cpp sensors.cpp controller.cpp
                 reference_stage.cpp analysis.cpp elastic_mode.cpp tabulator.cpp package.cpp)
endif()
add_subdirectory(planner)
target_sources(aerocosim_vehicle_commands PRIVATE cli/commands.cpp cli/model_probe.cpp cli/plan_command.cpp
               cli/table_vi.cpp cli/compare_table.cpp)
target_link_libraries(aerocosim_vehicle_commands PRIVATE aerocosim_pvtol_arm_planner)
