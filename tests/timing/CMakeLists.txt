# Route timing by Ipopt: against an exact grid DP on random routes, never
# worse than its start, failure paths; the retime and request-timing options
# of the pipeline on office intervals (checker-valid, never worse).
exsched_add_test(timing_test
  ${CMAKE_CURRENT_SOURCE_DIR}/route_timing_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/retime_test.cpp)
