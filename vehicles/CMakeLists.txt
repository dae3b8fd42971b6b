# Vehicle packages: what the framework needs from each vehicle (scenario section, true
# parameters, plant model, measurement map, control laws, analysis), behind cosim/vehicle.h.
add_library(aerocosim_vehicles
  builtin_vehicles.cpp
  pvtol_arm/pvtol_config.cpp
  pvtol_arm/pvtol_true_parameters.cpp
  pvtol_arm/pvtol_plant_model.cpp
  pvtol_arm/pvtol_sensors.cpp
  pvtol_arm/pvtol_controller.cpp
  pvtol_arm/pvtol_analysis.cpp
  pvtol_arm/pvtol_elastic_mode.cpp
  pvtol_arm/pvtol_tabulator.cpp
  pvtol_arm/pvtol_vehicle.cpp
  omni_mav/omni_config.cpp
  omni_mav/omni_initial_state.cpp
  omni_mav/omni_plant_model.cpp
  omni_mav/omni_sensors.cpp
  omni_mav/omni_controller.cpp
  omni_mav/omni_analysis.cpp
  omni_mav/omni_tabulator.cpp
  omni_mav/omni_vehicle.cpp)
target_include_directories(aerocosim_vehicles PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_vehicles PUBLIC aerocosim_cosim aerocosim_control aerocosim_omni_control aerocosim_models)
