# A robot project using the runtime controller, built by tests/runtime/consumer_test.cmake
# against an installed runtime (find_package) or its source folder (add_subdirectory).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake -S . -B build -DADRC_RUNTIME_SOURCE_DIR=<repo>/runtime
cmake_minimum_required(VERSION 3.16)
project(adrc_runtime_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)  # a consumer may use a later standard than the runtime's C++17
set(CMAKE_CXX_STANDARD_REQUIRED ON)

set(ADRC_RUNTIME_SOURCE_DIR "" CACHE PATH "runtime/ folder to add_subdirectory (empty: find_package)")
if(ADRC_RUNTIME_SOURCE_DIR)
  # The folder is outside this project, so add_subdirectory needs a binary directory.
  add_subdirectory(${ADRC_RUNTIME_SOURCE_DIR} ${CMAKE_BINARY_DIR}/adrc_runtime)
else()
  set(ADRC_RUNTIME_WANTED_VERSION 1 CACHE STRING "version asked of find_package (tests: 2 fails)")
  find_package(adrc_runtime ${ADRC_RUNTIME_WANTED_VERSION} REQUIRED)
endif()

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE adrc_runtime::adrc_runtime)
