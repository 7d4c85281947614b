# exsched::problems — the model, the checker, the formats and the generators.
add_library(exsched_problems)
add_library(exsched::problems ALIAS exsched_problems)
target_include_directories(exsched_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# NLopt fits the parametric door learners (office/gaussian_learner.cpp, office/spline_learner.cpp).
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
target_link_libraries(exsched_problems PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::NLOPT exsched_warnings)
# Each part lists its own sources.
add_subdirectory(core)
add_subdirectory(formats)
add_subdirectory(generators)
add_subdirectory(office)
