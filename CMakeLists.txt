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
# ends the process with an error. -O0: instrumenting Eigen-heavy code at -O1 takes 2-5 times as
# long to compile as the Release build (CI's time budget); the runtime code is light at -O0.
# -fno-sanitize=vptr: UBSan's dynamic-type check misfires in liblcm's own C++ header
# (lcm-cpp-impl.hpp, LCMMHUntypedSubscription::cb_func, "invalid vptr" on a correct call; a
# ten-line program that subscribes and publishes over memq:// shows it).
option(AEROCOSIM_SANITIZE "build with -fsanitize=address,undefined (a separate build directory)" OFF)
# With AEROCOSIM_SANITIZE: a Release build tree of the same sources whose pure-math and vehicle
# libraries (models/, controller/ laws, vehicles/) are linked as they are instead of being built
# again: they are the bulk of the compile time. What reads the bus, logs and the command line
# (cosim/: bus, lockstep, the scenario's run section and YAML reader; plant/, sensors/, logger/,
# the controller host, the vehicles' commands, tools/: launcher and log readers) is built
# instrumented. Two readers of outside input stay in the prebuilt libraries, uninstrumented: each
# vehicle's scenario section (its field list, through cosim/yaml_fields.h) and the PVTOL's
# flat-output plan (controller/pvtol_arm/flat_output_plan.cpp).
set(AEROCOSIM_SANITIZE_REUSE "" CACHE PATH "Release build tree to take the math and vehicle libraries from")
if(AEROCOSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O0 -g)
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
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # MCAP export: compressed chunks
find_package(ZLIB REQUIRED)                             # MCAP export: CRC-32
find_package(Boost 1.74 REQUIRED)                       # the Foxglove bridge: Boost.Beast (WebSocket), Asio
find_package(GTest REQUIRED)
find_package(Java COMPONENTS Development)
find_program(LCM_GEN lcm-gen REQUIRED)

include(GNUInstallDirs)
enable_testing()

# Dependencies point down: tools -> components (plant/, sensors/, controller/, logger/) ->
# vehicles/ -> cosim/ -> lcmtypes/; integrators/ serve the plant; the control laws (controller/)
# sit on models/, which depend on Eigen only (docs/architecture.md).
include(cmake/vehicles.cmake)
add_subdirectory(lcmtypes)
add_subdirectory(python)
if(AEROCOSIM_SANITIZE AND AEROCOSIM_SANITIZE_REUSE)
  # The libraries of the Release tree, with the usage requirements their CMakeLists give them.
  function(aerocosim_prebuilt name file)
    set(path ${AEROCOSIM_SANITIZE_REUSE}/${file})
    if(NOT EXISTS ${path})
      message(FATAL_ERROR "AEROCOSIM_SANITIZE_REUSE: ${path} is missing; build the Release tree first "
                          "(cmake --build ${AEROCOSIM_SANITIZE_REUSE} --target aerocosim_vehicles)")
    endif()
    add_library(${name} STATIC IMPORTED GLOBAL)
    set_target_properties(${name} PROPERTIES IMPORTED_LOCATION ${path}
                          INTERFACE_INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR} INTERFACE_LINK_LIBRARIES "${ARGN}")
  endfunction()
  # Imported targets want their include directories to exist now; the generated headers' one
  # is only filled at build time.
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/lcmtypes/gen/cpp)
  aerocosim_prebuilt(aerocosim_models models/libaerocosim_models.a Eigen3::Eigen)
  add_subdirectory(cosim)
  aerocosim_prebuilt(aerocosim_control controller/libaerocosim_control.a aerocosim_models)
  aerocosim_prebuilt(aerocosim_vehicles vehicles/libaerocosim_vehicles.a aerocosim_cosim aerocosim_control aerocosim_models)
  # The vehicles' folders still add their commands and the planner's files, built instrumented;
  # the packages themselves are the prebuilt library.
  set(AEROCOSIM_PREBUILT_VEHICLES ON)
  add_subdirectory(vehicles)
  # The controller host (controller/CMakeLists.txt, without the laws it would build again).
  add_library(aerocosim_controller controller/controller_component.cpp)
  target_link_libraries(aerocosim_controller PUBLIC aerocosim_vehicles)
  add_executable(aerocosim-controller controller/main.cpp)
  target_link_libraries(aerocosim-controller PRIVATE aerocosim_controller)
else()
  add_subdirectory(models)
  add_subdirectory(cosim)
  add_subdirectory(controller)
  add_subdirectory(vehicles)
endif()
add_subdirectory(integrators)
add_subdirectory(plant)
add_subdirectory(sensors)
add_subdirectory(logger)
add_subdirectory(tools)
add_subdirectory(examples/java)
add_subdirectory(tests)
add_subdirectory(bench)

install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aerocosim/scenarios)
if(NOT AEROCOSIM_SANITIZE)
  include(cmake/sdk.cmake)  # headers, libraries and a CMake package for components of your own
endif()
