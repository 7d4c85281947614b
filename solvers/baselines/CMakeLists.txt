# exsched_baselines: the paper's random exploration (Section 6.2); it uses the pipeline's steps.
add_library(exsched_baselines ${CMAKE_CURRENT_SOURCE_DIR}/random_exploration.cpp)
target_include_directories(exsched_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(exsched_baselines PUBLIC exsched_pipeline PRIVATE exsched_warnings)
target_link_libraries(exsched_solvers PUBLIC exsched_baselines)
