# tests of solvers: Eqs. 1-2, request scheduling, hill-climbing (the paper's
# Figure 3), the pipeline, the baselines, and every OPTW file.
exsched_add_test(solvers_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/restrict_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/earliest_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hill_climb_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/random_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backends_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/options_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contract_test.cpp
  # the contract test runs cbc: CBC's own leaks are silenced in the sanitizer build
  ${CMAKE_SOURCE_DIR}/tests/mip/lsan_suppressions.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/optw_files_test.cpp)
