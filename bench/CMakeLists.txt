# The commit the build is made from, read at every build (not only when CMake
# configures): `exsched --version` and every result record carry it.
set(EXSCHED_COMMIT_HEADER ${CMAKE_BINARY_DIR}/generated/exsched/commit.hpp)
add_custom_target(exsched_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${EXSCHED_COMMIT_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${EXSCHED_COMMIT_HEADER}
  VERBATIM)
add_subdirectory(harness)
add_subdirectory(runner)
add_subdirectory(sim)
add_subdirectory(cli)
if(EXSCHED_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(micro)
endif()
