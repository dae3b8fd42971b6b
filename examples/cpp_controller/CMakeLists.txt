# A controller of your own against the installed aerocosim SDK (docs/vehicles.md "Add a
# controller"): a separate project, configured with the prefix aerocosim was installed to:
#   cmake -S examples/cpp_controller -B build-hover -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-hover
cmake_minimum_required(VERSION 3.22)
project(aerocosim_hover_controller LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(aerocosim 0.1 REQUIRED)

add_executable(hover_controller hover_controller.cpp hover_law.cpp)
target_link_libraries(hover_controller PRIVATE aerocosim::vehicles)
install(TARGETS hover_controller RUNTIME DESTINATION bin)
