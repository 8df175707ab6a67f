# Layer model: Kinematics and Lagrange dynamics of the mobile manipulator, templated on the scalar.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(model
  DIRS src/model
  SOURCES
    instruction_set.cc
    model_parameters.cc
  HEADERS
    fast_power.h
    fast_power_lanes.h
    fast_sincos.h
    fast_sincos_lanes.h
    instruction_set.h
    lane_parameters.h
    mobile_manipulator.h
    model_parameter_table.h
    model_parameters.h
    simd_lanes.h
    small_linear_solve.h
    small_products.h
    task_space.h
  LAYERS common runtime
  LIBS Eigen3::Eigen)
