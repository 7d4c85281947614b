# The test suite: one GoogleTest executable per part, registered with ctest.
# Tests that need ../shared/instances read EXSCHED_DATA (default: the sibling
# folder of the checkout) and GTEST_SKIP with a message when it is absent.
# The sanitizer build compiles the libraries at -O1 (CMakeLists.txt) and the
# test cases at -O0 (the later flag wins).
if(EXSCHED_SANITIZE)
  add_compile_options(-O0)
endif()

add_library(exsched_test_support INTERFACE)
target_include_directories(exsched_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(exsched_test_support INTERFACE
  EXSCHED_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  EXSCHED_CLI_PATH="${CMAKE_BINARY_DIR}/bin/exsched")
target_link_libraries(exsched_test_support INTERFACE GTest::gtest GTest::gtest_main exsched_warnings)

# Tests that run the CLI find it at EXSCHED_CLI_PATH (or $EXSCHED_CLI); the
# suite-wide dependency on the exsched target is added at the end of this file.
# exsched_add_test(NAME src...) -> executable NAME linked to the libraries, discovered by ctest.
function(exsched_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE exsched::solvers exsched::problems exsched_test_support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(problems)
add_subdirectory(formats)
add_subdirectory(solvers)
add_subdirectory(office)
add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(mip)
add_subdirectory(orienteering)
add_subdirectory(dp)
add_subdirectory(pipeline)
add_subdirectory(timing)

