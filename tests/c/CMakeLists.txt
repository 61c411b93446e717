# C headers (kingen generate --lang c) of every spec: compiled as C99 with every warning an error, and every kernel
# compared with its C++ twin at 1000 configurations and q = 0, neither raising a floating-point exception (and the
# UR5 and Panda orientation kernels once with traps enabled). Both are compiled without FMA contraction, so that the
# same operations in the same order must give the same bits.
enable_language(C)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(GLOB specs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/specs/*.yaml)
set(sources "")
set(kinematics "")
foreach(spec IN LISTS specs)
  get_filename_component(NAME ${spec} NAME_WE)
  string(TOUPPER ${NAME} PREFIX)  # the C header's macro prefix
  kingen_add_kinematics(c_${NAME} SPEC ${spec} LANGUAGE C OUTPUT_DIR ${generated_dir})
  configure_file(c_kernels.c.in ${CMAKE_CURRENT_BINARY_DIR}/c_kernels_${NAME}.c @ONLY)
  configure_file(c_test.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/c_test_${NAME}.cpp @ONLY)
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/c_kernels_${NAME}.c PROPERTIES
                              COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-pedantic;-Werror;-ffp-contract=off")
  list(APPEND sources ${CMAKE_CURRENT_BINARY_DIR}/c_kernels_${NAME}.c ${CMAKE_CURRENT_BINARY_DIR}/c_test_${NAME}.cpp)
  list(APPEND kinematics c_${NAME} kernels_${NAME})  # kernels_<name>: the C++ header, from tests/kernels
endforeach()
add_executable(c_tests ${sources} test_fp_traps.cpp)
target_include_directories(c_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c_tests PRIVATE ${kinematics} kingen_catch_main)
target_compile_options(c_tests PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -ffp-contract=off>)
catch_discover_tests(c_tests)
