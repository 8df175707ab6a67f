# Layer io_reports: the result and report writers: run results, simulations, robustness studies
# (JSON, Markdown, traces), comparisons, tunes, Pareto fronts, identifications, traces CSV.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(io_reports
  DIRS src/io/reports
  SOURCES
    compare_json.cc
    excitation_json.cc
    identification_figure.cc
    identification_json.cc
    pareto_outputs.cc
    robustness_report_json.cc
    robustness_report_markdown.cc
    robustness_runs_json.cc
    robustness_traces_json.cc
    run_result_json.cc
    simulation_result_json.cc
    trace_csv.cc
    tune_outputs.cc
  HEADERS
    compare_json.h
    excitation_json.h
    identification_figure.h
    identification_json.h
    pareto_outputs.h
    robustness_report_json.h
    robustness_report_markdown.h
    robustness_runs_json.h
    robustness_traces_json.h
    run_result_json.h
    simulation_result_json.h
    trace_csv.h
    tune_outputs.h
  LAYERS io_inputs
  LIBS nlohmann_json::nlohmann_json)
