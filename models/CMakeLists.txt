# Pure dynamics: Eigen only, no I/O. Each vehicle's folder adds its sources (models/<vehicle>/);
# models/math/ is header-only.
add_library(aerocosim_models STATIC)
target_include_directories(aerocosim_models PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aerocosim>)
target_link_libraries(aerocosim_models PUBLIC Eigen3::Eigen)
aerocosim_add_vehicle_folders()
