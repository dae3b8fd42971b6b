# Benchmarks print figures; they are not tests (bench/run_benchmarks.sh runs them all).
add_executable(bench_aerocosim bench_aerocosim.cpp)
target_link_libraries(bench_aerocosim PRIVATE aerocosim_control aerocosim_plant)
