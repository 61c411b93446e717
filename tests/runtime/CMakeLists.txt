# runtime_tests: the numeric runtime against the lecture's worked examples, one file per header.
add_executable(runtime_tests
  test_homogeneous.cpp
  test_model.cpp
  test_rotation.cpp
)
target_link_libraries(runtime_tests PRIVATE kingen::runtime kingen_catch_main)
target_compile_options(runtime_tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra>)
catch_discover_tests(runtime_tests)
