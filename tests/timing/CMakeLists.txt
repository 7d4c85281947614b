# Route timing by Ipopt: against an exact grid DP on random routes, never
# worse than its start, failure paths (timing_route_test: the timing library
# alone); the retime and request-timing options of the pipeline on office
# intervals, checker-valid and never worse (timing_test: the whole registry).
add_executable(timing_route_test ${CMAKE_CURRENT_SOURCE_DIR}/route_timing_test.cpp)
target_link_libraries(timing_route_test PRIVATE exsched_timing exsched::problems exsched_test_support)
gtest_discover_tests(timing_route_test DISCOVERY_TIMEOUT 60)
exsched_add_test(timing_test ${CMAKE_CURRENT_SOURCE_DIR}/retime_test.cpp)
