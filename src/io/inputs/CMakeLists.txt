# Layer io_inputs: the formats a user gives the program, read strictly and written back the same
# way: scenarios (their controller object and trajectory CSV), gain sets, model files,
# perturbations, identified distributions, search spaces, tune jobs, logs. Not the runtime's API
# (EXCLUDE: its headers are included by io_export alone, though the layers below use them).
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(io_inputs
  DIRS src/io/inputs
  SOURCES
    controller_json.cc
    gain_set_json.cc
    hardware_provenance.cc
    identification_log.cc
    identified_distribution_json.cc
    model_file_json.cc
    model_parameters_json.cc
    perturbation_json.cc
    plant_hardware_json.cc
    scenario_json.cc
    search_space_json.cc
    trajectory_csv.cc
    tune_job_json.cc
  HEADERS
    controller_json.h
    gain_set_json.h
    hardware_provenance.h
    identification_log.h
    identified_distribution_json.h
    model_file_json.h
    model_parameters_json.h
    perturbation_json.h
    plant_hardware_json.h
    scenario_json.h
    search_space_json.h
    trajectory_csv.h
    tune_job_json.h
  EXCLUDE adrc_runtime
  LAYERS io_json optim
  LIBS nlohmann_json::nlohmann_json)
