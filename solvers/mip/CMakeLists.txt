# solvers/mip: the exact stack. Three layers, each a library of its own so that
# a lower layer builds and tests without the ones above it:
#   exsched_lp   the LP layer (LpModel, bounded dual/primal simplex, basis LU)
#   exsched_mip  MIP models, branch-and-bound, cuts, MPS, CBC/GLPK adapters
#   exsched_mip_backends  the `mip`, `cbc`, `glpk` gap backends and the request MIP scheduler
pkg_check_modules(EXSCHED_CBC REQUIRED IMPORTED_TARGET GLOBAL cbc)
find_path(EXSCHED_GLPK_INCLUDE glpk.h REQUIRED)  # cached: the tests use it too
find_library(EXSCHED_GLPK_LIB glpk REQUIRED)
find_path(EXSCHED_KLU_INCLUDE klu.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib klu amd colamd btf suitesparseconfig)
  find_library(EXSCHED_${lib}_LIB ${lib} REQUIRED)
endforeach()

add_library(exsched_lp STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/lp/lp_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lp/mip_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lp/basis_factor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lp/simplex_state.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lp/dual_simplex.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lp/primal_simplex.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lp/lp_solver.cpp)
add_library(exsched::lp ALIAS exsched_lp)
target_include_directories(exsched_lp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${EXSCHED_KLU_INCLUDE})
target_link_libraries(exsched_lp PRIVATE Eigen3::Eigen exsched_warnings
  ${EXSCHED_klu_LIB} ${EXSCHED_amd_LIB} ${EXSCHED_colamd_LIB} ${EXSCHED_btf_LIB}
  ${EXSCHED_suitesparseconfig_LIB})

# The reference solvers on our models (tests and the cbc/glpk backends).
add_library(exsched_mip_reference STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/glpk.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/cbc.cpp)
add_library(exsched::mip_reference ALIAS exsched_mip_reference)
target_include_directories(exsched_mip_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${EXSCHED_GLPK_INCLUDE})
target_link_libraries(exsched_mip_reference PUBLIC exsched_lp
  PRIVATE ${EXSCHED_GLPK_LIB} PkgConfig::EXSCHED_CBC exsched_warnings)

# Models, branch-and-bound, cuts, MPS.
add_library(exsched_mip STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/branching.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/branch_and_bound.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/tree_search.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/strong_branching.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/cut_loop.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/reduced_cost_fixing.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/implied_rows.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/gomory.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bnb/mir.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_windows.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_window_split.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_big_m.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_time_flow.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_budget.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_encode.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_subtour_cuts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_clique_cuts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_path_cuts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_rounding.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/gap_rewards.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/request_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/request_team_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/mps.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/models/write_model.cpp)
add_library(exsched::mip ALIAS exsched_mip)
target_include_directories(exsched_mip PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(exsched_mip PUBLIC exsched_lp exsched_mip_reference exsched::problems
  PRIVATE exsched_warnings)

# The backends (the contract's layer: they see the pipeline's exact request
# search, which the request MIP falls back to, and nothing above it).
add_library(exsched_mip_backends
  ${CMAKE_CURRENT_SOURCE_DIR}/backends/gap_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backends/request_scheduler.cpp)
target_link_libraries(exsched_mip_backends PUBLIC exsched_mip exsched_pipeline exsched_solver_core
  PRIVATE exsched_warnings)
target_link_libraries(exsched_solvers PUBLIC exsched_mip_backends)
