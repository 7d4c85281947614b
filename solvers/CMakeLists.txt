# The solvers, in layers the build enforces: each library links (and so sees
# the headers of) only the layers below it.
#   exsched_solver_core   core/       the Solver contract, options, objectives, collaborators
#   exsched_pipeline      pipeline/   the Section 5 pipeline and the exact request search
#   one library per backend family    hill_climb/, baselines/, orienteering/, mip/, example/ ...
#   exsched_solvers       registry/   names -> backends; links every family (exsched::solvers)
# Every folder here with a CMakeLists.txt is a part; a new backend family is a
# new folder whose CMakeLists.txt defines its library and links it into
# exsched_solvers (docs/adding-a-backend.md), plus its line in registry.cpp.
add_library(exsched_solvers ${CMAKE_CURRENT_SOURCE_DIR}/registry/registry.cpp)
add_library(exsched::solvers ALIAS exsched_solvers)
target_include_directories(exsched_solvers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/registry/include)
target_link_libraries(exsched_solvers PUBLIC exsched_solver_core PRIVATE exsched_warnings)

file(GLOB _exsched_solver_parts LIST_DIRECTORIES false ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT _exsched_solver_parts)
foreach(_part ${_exsched_solver_parts})
  get_filename_component(_dir ${_part} DIRECTORY)
  add_subdirectory(${_dir})
endforeach()
