# orientation_tests: generated orientation kernels (Euler, RPY, quaternion, axis-angle) held against the
# runtime's conversions of the generated pose, and the slides' RPY example.
set(orientation_specs euler_zyz rpy rpy_pose ur5 panda)
set(orientation_kinematics "")
foreach(name IN LISTS orientation_specs)
  kingen_add_kinematics(orientation_${name} SPEC ${PROJECT_SOURCE_DIR}/specs/${name}.yaml
                        OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
  list(APPEND orientation_kinematics orientation_${name})
endforeach()
add_executable(orientation_tests test_orientation_kernels.cpp)
target_link_libraries(orientation_tests PRIVATE kingen::runtime ${orientation_kinematics} kingen_catch_main)
target_compile_options(orientation_tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra>)
catch_discover_tests(orientation_tests)
