# The omni MAV package as the hosts see it.
aerocosim_add_gtest(test_vehicles_omni_mav SOURCES test_plant_model.cpp LIBS aerocosim_test_main)
