# adrc_layer(): one static library per architectural layer, whose allowed dependencies are the
# layers it links, and a build-time check that keeps it that way.
#
#   adrc_layer(<name>
#     DIRS    <folder>...   the layer's folders, relative to the repository root (src/model)
#     SOURCES <file>...     its .cc files, relative to the current CMakeLists.txt
#     HEADERS <file>...     its .h files, likewise
#     LAYERS  <layer>...    the layers it may use (their names: common, model, …)
#     EXCLUDE <prefix>...   include prefixes it may not use although a layer it links may
#                           (adrc_runtime: io_inputs and the io layers on it leave the runtime's
#                           API to io_export); layers above it get them back only by linking a
#                           layer that allows them
#     LIBS    <target>...   the external libraries it uses (Eigen3::Eigen, TBB::tbb, …)
#     OTHER   <file>...     files of DIRS built into another target (main.cc), checked alike)
#
# defines the target adrc_<name>, linked PUBLIC to adrc_<layer> for every LAYERS entry and to
# LIBS. Before the library builds, cmake/check_layer_includes.cmake reads every file of DIRS and
# fails the build when
#   * a file includes a project header ("src/…", "optim/…", "adrc_runtime/…", "adrc/…") of a
#     layer that <name> does not link, directly or through the layers it links; or
#   * a .cc or .h file in DIRS is missing from SOURCES/HEADERS (no file escapes the check).
# The allowed set is transitive: a layer may include what the layers it links may include, less
# its EXCLUDE prefixes.
# Known include prefixes of targets that are not layers: set ADRC_LAYER_PREFIXES_<name> with
# adrc_layer_prefixes(<name> <prefix>...).

function(adrc_layer_prefixes name)
  set_property(GLOBAL PROPERTY ADRC_LAYER_PREFIXES_${name} ${ARGN})
endfunction()

function(adrc_layer name)
  cmake_parse_arguments(L "" "" "DIRS;SOURCES;HEADERS;LAYERS;EXCLUDE;LIBS;OTHER" ${ARGN})
  set(target adrc_${name})
  if(L_SOURCES)
    add_library(${target} STATIC ${L_SOURCES} ${L_HEADERS})
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE ${L_HEADERS})
    set(scope INTERFACE)
  endif()
  set(allowed ${L_DIRS})
  foreach(dep IN LISTS L_LAYERS)
    get_property(dep_prefixes GLOBAL PROPERTY ADRC_LAYER_PREFIXES_${dep})
    if(NOT dep_prefixes)
      message(FATAL_ERROR "adrc_layer(${name}): layer '${dep}' is not defined before it")
    endif()
    list(APPEND allowed ${dep_prefixes})
    if(TARGET adrc_${dep})
      target_link_libraries(${target} ${scope} adrc_${dep})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  if(L_EXCLUDE)
    list(REMOVE_ITEM allowed ${L_EXCLUDE})
  endif()
  adrc_layer_prefixes(${name} ${allowed})
  target_link_libraries(${target} ${scope} ${L_LIBS})
  if(L_SOURCES)
    target_compile_options(${target} PRIVATE ${ADRC_WARNINGS})
  endif()

  set(listed)
  foreach(f IN LISTS L_SOURCES L_HEADERS L_OTHER)
    file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND listed ${rel})
  endforeach()
  string(REPLACE ";" "|" dirs_arg "${L_DIRS}")
  string(REPLACE ";" "|" allowed_arg "${allowed}")
  string(REPLACE ";" "|" listed_arg "${listed}")
  set(stamp ${CMAKE_BINARY_DIR}/layer-checks/${name}.ok)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DLAYER=${name} -DDIRS=${dirs_arg} -DALLOWED=${allowed_arg}
            -DLISTED=${listed_arg} -DSTAMP=${stamp}
            -P ${CMAKE_SOURCE_DIR}/cmake/check_layer_includes.cmake
    DEPENDS ${L_SOURCES} ${L_HEADERS} ${L_OTHER} ${CMAKE_SOURCE_DIR}/cmake/check_layer_includes.cmake
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    COMMENT "Checking the includes of layer ${name}"
    VERBATIM)
  add_custom_target(${target}_includes DEPENDS ${stamp})
  add_dependencies(${target} ${target}_includes)
endfunction()
