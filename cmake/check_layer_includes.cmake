# Build-time check of one layer's includes (see cmake/adrc_layer.cmake). Run as
#   cmake -DLAYER=name -DDIRS=a|b -DALLOWED=p|q -DLISTED=f|g -DSTAMP=file -P this
# from the repository root. Fails with one line per offending include:
#   src/io/foo.cc:12: includes "src/cli/bar.h" (layer folder src/cli), which layer io does not
#   link; io may include src/io, src/common, …
cmake_minimum_required(VERSION 3.25)  # CMP0007: empty lines count, so line numbers are right
string(REPLACE "|" ";" dirs "${DIRS}")
string(REPLACE "|" ";" allowed "${ALLOWED}")
string(REPLACE "|" ";" listed "${LISTED}")

set(errors "")
foreach(dir IN LISTS dirs)
  file(GLOB files LIST_DIRECTORIES false RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
       ${dir}/*.h ${dir}/*.cc)
  foreach(f IN LISTS files)
    if(NOT f IN_LIST listed)
      string(APPEND errors "${f}: not listed in the CMakeLists.txt of layer ${LAYER}\n")
    endif()
    file(STRINGS ${f} lines ENCODING UTF-8)
    set(line_no 0)
    foreach(line IN LISTS lines)
      math(EXPR line_no "${line_no} + 1")
      if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\"")
        continue()
      endif()
      set(inc "${CMAKE_MATCH_1}")
      if(NOT inc MATCHES "^(src/|optim/|adrc_runtime/|adrc/)")
        continue()
      endif()
      set(ok FALSE)
      foreach(prefix IN LISTS allowed)
        string(LENGTH "${prefix}/" n)
        string(SUBSTRING "${inc}" 0 ${n} head)
        if(head STREQUAL "${prefix}/")
          set(ok TRUE)
          break()
        endif()
      endforeach()
      if(NOT ok)
        get_filename_component(owner "${inc}" DIRECTORY)
        string(APPEND errors "${f}:${line_no}: includes \"${inc}\" (folder ${owner}), which "
               "layer ${LAYER} does not link; it may include ${allowed}\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(errors)
  string(REPLACE ";" ", " errors "${errors}")
  message(FATAL_ERROR "Layer check failed for ${LAYER}:\n${errors}")
endif()
file(WRITE ${STAMP} "ok\n")
