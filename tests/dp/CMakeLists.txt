# The `dp` backend: exactness against a brute-force oracle and the MIP
# backends on random gaps, bounds, limits, determinism, what it refuses.
# (It compares with CBC: tests/mip/lsan_suppressions.cpp silences CBC's own
# leaks in the sanitizer build, as for the mip tests.)
exsched_add_test(dp_test
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_auto_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_exact_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_limits_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_pulse_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_time_dependent_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_tsptw_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/mip/lsan_suppressions.cpp)
