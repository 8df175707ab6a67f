cmake_minimum_required(VERSION 3.25)
project(adrc VERSION 0.1.0 LANGUAGES CXX)

# adrc: tuning and optimization workbench for (fuzzy) active disturbance rejection control of a
# wheeled mobile manipulator. All dependencies come from Debian 12 packages (see scripts/setup.sh).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ADRC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ADRC_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Version and git commit, stamped into every result file; re-stamped at every build.
set(ADRC_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/adrc/version.h)
add_custom_target(adrc_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DINPUT=${CMAKE_SOURCE_DIR}/src/common/version.h.in -DOUTPUT=${ADRC_VERSION_HEADER}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/stamp_version.cmake
  BYPRODUCTS ${ADRC_VERSION_HEADER}
  COMMENT "Stamping the version and git commit"
  VERBATIM)

set(ADRC_WARNINGS -Wall -Wextra -Wpedantic -Wno-deprecated-copy)

# The numerical core and I/O: model, controllers, trajectory, simulator, io, plots.
file(GLOB_RECURSE ADRC_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/*.cc ${CMAKE_SOURCE_DIR}/optim/*.cc)
list(FILTER ADRC_CORE_SOURCES EXCLUDE REGEX ".*/src/cli/main\\.cc$")
add_library(adrc_core STATIC ${ADRC_CORE_SOURCES})
target_include_directories(adrc_core PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(adrc_core PUBLIC Eigen3::Eigen NLopt::nlopt Ceres::ceres TBB::tbb
                                        nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
target_compile_options(adrc_core PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(adrc_core PUBLIC ADRC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(adrc_core adrc_version)

# The deployment controller (C++17, standard library only; docs/deployment.md).
add_subdirectory(runtime)
target_link_libraries(adrc_core PUBLIC adrc_runtime)

add_executable(adrc src/cli/main.cc)
target_link_libraries(adrc PRIVATE adrc_core)
target_compile_options(adrc PRIVATE ${ADRC_WARNINGS})

if(ADRC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE ADRC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cc)
  add_executable(adrc_tests ${ADRC_TEST_SOURCES})
  target_link_libraries(adrc_tests PRIVATE adrc_core GTest::gtest GTest::gtest_main)
  find_package(yaml-cpp REQUIRED)  # tests only: reading back the ROS 2 parameter export
  target_link_libraries(adrc_tests PRIVATE yaml-cpp)
  target_compile_options(adrc_tests PRIVATE ${ADRC_WARNINGS})
  target_compile_definitions(adrc_tests PRIVATE ADRC_BINARY="$<TARGET_FILE:adrc>")
  add_dependencies(adrc_tests adrc)
  include(GoogleTest)
  gtest_discover_tests(adrc_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endif()

if(ADRC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB ADRC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cc)
  add_executable(adrc_bench ${ADRC_BENCH_SOURCES})
  target_link_libraries(adrc_bench PRIVATE adrc_core benchmark::benchmark benchmark::benchmark_main)
  target_compile_options(adrc_bench PRIVATE ${ADRC_WARNINGS})
endif()
