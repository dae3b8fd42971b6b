# The omni MAV's DFL + backstepping law: exactness, the guard, the closed loop linearized.
aerocosim_add_gtest(test_controller_omni_mav SOURCES test_dfl_controller.cpp test_closed_loop.cpp
                    LIBS aerocosim_control GTest::gtest_main)
