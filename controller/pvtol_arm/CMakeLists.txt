# The PVTOL's DFL laws (Props. 1-4), flatness maps and flat-output trajectories.
target_sources(aerocosim_control PRIVATE composite_trajectory.cpp dfl_structure.cpp dfl_law.cpp flatness_map.cpp
               flat_output_spline.cpp flat_output_plan.cpp)
