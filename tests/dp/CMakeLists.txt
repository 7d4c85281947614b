# The `dp` backend: exactness against a brute-force oracle and the MIP
# backends on random gaps, bounds, limits, determinism, what it refuses.
exsched_add_test(dp_test
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_exact_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_limits_test.cpp)
