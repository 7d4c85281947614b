# libFuzzer targets (docs/reliability.md), built in the sanitizer build (the
# debug preset: clang, ASan + UBSan) beside the tests; scripts/fuzz.sh builds
# and runs them.
# Coverage instrumentation (-fsanitize=fuzzer-no-link) goes where the fuzzed
# code is: the problems library (readers, checker) and the runner (suites,
# results, reports). The tests link the same instrumented libraries; outside a
# fuzz target the coverage callbacks are the sanitizer runtime's no-ops.
target_compile_options(exsched_problems PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(exsched_runner PRIVATE -fsanitize=fuzzer-no-link)

add_library(exsched_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(exsched_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(exsched_fuzz_support PUBLIC EXSCHED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(exsched_fuzz_support PUBLIC exsched::runner exsched::solvers exsched::problems PRIVATE exsched_warnings)

set(EXSCHED_FUZZ_TARGETS optw tsptw problem_json solution_json suite_json results_jsonl door_model check)
foreach(t ${EXSCHED_FUZZ_TARGETS})
  add_executable(fuzz_${t} ${t}_fuzz.cpp)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${t} PRIVATE exsched_fuzz_support exsched_warnings)
endforeach()
