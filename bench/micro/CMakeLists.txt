# Google Benchmark micro-benchmarks of the hot paths (results/latency/README.md).
add_executable(exsched_micro
  ${CMAKE_CURRENT_SOURCE_DIR}/synthetic_gap.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hill_climb_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mip_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/timing_bench.cpp)
target_link_libraries(exsched_micro PRIVATE exsched::solvers exsched::problems benchmark::benchmark
  exsched_warnings)
