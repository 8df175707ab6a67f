# Layer cli: The adrc command's subcommands: parse, call, print.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(cli
  DIRS src/cli
  SOURCES
    cli_common.cc
    command_line.cc
    compare_command.cc
    excite_command.cc
    export_command.cc
    gain_files.cc
    identify_command.cc
    interrupt.cc
    perturb_from.cc
    robustness_command.cc
    run_engine.cc
    simulate_command.cc
    tune_command.cc
    tune_pareto.cc
  HEADERS
    cli_common.h
    command_line.h
    compare_command.h
    excite_command.h
    export_command.h
    gain_files.h
    identify_command.h
    interrupt.h
    perturb_from.h
    robustness_command.h
    run_engine.h
    simulate_command.h
    tune_command.h
    tune_pareto.h
  OTHER main.cc  # the adrc executable (top-level CMakeLists.txt)
  LAYERS io plot version_header
  LIBS CLI11::CLI11 TBB::tbb)
