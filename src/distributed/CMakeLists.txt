# Layer distributed: the MPI executable adrc-mpi (same commands as adrc), whose rank 0 runs the
# command line and hands its batches of runs to the other ranks (docs/scaling.md). Only this
# layer and adrc-mpi link MPI; adrc and the test binary do not.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(distributed
  DIRS src/distributed
  SOURCES
    batch_server.cc
    mpi_run_evaluator.cc
    wire_format.cc
  HEADERS
    batch_server.h
    mpi_protocol.h
    mpi_run_evaluator.h
    wire_format.h
  OTHER mpi_main.cc  # the adrc-mpi executable
  LAYERS cli
  LIBS MPI::MPI_CXX TBB::tbb)

add_executable(adrc-mpi mpi_main.cc)
target_link_libraries(adrc-mpi PRIVATE adrc_distributed)
target_compile_options(adrc-mpi PRIVATE ${ADRC_WARNINGS})
set_target_properties(adrc-mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
