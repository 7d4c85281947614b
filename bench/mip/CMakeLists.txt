# Benchmarks of the exact backends (results/mip/README.md).
add_executable(exsched_mip_bench ${CMAKE_CURRENT_SOURCE_DIR}/mip_bench.cpp)
target_link_libraries(exsched_mip_bench PRIVATE exsched::solvers exsched::problems CLI11::CLI11 exsched_warnings)

