# The planar quadrotor's package.
if(NOT AEROCOSIM_PREBUILT_VEHICLES)
  target_sources(aerocosim_vehicles PRIVATE analysis.cpp config.cpp controller.cpp package.cpp plant_model.cpp
                 sensors.cpp tabulator.cpp true_parameters.cpp)
endif()
