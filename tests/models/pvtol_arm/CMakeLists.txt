# The PVTOL-arm model against physics (energy, momentum, the mass matrix), grasping included.
aerocosim_add_gtest(test_models_pvtol_arm SOURCES test_model.cpp test_grasp.cpp LIBS aerocosim_models GTest::gtest_main)
