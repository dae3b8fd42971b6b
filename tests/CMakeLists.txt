include(GoogleTest)

add_executable(test_models models/test_pvtol_arm_model.cpp)
target_link_libraries(test_models PRIVATE aerocosim_models GTest::gtest_main)
gtest_discover_tests(test_models)

add_executable(test_control controller/test_rc_dfl_law.cpp)
target_link_libraries(test_control PRIVATE aerocosim_control GTest::gtest_main)
gtest_discover_tests(test_control)
