# The omni MAV package and its commands (cli/).
if(NOT AEROCOSIM_PREBUILT_VEHICLES)
  target_sources(aerocosim_vehicles PRIVATE config.cpp initial_state.cpp plant_model.cpp sensors.cpp controller.cpp
                 outer_stage.cpp analysis.cpp tabulator.cpp package.cpp)
endif()
target_sources(aerocosim_vehicle_commands PRIVATE cli/commands.cpp cli/model_probe.cpp)
