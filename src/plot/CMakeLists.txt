# Layer plot: gnuplot figures.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(plot
  DIRS src/plot
  SOURCES
    compare_figures.cc
    controller_styles.cc
    csv_columns.cc
    gnuplot_figures.cc
    identification_figures.cc
    motion_figures.cc
    robustness_figures.cc
    run_figures.cc
    torque_figures.cc
    tracking_error.cc
    tune_figures.cc
  HEADERS
    compare_figures.h
    controller_styles.h
    csv_columns.h
    gnuplot_figures.h
    identification_figures.h
    motion_figures.h
    robustness_figures.h
    run_figures.h
    torque_figures.h
    tracking_error.h
    tune_figures.h
  LAYERS common)
