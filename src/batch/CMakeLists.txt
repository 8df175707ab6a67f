# Layer batch: Batches of runs in parallel (oneTBB), plant perturbations, robustness statistics.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(batch
  DIRS src/batch
  SOURCES
    batch_runner.cc
    controller_comparison.cc
    deployment_summary.cc
    gathering_evaluator.cc
    hardware_perturbation.cc
    identified_distribution.cc
    lanes_per_task.cc
    plant_perturbation.cc
    paired_deployment.cc
    robustness_analysis.cc
    robustness_study.cc
    run_record.cc
    run_statistics.cc
    study_memory.cc
  HEADERS
    batch_runner.h
    run_evaluator.h
    controller_comparison.h
    deployment_summary.h
    gathering_evaluator.h
    hardware_perturbation.h
    identified_distribution.h
    lanes_per_task.h
    plant_perturbation.h
    paired_deployment.h
    robustness_analysis.h
    robustness_study.h
    run_record.h
    run_statistics.h
    study_memory.h
  LAYERS sim
  LIBS TBB::tbb)
