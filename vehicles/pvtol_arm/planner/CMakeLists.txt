# The PVTOL's optimal trajectories through flatness (Sec. VII of the PVTOL paper): the
# aerial-throwing problem, solved with IPOPT (Debian coinor-libipopt-dev).
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(aerocosim_pvtol_arm_planner throw_problem.cpp throw_planner.cpp throw_plan_files.cpp)
target_include_directories(aerocosim_pvtol_arm_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_pvtol_arm_planner PUBLIC aerocosim_control nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::IPOPT)
