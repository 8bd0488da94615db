cmake_minimum_required(VERSION 3.16)
project(symmat VERSION 0.1.0 LANGUAGES CXX)

option(SYMMAT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SYMMAT_BUILD_EXAMPLES "Build the example binaries" ON)
option(SYMMAT_BUILD_BENCHMARKS "Build the Google Benchmark harness" ON)
option(SYMMAT_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(SYMMAT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(SYMMAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops assuming malloc is aligned under ASan; the packaged (uninstrumented) libceres
  # allocates with plain malloc what our code then frees, so keep the two consistent.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

include(third_party/dependencies.cmake)
add_subdirectory(symmat)

if(SYMMAT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SYMMAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SYMMAT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(SYMMAT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
