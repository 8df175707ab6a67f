# Layer sim: Scenarios and the closed-loop simulator.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(sim
  DIRS src/sim
  SOURCES
    closed_loop_simulator.cc
    scenario.cc
  HEADERS
    closed_loop_simulator.h
    counter_random.h
    run_metrics.h
    scenario.h
  LAYERS control)
