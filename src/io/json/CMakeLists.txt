# Layer io_json: the JSON plumbing every io layer shares: strict reading with JSON paths in the
# messages (json_reader), the small writing pieces, the "program" record and DumpJson.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(io_json
  DIRS src/io/json
  SOURCES
    json_reader.cc
    json_writing.cc
  HEADERS
    json_reader.h
    json_writing.h
  LAYERS common version_header
  LIBS nlohmann_json::nlohmann_json)
