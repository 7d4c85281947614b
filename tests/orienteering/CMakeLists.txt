# tests of solvers/orienteering (`ils`, `sails`)
exsched_add_test(orienteering_tests tour_test.cpp local_search_test.cpp backends_test.cpp optw_test.cpp
  office_test.cpp team_moves_test.cpp team_backends_test.cpp)
# White-box tests of the family's internals (its headers are private to it).
target_include_directories(orienteering_tests PRIVATE ${CMAKE_SOURCE_DIR}/solvers/orienteering/include)
