# exsched_timing: route timing by Ipopt (docs/timing.md) and the Retimer the
# registry hands the pipeline. Ipopt is linked here only (pkg-config ipopt).
pkg_check_modules(EXSCHED_IPOPT REQUIRED IMPORTED_TARGET GLOBAL ipopt)
add_library(exsched_timing
  ${CMAKE_CURRENT_SOURCE_DIR}/curve.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/route_timing.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ipopt_nlp.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/retime.cpp)
target_include_directories(exsched_timing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exsched_timing PUBLIC exsched_solver_core PRIVATE PkgConfig::EXSCHED_IPOPT exsched_warnings)
target_link_libraries(exsched_solvers PUBLIC exsched_timing)
# In a unity batch gcc rejects (-Wsubobject-linkage) the session's member of
# an anonymous-namespace type that this file defines; it is compiled alone.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ipopt_nlp.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
