# Layer io_export: deployment exports of a gain set (adrc export: JSON, C++ header, ROS 2
# parameters, fuzzy tables), the only io layer that includes the runtime's API (adrc_runtime/).
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(io_export
  DIRS src/io/export
  SOURCES
    fuzzy_export.cc
    gain_export.cc
    gain_export_cpp.cc
    gain_export_ros2.cc
    gain_export_shared.cc
  HEADERS
    fuzzy_export.h
    gain_export.h
    gain_export_shared.h
  LAYERS io_inputs runtime version_header
  LIBS nlohmann_json::nlohmann_json)
