cmake_minimum_required(VERSION 3.22)
project(exsched VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BUILD_TESTING "Build the GoogleTest suite" ON)
option(EXSCHED_BENCHMARKS "Build the Google Benchmark targets" ON)
option(EXSCHED_WERROR "Treat warnings as errors" OFF)
option(EXSCHED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# With clang (the debug preset), the sanitizer build also builds the libFuzzer
# targets (tests/fuzz, scripts/fuzz.sh) on the same instrumented libraries.
set(EXSCHED_FUZZ OFF)
if(EXSCHED_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(EXSCHED_FUZZ ON)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_library(exsched_warnings INTERFACE)
target_compile_options(exsched_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
  -Wno-sign-conversion)
if(EXSCHED_WERROR)
  target_compile_options(exsched_warnings INTERFACE -Werror)
endif()
if(EXSCHED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # The libraries and programs at -O1, as ASan's documentation advises for a
  # usable speed (the solvers are where the suite spends its time); tests/
  # compiles its test cases at -O0, where compiling them costs more than
  # running them.
  add_compile_options(-O1)
  # Line tables are what the sanitizers' reports need (file and line in
  # every frame); full debug information cost 15% more compile time (a
  # hill-climb batch: 7.4 against 6.3 CPU s) and larger objects to link.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-gline-tables-only)
  endif()
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

add_subdirectory(problems)
add_subdirectory(solvers)
add_subdirectory(bench)
if(EXSCHED_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
