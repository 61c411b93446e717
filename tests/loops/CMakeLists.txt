# loop_tests: the runtime's closure constraints and assembly on the specs with loops, loaded through the
# front end, and the generated constraint kernels of those specs held against the runtime.
set(loop_specs delta five_bar four_bar parallelogram)  # the headers test_loop_kernels.cpp includes
set(loop_kinematics "")
foreach(name IN LISTS loop_specs)
  kingen_add_kinematics(loops_${name} SPEC ${PROJECT_SOURCE_DIR}/specs/${name}.yaml
                        OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
  list(APPEND loop_kinematics loops_${name})
endforeach()

file(GLOB loop_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(loop_tests ${loop_test_sources})
# The runtime tests' helpers: IsNear, Random, the hand-built loop models.
target_include_directories(loop_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
target_link_libraries(loop_tests PRIVATE kingen_generator ${loop_kinematics} kingen_catch_main)
target_compile_definitions(loop_tests PRIVATE KINGEN_SPECS_DIR="${PROJECT_SOURCE_DIR}/specs")
target_compile_options(loop_tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra>)
catch_discover_tests(loop_tests)
