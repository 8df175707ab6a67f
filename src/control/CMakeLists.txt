# Layer control: The control laws: ESO, fal, fuzzy scheduler, feedback linearization, the four controllers.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(control
  DIRS src/control
  SOURCES
    adrc_law.cc
    adrc_law_lanes.cc
    adrc_observer_bank.cc
    controller_factory.cc
    controller_gains.cc
    extended_state_observer.cc
    feedback_linearization.cc
    fuzzy_adrc_controller.cc
    fuzzy_gain_scheduler.cc
    gain_field_table.cc
    linear_adrc_controller.cc
    linearization_lanes.cc
    runtime_controller_adapter.cc
  HEADERS
    adrc_law.h
    adrc_law_lanes.h
    adrc_observer_bank.h
    characteristic_quartic_lanes.h
    computed_torque_controller.h
    controller.h
    controller_gains.h
    extended_state_observer.h
    fal.h
    feedback_linearization.h
    fuzzy_adrc_controller.h
    fuzzy_gain_scheduler.h
    gain_field_table.h
    linear_adrc_controller.h
    linearization_lanes.h
    linearization_point.h
    prepared_point_law.h
    runtime_controller_adapter.h
  LAYERS model trajectory runtime)
# The lane kernel: √ as one instruction per lane (the same bits; see the top-level CMakeLists.txt).
set_source_files_properties(adrc_law_lanes.cc linearization_lanes.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)
