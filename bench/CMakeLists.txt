# Google Benchmark targets, one file per hot path (README.md § Speed).
add_executable(adrc_bench
  batch_bench.cc
  closed_loop_bench.cc
  fuzzy_gain_scheduler_bench.cc
  identification_bench.cc
  lane_bench.cc
  runtime_controller_bench.cc
  tuning_bench.cc
)
target_link_libraries(adrc_bench PRIVATE adrc_cli benchmark::benchmark benchmark::benchmark_main)
target_compile_options(adrc_bench PRIVATE ${ADRC_WARNINGS})
target_compile_definitions(adrc_bench PRIVATE ADRC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(adrc_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})  # ./build/adrc_bench

# The round trip of adrc-mpi's chunk messages (docs/scaling.md); with MPI only.
if(TARGET adrc_distributed)
  add_executable(adrc_mpi_message_bench mpi_message_bench.cc)
  target_link_libraries(adrc_mpi_message_bench PRIVATE adrc_distributed)
  target_compile_options(adrc_mpi_message_bench PRIVATE ${ADRC_WARNINGS})
  set_target_properties(adrc_mpi_message_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
