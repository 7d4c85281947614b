# exsched_solver_core: the backend contract (Solver, Backend<Options>,
# OptionTable), the logger, evaluate_objectives and the collaborator types.
add_library(exsched_solver_core
  ${CMAKE_CURRENT_SOURCE_DIR}/solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/options.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/objective.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/collaborators.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/primal_start.cpp)
target_include_directories(exsched_solver_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exsched_solver_core PUBLIC exsched::problems Threads::Threads PRIVATE exsched_warnings)
