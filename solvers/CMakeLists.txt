# exsched::solvers — the Solver interface, the registry and every backend.
add_library(exsched_solvers)
add_library(exsched::solvers ALIAS exsched_solvers)
target_include_directories(exsched_solvers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exsched_solvers PUBLIC exsched::problems Threads::Threads PRIVATE exsched_warnings)
target_sources(exsched_solvers PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/core/registry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/options.cpp)
# Each backend folder lists its own sources.
add_subdirectory(pipeline)
add_subdirectory(hill_climb)
add_subdirectory(baselines)
add_subdirectory(orienteering)
add_subdirectory(mip)
