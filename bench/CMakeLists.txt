# Benchmarks; never run as tests. Results and commands are in docs/performance.md.
add_executable(dmls-bench-powder-bed powder_bed.cpp)
target_compile_definitions(dmls-bench-powder-bed PRIVATE
  DMLS_BENCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(dmls-bench-powder-bed PRIVATE dmls_engine dmls_warnings CLI11::CLI11 fmt::fmt)

add_executable(dmls-bench-thermal thermal_stage.cpp)
target_compile_definitions(dmls-bench-thermal PRIVATE
  DMLS_BENCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(dmls-bench-thermal PRIVATE dmls_engine dmls_warnings CLI11::CLI11 fmt::fmt)

add_executable(dmls-bench-core-to-core core_to_core.cpp)
target_link_libraries(dmls-bench-core-to-core PRIVATE dmls_warnings CLI11::CLI11 fmt::fmt Threads::Threads)
