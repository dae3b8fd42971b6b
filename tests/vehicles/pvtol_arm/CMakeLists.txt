# The PVTOL package as the hosts see it (the true-parameter draw), and its throw planner.
aerocosim_add_gtest(test_vehicles_pvtol_arm SOURCES test_true_parameters.cpp LIBS aerocosim_test_main)
aerocosim_add_gtest(test_vehicles_pvtol_arm_planner SOURCES planner/test_throw_planner.cpp
                    LIBS aerocosim_pvtol_arm_planner GTest::gtest_main TIMEOUT 300)
# End to end through the real command line: its probes, grasping and throwing runs.
aerocosim_add_gtest(test_vehicles_pvtol_arm_runs E2E SOURCES cli/test_model_probes.cpp test_grasp_runs.cpp test_throw_runs.cpp
                    LIBS aerocosim_models aerocosim_lcmtypes nlohmann_json::nlohmann_json GTest::gtest_main)
