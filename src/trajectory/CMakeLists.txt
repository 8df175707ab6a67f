# Layer trajectory: Desired task trajectories X_d(t).
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(trajectory
  DIRS src/trajectory
  SOURCES
    task_trajectory.cc
  HEADERS
    task_sample.h
    task_trajectory.h
  LAYERS model
  LIBS Eigen3::Eigen)
