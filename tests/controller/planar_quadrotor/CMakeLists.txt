# The planar quadrotor's law against the hand derivation and the simulated dynamics.
aerocosim_add_gtest(test_controller_planar_quadrotor SOURCES test_dfl_law.cpp LIBS aerocosim_control GTest::gtest_main)
