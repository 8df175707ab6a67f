# Layer io: The only place JSON and CSV live: scenarios, gain sets, results, reports, logs, exports.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(io
  DIRS src/io
  SOURCES
    excitation_json.cc
    fuzzy_export.cc
    gain_export.cc
    gain_export_cpp.cc
    gain_export_ros2.cc
    gain_export_shared.cc
    gain_set_json.cc
    hardware_provenance.cc
    identification_figure.cc
    identification_json.cc
    identification_log.cc
    json_reader.cc
    model_parameters_json.cc
    perturbation_json.cc
    plant_hardware_json.cc
    compare_json.cc
    robustness_report_json.cc
    robustness_report_markdown.cc
    robustness_runs_json.cc
    run_result_json.cc
    scenario_json.cc
    search_space_json.cc
    simulation_result_json.cc
    trace_csv.cc
    tune_job_json.cc
    tune_outputs.cc
  HEADERS
    excitation_json.h
    fuzzy_export.h
    gain_export.h
    gain_export_shared.h
    gain_set_json.h
    hardware_provenance.h
    identification_figure.h
    identification_json.h
    identification_log.h
    json_reader.h
    model_parameters_json.h
    perturbation_json.h
    plant_hardware_json.h
    compare_json.h
    robustness_report_json.h
    robustness_report_markdown.h
    robustness_runs_json.h
    run_result_json.h
    scenario_json.h
    search_space_json.h
    simulation_result_json.h
    trace_csv.h
    tune_job_json.h
    tune_outputs.h
  LAYERS optim version_header
  LIBS nlohmann_json::nlohmann_json)
