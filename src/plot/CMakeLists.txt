# Layer plot: gnuplot figures.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(plot
  DIRS src/plot
  SOURCES
    compare_figures.cc
    gnuplot_figures.cc
    identification_figures.cc
    robustness_figures.cc
    run_figures.cc
    tune_figures.cc
  HEADERS
    compare_figures.h
    gnuplot_figures.h
    identification_figures.h
    robustness_figures.h
    run_figures.h
    tune_figures.h
  LAYERS common)
