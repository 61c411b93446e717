find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main shared by all test programs.
add_library(kingen_catch_main STATIC catch_main.cpp)
target_link_libraries(kingen_catch_main PUBLIC Catch2::Catch2)

# What a spec's header has that the tests must know before they compile against it (CMake does not read specs):
# loop tables (constraints_kernels, ...) for the specs with loops, and no Jacobian kernels and no _batch tables
# for the specs without joints. The kernel tests check both lists against each header (kernel_tables.hpp).
set(loop_specs delta five_bar four_bar parallelogram)
set(jointless_specs chained_pose rpy_pose)

# Sets LOOPS and JOINTS (1 or 0) for the spec `name`, for configure_file into a test source.
function(kingen_test_spec_facts name)
  if(name IN_LIST loop_specs)
    set(LOOPS 1 PARENT_SCOPE)
  else()
    set(LOOPS 0 PARENT_SCOPE)
  endif()
  if(name IN_LIST jointless_specs)
    set(JOINTS 0 PARENT_SCOPE)
  else()
    set(JOINTS 1 PARENT_SCOPE)
  endif()
endfunction()

add_subdirectory(runtime)
add_subdirectory(generator)
add_subdirectory(kernels)
add_subdirectory(ik)
add_subdirectory(loops)
add_subdirectory(orientation)
add_subdirectory(simd)
add_subdirectory(c)

add_test(NAME generated_is_fresh
         COMMAND ${CMAKE_COMMAND} -DKINGEN=$<TARGET_FILE:kingen> -DSPECS=${PROJECT_SOURCE_DIR}/specs
                 -DGENERATED=${PROJECT_SOURCE_DIR}/generated -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fresh
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
