# Builds and runs the consumer project tests/runtime/consumer against the runtime controller
# the way a robot project would (docs/deployment.md § "Using the runtime in a CMake project"):
#   MODE=install:      configure runtime/ on its own, build it, `cmake --install` it into a
#                      temporary prefix, then the consumer with find_package(adrc_runtime)
#                      and CMAKE_PREFIX_PATH=<prefix>;
#   MODE=subdirectory: the consumer add_subdirectory()s runtime/ with a binary directory.
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch dir> -DMODE=install|subdirectory
#         [-DGENERATOR=…] [-DCXX_COMPILER=…] -P consumer_test.cmake
# Fails (FATAL_ERROR) with the failing step's output; prints the consumer's torque line.
foreach(var SOURCE_DIR WORK_DIR MODE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer_test.cmake: -D${var}=… is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(generator_args)
if(GENERATOR)
  list(APPEND generator_args -G ${GENERATOR})
endif()
if(CXX_COMPILER)
  list(APPEND generator_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(consumer_args -S ${SOURCE_DIR}/tests/runtime/consumer -B ${WORK_DIR}/consumer-build
    ${generator_args} -DCMAKE_BUILD_TYPE=Release)
if(MODE STREQUAL "install")
  set(prefix ${WORK_DIR}/prefix)
  run_step("configuring runtime/ standalone" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/runtime
           -B ${WORK_DIR}/runtime-build ${generator_args} -DCMAKE_BUILD_TYPE=Release)
  run_step("building runtime/" ${CMAKE_COMMAND} --build ${WORK_DIR}/runtime-build)
  run_step("installing runtime/" ${CMAKE_COMMAND} --install ${WORK_DIR}/runtime-build
           --prefix ${prefix})
  foreach(installed include/adrc_runtime/controller.h include/adrc_runtime/gains.h)
    if(NOT EXISTS ${prefix}/${installed})
      message(FATAL_ERROR "not installed: ${installed}")
    endif()
  endforeach()
  list(APPEND consumer_args -DCMAKE_PREFIX_PATH=${prefix})
  # The version file (SameMajorVersion) refuses another major version.
  execute_process(COMMAND ${CMAKE_COMMAND} ${consumer_args} -DADRC_RUNTIME_WANTED_VERSION=2
                          -B ${WORK_DIR}/consumer-v2-build
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(rc EQUAL 0 OR NOT out MATCHES "compatible with requested version \"2\"")
    message(FATAL_ERROR "find_package(adrc_runtime 2) did not refuse version 1 (${rc}):\n${out}")
  endif()
elseif(MODE STREQUAL "subdirectory")
  list(APPEND consumer_args -DADRC_RUNTIME_SOURCE_DIR=${SOURCE_DIR}/runtime)
else()
  message(FATAL_ERROR "MODE must be install or subdirectory, not '${MODE}'")
endif()
run_step("configuring the consumer" ${CMAKE_COMMAND} ${consumer_args})
run_step("building the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer-build)
if(MODE STREQUAL "subdirectory")
  # In someone else's build the runtime's warnings are not errors (a newer compiler's new
  # warning must not break it).
  file(STRINGS ${WORK_DIR}/consumer-build/CMakeCache.txt werror REGEX "^ADRC_RUNTIME_WERROR:")
  if(NOT werror STREQUAL "ADRC_RUNTIME_WERROR:BOOL=OFF")
    message(FATAL_ERROR "add_subdirectory consumer: expected ADRC_RUNTIME_WERROR OFF, got '${werror}'")
  endif()
endif()
run_step("running the consumer" ${WORK_DIR}/consumer-build/consumer)
message(STATUS "consumer (${MODE}): ${step_output}")
