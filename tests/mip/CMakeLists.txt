# Tests of the exact stack. The LP tests need only the LP layer and GLPK, so
# they build even while the rest of exsched_solvers is in flux.
add_executable(mip_lp_test
  ${CMAKE_CURRENT_SOURCE_DIR}/lp_random_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lp_warm_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/basis_factor_test.cpp)
target_include_directories(mip_lp_test PRIVATE ${CMAKE_SOURCE_DIR}/solvers/mip)
target_link_libraries(mip_lp_test PRIVATE exsched_lp exsched_mip_reference exsched_test_support Eigen3::Eigen)
gtest_discover_tests(mip_lp_test DISCOVERY_TIMEOUT 60)

# The backends and models (need the whole exsched_solvers library).
# lsan_suppressions.cpp silences CBC's own leaks in the sanitizer build.
function(mip_add_test name)
  exsched_add_test(${name} ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.cpp)
endfunction()
mip_add_test(mip_backends_test
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_backends_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_brute_force_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_cuts_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_search_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_team_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gap_window_split_test.cpp)
mip_add_test(mip_models_test
  ${CMAKE_CURRENT_SOURCE_DIR}/request_model_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mps_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mir_test.cpp)
target_link_libraries(mip_models_test PRIVATE ${EXSCHED_GLPK_LIB} PkgConfig::EXSCHED_CBC)
target_include_directories(mip_models_test PRIVATE ${CMAKE_SOURCE_DIR}/solvers/mip)
# Needs ../shared/instances (skips with a message otherwise).
mip_add_test(mip_optw_test
  ${CMAKE_CURRENT_SOURCE_DIR}/optw_files_test.cpp)
add_dependencies(mip_models_test exsched)
