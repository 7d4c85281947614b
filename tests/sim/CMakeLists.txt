# Tests of the Section 6 simulation (bench/sim, docs/simulation.md). cli_test
# runs the built CLI.
exsched_add_test(sim_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/execute_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/protocol_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/learners_sim_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/team_sim_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cpp)
target_link_libraries(sim_tests PRIVATE exsched::sim)
add_dependencies(sim_tests exsched)
