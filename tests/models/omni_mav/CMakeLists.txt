# The omni MAV model: the equations of motion against the articulated-body algorithm, invariants,
# equilibria.
aerocosim_add_gtest(test_models_omni_mav SOURCES test_dynamics.cpp test_equilibrium.cpp
                    LIBS aerocosim_models GTest::gtest_main)
