# runtime_tests: the numeric runtime against the lecture's worked examples, one file per header.
file(GLOB runtime_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(runtime_tests ${runtime_test_sources})
target_link_libraries(runtime_tests PRIVATE kingen::runtime kingen_catch_main)
target_compile_options(runtime_tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra>)
# The no-allocation test counts malloc calls from the test and runtime objects (GNU ld, gold, lld).
target_link_options(runtime_tests PRIVATE LINKER:--wrap=malloc)
catch_discover_tests(runtime_tests)
