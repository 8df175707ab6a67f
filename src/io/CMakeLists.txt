# The io layers: the only place JSON and CSV live, split by concern (each its own library):
#   io_json     JSON plumbing                                        links common
#   io_inputs   the formats a user gives (scenarios, gain sets, …)   links io_json, optim
#   io_reports  result and report writers (JSON, CSV, Markdown)      links io_inputs
#   io_export   deployment exports (the runtime's API)               links io_inputs, runtime
#   io          all of them, for the layers above (cli)
# See cmake/adrc_layer.cmake for what the layer check enforces.
add_subdirectory(json)
add_subdirectory(inputs)
add_subdirectory(reports)
add_subdirectory(export)
adrc_layer(io
  DIRS src/io
  LAYERS io_reports io_export)
