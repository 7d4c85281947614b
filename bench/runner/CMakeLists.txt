# exsched::runner — `exsched bench`: suites, isolated jobs, JSON Lines results, reports.
# tests/fuzz/CMakeLists.txt compiles the readers and the report (hash ... views_*)
# again with coverage instrumentation: a new file of those goes there too.
add_library(exsched_runner
  hash.cpp
  generate.cpp
  transform.cpp
  suite.cpp
  jobs.cpp
  child.cpp
  jsonl.cpp
  record.cpp
  progress.cpp
  run.cpp
  report.cpp
  views.cpp
  views_latency.cpp
  views_limits.cpp
  merge.cpp
  cli.cpp)
add_library(exsched::runner ALIAS exsched_runner)
target_include_directories(exsched_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exsched_runner PUBLIC exsched::solvers exsched::problems CLI11::CLI11 PRIVATE exsched_warnings)
set_source_files_properties(record.cpp PROPERTIES COMPILE_DEFINITIONS "EXSCHED_VERSION=\"${PROJECT_VERSION}\"")
add_dependencies(exsched_runner exsched_commit)
target_include_directories(exsched_runner PRIVATE ${CMAKE_BINARY_DIR}/generated)
set_source_files_properties(run.cpp PROPERTIES COMPILE_DEFINITIONS "EXSCHED_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
