# The planar quadrotor's model against physics and against the PVTOL-arm model with a massless arm.
aerocosim_add_gtest(test_models_planar_quadrotor SOURCES test_model.cpp LIBS aerocosim_models GTest::gtest_main)
