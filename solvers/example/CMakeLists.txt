# exsched_example: the `nearest` backend of docs/adding-a-backend.md.
add_library(exsched_example ${CMAKE_CURRENT_SOURCE_DIR}/nearest.cpp)
target_link_libraries(exsched_example PUBLIC exsched_solver_core PRIVATE exsched_warnings)
target_link_libraries(exsched_solvers PUBLIC exsched_example)
