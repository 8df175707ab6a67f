# The GoogleTest suite: one executable, test files mirroring the layers (tests/<layer>/).
# A new test file is added here (no globs).
add_executable(adrc_tests
  batch/batch_runner_test.cc
  batch/plant_perturbation_test.cc
  batch/run_statistics_test.cc
  cli/cli_test.cc
  cli/export_cli_test.cc
  cli/robustness_cli_test.cc
  cli/workflow_test.cc
  common/atomic_file_test.cc
  control/extended_state_observer_test.cc
  control/fal_test.cc
  control/feedback_linearization_test.cc
  control/fuzzy_gain_scheduler_test.cc
  io/json_schema_test.cc
  io/scenario_json_test.cc
  model/fast_sincos_test.cc
  model/mobile_manipulator_test.cc
  model/model_parameter_table_test.cc
  optim/gain_tuner_test.cc
  optim/identification_bad_input_test.cc
  optim/identification_parameters_test.cc
  optim/identification_test.cc
  plot/gnuplot_figures_test.cc
  runtime/runtime_controller_test.cc
  sim/closed_loop_simulator_test.cc
)
target_link_libraries(adrc_tests PRIVATE adrc_cli GTest::gtest GTest::gtest_main)
find_package(yaml-cpp REQUIRED)  # tests only: reading back the ROS 2 parameter export
target_link_libraries(adrc_tests PRIVATE yaml-cpp)
target_compile_options(adrc_tests PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(adrc_tests PRIVATE ADRC_BINARY="$<TARGET_FILE:adrc>"
                                              ADRC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(adrc_tests adrc)
set_target_properties(adrc_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
include(GoogleTest)
gtest_discover_tests(adrc_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
