cmake_minimum_required(VERSION 3.16)
project(kingen VERSION 0.1.0 DESCRIPTION "Symbolic code generator for kinematic chains" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Included with add_subdirectory() or FetchContent, kingen leaves the build type to the including project
# and builds neither its tests nor its examples, nor installs itself, unless asked to.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(kingen_top_level ON)
else()
  set(kingen_top_level OFF)
endif()
if(kingen_top_level AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KINGEN_BUILD_TESTS "Build the test suite" ${kingen_top_level})
option(KINGEN_BUILD_EXAMPLES "Build the in-repository examples" ${kingen_top_level})
option(KINGEN_INSTALL "Install kingen, the runtime and the CMake package" ${kingen_top_level})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(KingenGenerate)  # kingen_add_kinematics; sets KINGEN_GENERATED_FORMAT from generator/kingen/version.hpp
include(GNUInstallDirs)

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
if(KINGEN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The CMake package: cmake --install <build> --prefix <P> gives P/bin/kingen, the runtime's headers and
# library, and P/lib/cmake/kingen/ for find_package(kingen) (see cmake/kingenConfig.cmake.in).
if(KINGEN_INSTALL)
  include(KingenPackage)
endif()
