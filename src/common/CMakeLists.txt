# Layer common: The foundation: input errors, message prefixes, number formatting, atomic files, hashing, did-you-mean.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(common
  DIRS src/common
  SOURCES
    atomic_file.cc
    available_memory.cc
    closest_match.cc
    number_format.cc
    output_marker.cc
    temp_file_sweep.cc
  HEADERS
    atomic_file.h
    available_memory.h
    closest_match.h
    fnv1a.h
    input_error.h
    message_prefix.h
    number_format.h
    output_marker.h
    temp_file_sweep.h
    text_width.h
  LIBS Threads::Threads)
