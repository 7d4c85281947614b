# exsched_hill_climb: Algorithm 1 (a gap backend).
add_library(exsched_hill_climb
  ${CMAKE_CURRENT_SOURCE_DIR}/hill_climb.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hill_climb_solver.cpp)
target_include_directories(exsched_hill_climb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exsched_hill_climb PUBLIC exsched_solver_core PRIVATE exsched_warnings)
target_link_libraries(exsched_solvers PUBLIC exsched_hill_climb)
