# Pure dynamics: Eigen only, no I/O.
add_library(aerocosim_models
  pvtol_arm/pvtol_arm_params.cpp
  pvtol_arm/pvtol_arm_model.cpp
  pvtol_arm/pvtol_arm_grasp.cpp
  omni_mav/omni_mav_params.cpp
  omni_mav/omni_mav_model.cpp
  omni_mav/omni_mav_equilibrium.cpp)
target_include_directories(aerocosim_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_models PUBLIC Eigen3::Eigen)
