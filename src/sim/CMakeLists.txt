# Layer sim: Scenarios and the closed-loop simulator.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(sim
  DIRS src/sim
  SOURCES
    actuator_model.cc
    closed_loop_run.cc
    closed_loop_simulator.cc
    controller_for_plant.cc
    failure_criteria.cc
    lane_simulator.cc
    plant_lanes.cc
    robot_plant.cc
    scenario.cc
    sensor_model.cc
  HEADERS
    actuator_model.h
    closed_loop_run.h
    closed_loop_simulator.h
    controller_for_plant.h
    counter_random.h
    counter_ziggurat.h
    deployment_metrics.h
    disturbance_force.h
    failure_criteria.h
    lane_simulator.h
    plant_lanes.h
    plant_step.h
    robot_plant.h
    run_metrics.h
    scenario.h
    sensor_model.h
  LAYERS control)
# The lane kernel: √ as one instruction per lane (the same bits; see the top-level CMakeLists.txt).
set_source_files_properties(plant_lanes.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)
