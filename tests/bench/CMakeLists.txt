# Tests of `exsched bench` (the runner). They run the built CLI; fake_child is
# a deliberately misbehaving stand-in for `exsched solve` (crash, hang, ...).
add_executable(bench_fake_child fake_child.cpp)
target_link_libraries(bench_fake_child PRIVATE exsched_warnings)

exsched_add_test(bench_test suite_test.cpp run_test.cpp shard_test.cpp scripts_test.cpp gaps_test.cpp views_test.cpp
  bad_results_test.cpp team_test.cpp)
target_link_libraries(bench_test PRIVATE exsched::runner)
target_compile_definitions(bench_test PRIVATE BENCH_FAKE_CHILD="$<TARGET_FILE:bench_fake_child>")
add_dependencies(bench_test bench_fake_child exsched)
