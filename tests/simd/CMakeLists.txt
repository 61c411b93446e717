# simd_tests: every spec generated with --simd (kingen_add_kinematics SIMD) against the same spec generated without,
# for double and lane by lane for a Batch, plus SinCos and the _batch functions of the UR5 and Panda; built for
# this machine without AVX-512 (AVX2 where it has it). simd_baseline_tests and simd_avx512_tests: SinCos and the
# _batch functions again, for the x86-64 baseline (SSE2) and, where this machine runs it, for AVX-512.
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)

file(GLOB specs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/specs/*.yaml)
set(spec_tests "")
set(spec_kinematics "")
foreach(spec IN LISTS specs)
  file(STRINGS ${spec} name_line REGEX "^name:")
  string(REGEX REPLACE "^name:[ \t]*([A-Za-z_][A-Za-z0-9_]*).*$" "\\1" NAME "${name_line}")
  set(SPEC ${spec})
  kingen_add_kinematics(simd_${NAME} SPEC ${spec} NAME ${NAME}_simd SIMD OUTPUT_DIR ${generated_dir})
  configure_file(simd_test.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/simd_test_${NAME}.cpp @ONLY)
  list(APPEND spec_tests ${CMAKE_CURRENT_BINARY_DIR}/simd_test_${NAME}.cpp)
  list(APPEND spec_kinematics simd_${NAME} kernels_${NAME})  # kernels_<name>: the scalar header, from tests/kernels
endforeach()

include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") ? 0 : 1; }" KINGEN_MACHINE_HAS_AVX512)
set(programs simd_tests simd_baseline_tests)
if(KINGEN_MACHINE_HAS_AVX512)
  list(APPEND programs simd_avx512_tests)
endif()

foreach(program IN LISTS programs)
  if(program STREQUAL simd_tests)
    add_executable(${program} ${spec_tests} test_batch.cpp test_other_kernels.cpp)
    target_link_libraries(${program} PRIVATE ${spec_kinematics})
    add_dependencies(${program} kernel_test_targets)  # the <name>_targets.hpp headers, from tests/kernels
    # AVX2 where the machine has it, AVX-512 off as in bench/.
    target_compile_options(${program} PRIVATE -march=native -mno-avx512f)
  else()
    add_executable(${program} test_batch.cpp)
    target_link_libraries(${program} PRIVATE simd_ur5 simd_panda kernels_ur5 kernels_panda)
    if(program STREQUAL simd_avx512_tests)
      # Eigen 3.4's AVX-512 pmax (the tests' maxCoeff) starts from an undefined register, which GCC 12 flags.
      target_compile_options(${program} PRIVATE -march=native -Wno-uninitialized -Wno-maybe-uninitialized)
    endif()
  endif()
  target_include_directories(${program} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/kernels
                                                ${PROJECT_BINARY_DIR}/tests/kernels/targets)
  target_link_libraries(${program} PRIVATE kingen_generator kingen_catch_main)
  # Eigen's alignment as the generator library was compiled (without -march): its Eigen types cross that boundary.
  target_compile_definitions(${program} PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MAX_STATIC_ALIGN_BYTES=16)
  target_compile_options(${program} PRIVATE -Wall -Wextra)
  catch_discover_tests(${program})
endforeach()
