# The --simd headers of every spec (kingen_add_kinematics SIMD) against the scalar ones (tests/kernels), kernel by
# kernel and through every _batch function, all found in the headers' tables, and those tables against the
# generator's kernels; plus detail::SinCos to 1 ulp and one kernel per instruction set:
# - simd_tests: every spec, for this machine without AVX-512 (AVX2 where it has it), as bench/ is built;
# - simd_baseline_tests: the UR5 and Panda for the x86-64 baseline (SSE2);
# - simd_avx512_tests: the same for AVX-512, where this machine runs it.
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)

file(GLOB specs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/specs/*.yaml)
foreach(spec IN LISTS specs)
  get_filename_component(NAME ${spec} NAME_WE)  # the scalar chain's, as tests/kernels names it
  set(SPEC ${spec})
  kingen_add_kinematics(simd_${NAME} SPEC ${spec} NAME ${NAME}_simd SIMD OUTPUT_DIR ${generated_dir})
  configure_file(simd_test.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/simd_test_${NAME}.cpp @ONLY)
  set(${NAME}_test ${CMAKE_CURRENT_BINARY_DIR}/simd_test_${NAME}.cpp)
  list(APPEND all_tests ${${NAME}_test})
  list(APPEND all_kinematics simd_${NAME} kernels_${NAME})  # kernels_<name>: the scalar header, from tests/kernels
endforeach()

include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") ? 0 : 1; }" KINGEN_MACHINE_HAS_AVX512)
set(programs simd_tests simd_baseline_tests)
if(KINGEN_MACHINE_HAS_AVX512)
  list(APPEND programs simd_avx512_tests)
endif()

foreach(program IN LISTS programs)
  if(program STREQUAL simd_tests)
    add_executable(${program} ${all_tests} test_sincos.cpp test_instruction_sets.cpp instruction_set_baseline.cpp)
    set_source_files_properties(instruction_set_baseline.cpp PROPERTIES COMPILE_OPTIONS -march=x86-64)
    target_link_libraries(${program} PRIVATE ${all_kinematics})
    target_compile_options(${program} PRIVATE -march=native -mno-avx512f)
  else()
    add_executable(${program} ${ur5_test} ${panda_test} test_sincos.cpp)
    target_link_libraries(${program} PRIVATE simd_ur5 simd_panda kernels_ur5 kernels_panda)
    if(program STREQUAL simd_avx512_tests)
      # Eigen 3.4's AVX-512 pmax (the tests' maxCoeff) starts from an undefined register, which GCC 12 flags.
      target_compile_options(${program} PRIVATE -march=native -Wno-uninitialized -Wno-maybe-uninitialized)
    endif()
  endif()
  target_include_directories(${program} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/kernels)
  target_link_libraries(${program} PRIVATE kingen_generator kingen_catch_main)
  # Eigen's alignment as the generator library was compiled (without -march): its Eigen types cross that boundary.
  target_compile_definitions(${program} PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MAX_STATIC_ALIGN_BYTES=16)
  target_compile_options(${program} PRIVATE -Wall -Wextra)
  catch_discover_tests(${program})
endforeach()
