# The planar quadrotor's flatness-based law: its DFL law, flatness map and reference, on the
# shared outer loop (controller/common/).
target_sources(aerocosim_control PRIVATE dfl_law.cpp flatness_map.cpp reference.cpp)
