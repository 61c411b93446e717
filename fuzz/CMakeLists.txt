# libFuzzer targets over kingen's front ends (scripts/fuzz.sh builds and runs them): a project of its own that
# includes kingen as a subproject, so that everything is built with clang, coverage instrumentation and the
# sanitizers, and kingen's tests, examples and install stay off.
cmake_minimum_required(VERSION 3.16)
project(kingen_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzzers need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
endif()
# Instrumented for coverage (fuzzer-no-link) everywhere, with line tables for the stacks of findings; only the
# fuzzers link libFuzzer and its main. Any undefined behaviour ends the run, so libFuzzer reports it as a crash.
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)
add_compile_options(-fsanitize=fuzzer-no-link ${sanitizers} -fno-omit-frame-pointer -gline-tables-only -O1)
add_link_options(${sanitizers})

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. kingen)
# Only what spec::parse, urdf::parse and model::build reach goes into the generator library here: derive/, opt/,
# emit/ and cli/ took most of the build. A link error names a source that has to join the list.
get_target_property(sources kingen_generator SOURCES)
list(FILTER sources INCLUDE REGEX "/kingen/(spec|model|urdf|symbolic)/[^/]+$|/kingen/[^/]+$")
set_property(TARGET kingen_generator PROPERTY SOURCES ${sources})
# The numeric runtime is linked (model/to_runtime.cpp) but not what the fuzzers test: uninstrumented and
# unoptimised, its Eigen-heavy sources build in a fraction of the time.
target_compile_options(kingen_runtime PRIVATE -fno-sanitize=all -O0)

foreach(fuzzer spec_fuzzer urdf_fuzzer)
  add_executable(${fuzzer} ${fuzzer}.cpp)
  target_link_libraries(${fuzzer} PRIVATE kingen_generator)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()
