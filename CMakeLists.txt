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

# Floating point: no FMA contraction anywhere (g++ contracts by default, even in ISO mode,
# wherever the target has FMA; the AVX-512 lane kernels have it), so that a run gets the same
# bits on every instruction set and in every lane (src/model/simd_lanes.h). The lane kernels'
# files add -fno-math-errno (src/sim, src/control), so that √ is one instruction per lane; it
# gives the same bits, but elsewhere it costs: the scalar RK4 takes 21 % more instructions
# with it (callgrind), so it is not global.
add_compile_options(-ffp-contract=off)

# One static library per layer, each linking only the layers it may use (cmake/adrc_layer.cmake
# checks every include at build time). From the bottom:
#   common ← model ← trajectory ← control ← sim ← batch ← optim ←┐
#   common ← io_json ←────────────────────────────────────── io_inputs ← io_reports ←┐
#                                        io_inputs, runtime ← io_export ←────────── io ← cli
#   common ← plot ←──────────────────────────────────────────────────────────────────────┘
# src/io is split by concern (src/io/CMakeLists.txt): io_json (JSON plumbing), io_inputs (the
# formats a user gives), io_reports (result and report writers), io_export (deployment exports,
# the only io layer that includes the runtime's API); io is all four, for cli.
# (runtime, the deployment controller, stands apart: standard library only; model and control
# use its headers; distributed, adrc-mpi's layer, sits on cli and alone links MPI).
# README.md § "What is where" draws the same.
include(cmake/adrc_layer.cmake)

# The deployment controller (C++17, standard library only; docs/deployment.md).
add_subdirectory(runtime)
adrc_layer_prefixes(runtime adrc_runtime)
add_library(adrc_version_header INTERFACE)  # the generated adrc/version.h
target_include_directories(adrc_version_header INTERFACE ${CMAKE_BINARY_DIR}/generated)
adrc_layer_prefixes(version_header adrc)

add_subdirectory(src/common)
target_include_directories(adrc_common PUBLIC ${CMAKE_SOURCE_DIR})
add_subdirectory(src/model)
add_subdirectory(src/trajectory)
add_subdirectory(src/control)
add_subdirectory(src/sim)
add_subdirectory(src/batch)
add_subdirectory(optim)
add_subdirectory(src/plot)
add_subdirectory(src/io)
add_dependencies(adrc_io_json adrc_version)
add_dependencies(adrc_io_export adrc_version)
# The built-in search spaces (optim/spaces/) are found next to the sources.
target_compile_definitions(adrc_io_inputs PRIVATE ADRC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_subdirectory(src/cli)
add_dependencies(adrc_cli adrc_version)

add_executable(adrc src/cli/main.cc)
target_link_libraries(adrc PRIVATE adrc_cli)
target_compile_options(adrc PRIVATE ${ADRC_WARNINGS})

# The MPI executable adrc-mpi (docs/scaling.md): built when Open MPI is found (Debian:
# libopenmpi-dev, openmpi-bin; scripts/install-deps.sh installs them). adrc and the tests never
# link MPI; without it the MPI tests are skipped (tests/mpi/CMakeLists.txt).
option(ADRC_WITH_MPI "Build adrc-mpi when MPI is found" ON)
if(ADRC_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  add_subdirectory(src/distributed)
  add_dependencies(adrc_distributed adrc_version)
else()
  message(STATUS "MPI not found (or ADRC_WITH_MPI=OFF): adrc-mpi is not built, Mpi.* tests disabled")
endif()

if(ADRC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(ADRC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
