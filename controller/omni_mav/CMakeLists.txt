# The omni MAV's DFL + backstepping law on SE(3), and its closed loop linearized.
target_sources(aerocosim_control PRIVATE dfl_controller.cpp closed_loop.cpp)
