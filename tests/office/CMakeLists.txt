# tests of office: the building, the door models (Eq. 3-5), requests, interval
# problems, doors passed by a schedule, and the generators.
exsched_add_test(office_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/building_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/door_model_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/learners_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/truths_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/requests_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/interval_problem_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/doors_passed_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/generators_test.cpp)
