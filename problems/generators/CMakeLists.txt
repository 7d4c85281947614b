# sources of problems/generators (owned by that part): seeded instance families.
target_sources(exsched_problems PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/office_generator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/optw_random.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tsptw_random.cpp)
