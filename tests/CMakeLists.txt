# The GoogleTest suite: one executable, test files mirroring the layers (tests/<layer>/).
# A new test file is added here (no globs).
add_executable(adrc_tests
  batch/batch_runner_test.cc
  batch/controller_comparison_test.cc
  batch/deployment_summary_test.cc
  batch/gathering_evaluator_test.cc
  batch/hardware_perturbation_test.cc
  batch/identified_distribution_test.cc
  batch/lanes_per_task_test.cc
  batch/paired_deployment_test.cc
  batch/plant_perturbation_test.cc
  batch/robustness_study_test.cc
  batch/run_statistics_test.cc
  batch/study_memory_test.cc
  cli/cli_test.cc
  cli/early_refusal_cli_test.cc
  cli/export_cli_test.cc
  cli/failure_cli_test.cc
  cli/hardware_cli_test.cc
  cli/interrupt_cli_test.cc
  cli/main_job_test.cc
  cli/perturb_from_cli_test.cc
  cli/robustness_cli_test.cc
  cli/signals_cli_test.cc
  cli/tune_constraints_cli_test.cc
  cli/tune_resume_cli_test.cc
  distributed/wire_format_test.cc
  # adrc-mpi's wire records are plain C++ (no MPI): built here too, so the suite needs no MPI.
  ${CMAKE_SOURCE_DIR}/src/distributed/wire_format.cc
  cli/workflow_test.cc
  common/atomic_file_test.cc
  common/available_memory_test.cc
  common/output_marker_test.cc
  control/characteristic_quartic_lanes_test.cc
  control/computed_torque_controller_test.cc
  control/controller_gains_test.cc
  control/gain_field_table_test.cc
  control/controller_test.cc
  control/extended_state_observer_test.cc
  control/fal_test.cc
  control/feedback_linearization_test.cc
  control/fuzzy_adrc_controller_test.cc
  control/fuzzy_gain_scheduler_test.cc
  control/linear_adrc_controller_test.cc
  control/adrc_law_lanes_test.cc
  control/linearization_lanes_test.cc
  io/committed_results_test.cc
  io/export/fuzzy_export_test.cc
  io/export/gain_export_test.cc
  io/inputs/hardware_provenance_test.cc
  io/inputs/identified_distribution_json_test.cc
  io/inputs/perturbation_json_test.cc
  io/inputs/scenario_json_test.cc
  io/inputs/tune_job_json_test.cc
  io/json/json_reader_test.cc
  io/json_schema_test.cc
  io/reports/identification_outputs_test.cc
  io/reports/robustness_report_test.cc
  io/reports/robustness_traces_json_test.cc
  io/reports/run_record_test.cc
  io/reports/simulation_result_json_test.cc
  model/fast_power_lanes_test.cc
  model/fast_power_test.cc
  model/fast_sincos_test.cc
  model/fast_sincos_lanes_test.cc
  model/instruction_set_test.cc
  model/mobile_manipulator_test.cc
  model/model_parameter_table_test.cc
  model/simd_lanes_test.cc
  model/small_linear_solve_test.cc
  model/small_products_test.cc
  optim/constrained_tune_test.cc
  optim/deployment_constraint_test.cc
  optim/gain_tuner_test.cc
  optim/identification_bad_input_test.cc
  optim/identification_differentiator_test.cc
  optim/identification_identifiability_test.cc
  optim/identification_job_test.cc
  optim/identification_stages_test.cc
  optim/identification_parameters_test.cc
  optim/identification_test.cc
  optim/pareto_front_test.cc
  optim/search_space_test.cc
  optim/tune_diagnostics_test.cc
  optim/tune_job_test.cc
  optim/tuning_objective_test.cc
  plot/gnuplot_figures_test.cc
  plot/robustness_figures_test.cc
  plot/run_figures_test.cc
  plot/torque_and_compare_figures_test.cc
  plot/tracking_error_test.cc
  runtime/runtime_controller_test.cc
  sim/actuator_model_test.cc
  sim/closed_loop_simulator_test.cc
  sim/controller_for_plant_test.cc
  sim/hardware_in_the_loop_test.cc
  sim/lane_simulator_test.cc
  sim/plant_lanes_test.cc
  sim/feedforward_test.cc
  sim/scenario_test.cc
  sim/sensor_model_test.cc
  trajectory/task_trajectory_test.cc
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

# The layer check itself (cmake/check_layer_includes.cmake), on the fixture in
# tests/data/layer_check: src/low includes src/high, which it does not link.
set(ADRC_LAYER_CHECK cmake/check_layer_includes.cmake)
set(ADRC_LAYER_FIXTURE ${CMAKE_SOURCE_DIR}/tests/data/layer_check)
add_test(NAME LayerCheck.RefusesAnIncludeOfALayerNotLinked
  COMMAND ${CMAKE_COMMAND} -DLAYER=low -DDIRS=src/low -DALLOWED=src/low -DLISTED=src/low/upward.h
          -DSTAMP=${CMAKE_BINARY_DIR}/layer-check-fixture-low.ok -P ${CMAKE_SOURCE_DIR}/${ADRC_LAYER_CHECK}
  WORKING_DIRECTORY ${ADRC_LAYER_FIXTURE})
set_tests_properties(LayerCheck.RefusesAnIncludeOfALayerNotLinked PROPERTIES
  PASS_REGULAR_EXPRESSION "src/low/upward.h:6: includes \"src/high/thing.h\"")
add_test(NAME LayerCheck.RefusesAFileNotListed
  COMMAND ${CMAKE_COMMAND} -DLAYER=high -DDIRS=src/high -DALLOWED=src/high|src/low -DLISTED=
          -DSTAMP=${CMAKE_BINARY_DIR}/layer-check-fixture-high.ok -P ${CMAKE_SOURCE_DIR}/${ADRC_LAYER_CHECK}
  WORKING_DIRECTORY ${ADRC_LAYER_FIXTURE})
set_tests_properties(LayerCheck.RefusesAFileNotListed PROPERTIES
  PASS_REGULAR_EXPRESSION "src/high/thing.h: not listed in the CMakeLists.txt of layer high")
add_test(NAME LayerCheck.AcceptsAnIncludeOfALinkedLayer
  COMMAND ${CMAKE_COMMAND} -DLAYER=high -DDIRS=src/high -DALLOWED=src/high|src/low
          -DLISTED=src/high/thing.h -DSTAMP=${CMAKE_BINARY_DIR}/layer-check-fixture-high.ok
          -P ${CMAKE_SOURCE_DIR}/${ADRC_LAYER_CHECK}
  WORKING_DIRECTORY ${ADRC_LAYER_FIXTURE})

# The io layers' own allowed sets (src/io/*/CMakeLists.txt, as the build checks them) on
# fixtures that reach where they may not: a sub-layer of io including one above it or beside it,
# or the runtime's API outside io_export. `refused`: the lines the check must name; `accepted`:
# lines of the same file it must not (what the layer links).
function(adrc_io_layer_check_test name layer file refused accepted)
  get_property(allowed GLOBAL PROPERTY ADRC_LAYER_PREFIXES_${layer})
  string(REPLACE ";" "|" allowed "${allowed}")
  get_filename_component(dir ${file} DIRECTORY)
  add_test(NAME LayerCheck.${name}
    COMMAND ${CMAKE_COMMAND} -DLAYER=${layer} -DDIRS=${dir} -DALLOWED=${allowed} -DLISTED=${file}
            -DSTAMP=${CMAKE_BINARY_DIR}/layer-check-fixture-${layer}.ok
            -P ${CMAKE_SOURCE_DIR}/${ADRC_LAYER_CHECK}
    WORKING_DIRECTORY ${ADRC_LAYER_FIXTURE})
  set_tests_properties(LayerCheck.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${refused}"
                       FAIL_REGULAR_EXPRESSION "${accepted}")
endfunction()
adrc_io_layer_check_test(IoJsonRefusesAnInputFormat io_json src/io/json/reaches_inputs.h
  "Layer check failed for io_json:.*reaches_inputs.h:4: includes[ \n]+\"src/io/inputs/scenario_json.h\""
  "reaches_inputs.h:[0-3]:")
adrc_io_layer_check_test(IoInputsRefusesReportsExportsAndTheRuntime io_inputs
  src/io/inputs/reaches_up.h
  "Layer check failed for io_inputs:.*reaches_up.h:6: includes[ \n]+\"src/io/reports/run_result_json.h\".*reaches_up.h:7: includes[ \n]+\"src/io/export/gain_export.h\".*reaches_up.h:8: includes[ \n]+\"adrc_runtime/gains.h\""
  "reaches_up.h:5:")
adrc_io_layer_check_test(IoReportsRefusesExportsAndTheRuntime io_reports
  src/io/reports/reaches_export.h
  "Layer check failed for io_reports:.*reaches_export.h:6: includes[ \n]+\"src/io/export/gain_export.h\".*reaches_export.h:7: includes[ \n]+\"adrc_runtime/gains.h\""
  "reaches_export.h:5:")
adrc_io_layer_check_test(IoExportRefusesReportsButNotTheRuntime io_export
  src/io/export/reaches_reports.h
  "Layer check failed for io_export:.*reaches_reports.h:6: includes[ \n]+\"src/io/reports/run_result_json.h\""
  "reaches_reports.h:[45]:")

# The JSON Schemas through an independent validator (Debian's python3-jsonschema), as
# docs/deployment.md tells a user to run it; skipped (77) when it is not installed.
add_test(NAME JsonSchema.AnIndependentValidatorAcceptsTheShippedFilesAndRefusesBrokenOnes
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/io/validate_with_jsonschema.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(JsonSchema.AnIndependentValidatorAcceptsTheShippedFilesAndRefusesBrokenOnes
  PROPERTIES SKIP_RETURN_CODE 77)

# The runtime controller as a robot project uses it (tests/runtime/consumer_test.cmake):
# installed and found with find_package(adrc_runtime), and by add_subdirectory.
foreach(mode install subdirectory)
  add_test(NAME RuntimeConsumer.BuildsAndRunsWith_${mode}
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_BINARY_DIR}/runtime-consumer-${mode} -DMODE=${mode}
            -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
            -P ${CMAKE_SOURCE_DIR}/tests/runtime/consumer_test.cmake)
  set_tests_properties(RuntimeConsumer.BuildsAndRunsWith_${mode} PROPERTIES
    TIMEOUT 120)
endforeach()

# adrc-mpi under mpirun (tests/mpi/mpi_test.sh): identical outputs for 1, 2 and 3 ranks (a
# study, a tune, a sweep with its points at once), a killed rank, an input error, Ctrl-C. Skipped (77) only when MPI was not found at configure time.
foreach(case robustness tune pareto killed-rank input-error interrupt)
  if(TARGET adrc-mpi)
    add_test(NAME Mpi.${case}
      COMMAND bash ${CMAKE_SOURCE_DIR}/tests/mpi/mpi_test.sh ${case} $<TARGET_FILE:adrc>
              $<TARGET_FILE:adrc-mpi> ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  else()
    add_test(NAME Mpi.${case}
      COMMAND ${CMAKE_COMMAND} -E echo "MPI not found at configure time: Mpi.${case} disabled")
    set_tests_properties(Mpi.${case} PROPERTIES DISABLED TRUE)
  endif()
  set_tests_properties(Mpi.${case} PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 PROCESSORS 2)
endforeach()
