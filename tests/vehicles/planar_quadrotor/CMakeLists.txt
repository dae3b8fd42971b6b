# The planar quadrotor's package as the hosts see it, and its closed loop in-process.
aerocosim_add_gtest(test_vehicles_planar_quadrotor SOURCES test_package.cpp test_closed_loop.cpp
                    LIBS aerocosim_tools aerocosim_test_main TIMEOUT 300
                    DEFINITIONS AEROCOSIM_TEST_OUT_DIR="${PROJECT_BINARY_DIR}/test-runs")
# Its addition touched nothing outside its folders but the build list and the registry line.
add_test(NAME Vehicles.PlanarQuadrotorTouchesOnlyItsFoldersTheBuildListAndTheRegistry
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/only_its_folders_name_it.sh ${PROJECT_SOURCE_DIR})
