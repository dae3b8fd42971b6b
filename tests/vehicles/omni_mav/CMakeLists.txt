# The omni MAV package as the hosts see it.
aerocosim_add_gtest(test_vehicles_omni_mav SOURCES test_plant_model.cpp LIBS aerocosim_test_main)
# End to end through the real command line: its probes and the Sec. V runs.
aerocosim_add_gtest(test_vehicles_omni_mav_runs E2E SOURCES cli/test_model_probes.cpp test_runs.cpp
                    LIBS aerocosim_models aerocosim_lcmtypes nlohmann_json::nlohmann_json GTest::gtest_main)
