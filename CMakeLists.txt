cmake_minimum_required(VERSION 3.25)
project(tfwb VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TFWB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TFWB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TFWB_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TFWB_FUZZ "Build the libFuzzer targets in fuzz/ (clang; ASan + UBSan; see docs/fuzzing.md)" OFF)

include(cmake/TfwbWarnings.cmake)
include(cmake/TfwbDependencies.cmake)

set(TFWB_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the real third-party volumes (tests that need it skip when it is absent)")

# Every layer includes headers as "layer/file.h" from the repository root.
add_subdirectory(classify)
add_subdirectory(widgets)
add_subdirectory(render)
add_subdirectory(scene)
add_subdirectory(app)

if(TFWB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TFWB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TFWB_FUZZ)
  add_subdirectory(fuzz)
endif()
