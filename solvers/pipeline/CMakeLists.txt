# exsched_pipeline: the Section 5 pipeline (restriction, request scheduling, gaps).
add_library(exsched_pipeline
  ${CMAKE_CURRENT_SOURCE_DIR}/restrict.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/earliest.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/earliest_team.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/flexibility.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gaps.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.cpp)
target_include_directories(exsched_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exsched_pipeline PUBLIC exsched_solver_core PRIVATE exsched_warnings)
target_link_libraries(exsched_solvers PUBLIC exsched_pipeline)
