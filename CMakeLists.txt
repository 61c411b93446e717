cmake_minimum_required(VERSION 3.16)
project(kingen VERSION 0.1.0 DESCRIPTION "Symbolic code generator for kinematic chains" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KINGEN_BUILD_TESTS "Build the test suite" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(KingenGenerate)

add_subdirectory(runtime)
add_subdirectory(generator)

if(KINGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# bench/: timings of the generated kernels against KDL and the runtime (Google Benchmark); built, never run by the tests.
find_package(benchmark QUIET)
include(CMakeDependentOption)
cmake_dependent_option(KINGEN_BUILD_BENCH "Build bench/ (needs Google Benchmark and KDL)" ON "benchmark_FOUND" OFF)
if(KINGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(examples)
