# runtime_tests: the numeric runtime against the lecture's worked examples, one file per header.
add_executable(runtime_tests
  allocation_counter.cpp
  test_data.cpp
  test_forward_kinematics.cpp
  test_homogeneous.cpp
  test_jacobian.cpp
  test_jacobian_derivative.cpp
  test_model.cpp
  test_rotation.cpp
  test_singularity.cpp
  test_twist_transform.cpp
  test_velocity.cpp
)
target_link_libraries(runtime_tests PRIVATE kingen::runtime kingen_catch_main)
target_compile_options(runtime_tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra>)
# The no-allocation test counts malloc calls from the test and runtime objects (GNU ld, gold, lld).
target_link_options(runtime_tests PRIVATE LINKER:--wrap=malloc)
catch_discover_tests(runtime_tests)
