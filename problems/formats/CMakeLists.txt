# problems/formats: the native JSON format, the OPTW and TSPTW readers, files.
target_sources(exsched_problems PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/json_fields.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/json_problem.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/json_schedule.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/text_lines.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/optw.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tsptw.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/door_model_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/files.cpp)
