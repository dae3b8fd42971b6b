# The vehicles this build holds: one folder each under models/, controller/ and vehicles/
# (a layer a vehicle has nothing in has no folder for it). Adding a vehicle: its folders, its
# name here, and one registry line in vehicles/builtin_vehicles.cpp (docs/adding_a_vehicle.md).
set(AEROCOSIM_VEHICLES pvtol_arm omni_mav planar_quadrotor)

# add_subdirectory() of each vehicle's folder in the current layer, where it has one.
function(aerocosim_add_vehicle_folders)
  foreach(vehicle IN LISTS AEROCOSIM_VEHICLES)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${vehicle}/CMakeLists.txt)
      add_subdirectory(${vehicle})
    endif()
  endforeach()
endfunction()
