# Optimal trajectories through flatness (paper 000, Sec. VII): the aerial-throwing problem,
# solved with IPOPT (Debian coinor-libipopt-dev).
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(aerocosim_planner throw_problem.cpp throw_planner.cpp throw_plan_files.cpp)
target_include_directories(aerocosim_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerocosim_planner PUBLIC aerocosim_control nlohmann_json::nlohmann_json PRIVATE PkgConfig::IPOPT)
