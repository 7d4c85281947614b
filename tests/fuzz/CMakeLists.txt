# libFuzzer targets (docs/reliability.md), built only in the fuzz preset
# (clang, EXSCHED_FUZZ=ON): scripts/fuzz.sh builds and runs them.
# Coverage instrumentation and ASan + UBSan go where the fuzzed code is: the
# problems library (readers, checker) and the runner sources that read suites
# and results. The solvers are built plain (-O0, no instrumentation): the
# suite reader only asks the registry for backend names and option tables, and
# this keeps the fuzz build a fraction of a full build.
set(EXSCHED_FUZZ_FLAGS -O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined)

target_compile_options(exsched_problems PRIVATE ${EXSCHED_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)

set(_runner ${CMAKE_SOURCE_DIR}/bench/runner)
add_library(exsched_fuzz_readers STATIC
  fuzz_support.cpp
  ${_runner}/hash.cpp
  ${_runner}/generate.cpp
  ${_runner}/suite.cpp
  ${_runner}/jsonl.cpp
  ${_runner}/report.cpp
  ${_runner}/views.cpp
  ${_runner}/views_latency.cpp
  ${_runner}/views_limits.cpp)
target_include_directories(exsched_fuzz_readers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${_runner}/include)
target_compile_definitions(exsched_fuzz_readers PUBLIC EXSCHED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(exsched_fuzz_readers PRIVATE ${EXSCHED_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_libraries(exsched_fuzz_readers PUBLIC exsched::solvers exsched::problems PRIVATE exsched_warnings)

set(EXSCHED_FUZZ_TARGETS optw tsptw problem_json solution_json suite_json results_jsonl check)
foreach(t ${EXSCHED_FUZZ_TARGETS})
  add_executable(fuzz_${t} ${t}_fuzz.cpp)
  target_compile_options(fuzz_${t} PRIVATE ${EXSCHED_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${t} PRIVATE exsched_fuzz_readers exsched_warnings)
endforeach()
