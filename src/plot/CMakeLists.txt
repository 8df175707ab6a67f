# Layer plot: gnuplot figures.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(plot
  DIRS src/plot
  SOURCES
    gnuplot_figures.cc
  HEADERS
    gnuplot_figures.h
  LAYERS common)
