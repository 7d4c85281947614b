# exsched_dp: the `dp` backend, exact labeling with decremental state-space
# relaxation for gap problems (docs/dp.md).
add_library(exsched_dp
  ${CMAKE_CURRENT_SOURCE_DIR}/dp_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/instance.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/completion_bound.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/labeling.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pulse.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pwl.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/td_labeling.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tsptw.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tsptw_backend.cpp)
target_link_libraries(exsched_dp PUBLIC exsched_solver_core PRIVATE exsched_warnings)
target_link_libraries(exsched_solvers PUBLIC exsched_dp)
