# exsched_orienteering: the OPTW heuristics `ils` and `sails` (gap backends).
add_library(exsched_orienteering
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_data.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tour.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/solution.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/insertion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shake.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/timing.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/local_search.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/team_moves.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ils.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sails.cpp)
# Its headers are the family's own (other families reach it only through the
# registry): PRIVATE, and the family's white-box tests add them explicitly.
target_include_directories(exsched_orienteering PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exsched_orienteering PUBLIC exsched_solver_core PRIVATE exsched_warnings)
target_link_libraries(exsched_solvers PUBLIC exsched_orienteering)
