# sources of problems/office (owned by that part): the world of the paper's Section 6.
target_sources(exsched_problems PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/building.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/door_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/learner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/door_learner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fitted_learner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gaussian_learner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/spline_learner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/requests.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/interval_problem.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/doors_passed.cpp)
