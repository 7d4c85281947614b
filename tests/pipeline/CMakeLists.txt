# tests of the request pipeline, hill-climbing and the baselines on teams:
# team request scheduling (order search, request MIP, brute force), the
# restriction for a team, and hill-climb / random / none on 1 to 4 robots.
exsched_add_test(team_pipeline_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/team_requests_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/team_backends_test.cpp
  # the request MIP runs through cbc too: CBC's own leaks are silenced in the sanitizer build
  ${CMAKE_SOURCE_DIR}/tests/mip/lsan_suppressions.cpp)
