cmake_minimum_required(VERSION 3.22)
project(aerocosim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh builds a separate tree
# with it and runs the tests that take hostile input, plus one multi-process run): any report
# ends the process with an error. -O1 keeps the instrumented runs fast enough for lockstep.
option(AEROCOSIM_SANITIZE "build with -fsanitize=address,undefined (a separate build directory)" OFF)
if(AEROCOSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Java COMPONENTS Development)
find_program(LCM_GEN lcm-gen REQUIRED)

# The revision recorded in every run's metadata.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE AEROCOSIM_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AEROCOSIM_REVISION)
  set(AEROCOSIM_REVISION "unknown")
endif()

include(GNUInstallDirs)
enable_testing()

# Dependencies point down: tools -> components -> vehicles -> cosim -> lcmtypes; models depend on
# Eigen only; the pure control math (controller/, aerocosim_control) sits beside models.
add_subdirectory(lcmtypes)
add_subdirectory(models)
add_subdirectory(cosim)
add_subdirectory(controller)
add_subdirectory(vehicles)
add_subdirectory(plant)
add_subdirectory(sensors)
add_subdirectory(logger)
add_subdirectory(tools)
add_subdirectory(tests)
add_subdirectory(bench)

install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim/scenarios)
