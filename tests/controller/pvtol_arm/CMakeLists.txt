# The PVTOL's DFL laws: h and G against finite differences, the determinants against the closed
# forms, the flatness maps inverting the dynamics.
aerocosim_add_gtest(test_controller_pvtol_arm SOURCES test_dfl_law.cpp test_flatness_map.cpp
                    LIBS aerocosim_control aerocosim_test_main)
