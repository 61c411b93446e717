# A controller project of its own, built against the INSTALLED kingen package:
#   cmake --install <kingen build> --prefix <P>
#   cmake -S examples/ur5_controller -B <build> -DCMAKE_PREFIX_PATH=<P> && cmake --build <build>
#   ctest --test-dir <build>       (or run <build>/ur5_controller)
# scripts/test_package.sh does exactly this.
cmake_minimum_required(VERSION 3.16)
project(ur5_controller LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(kingen 0.1 REQUIRED)

# The arm's spec; a project of your own keeps its spec beside its sources.
set(UR5_SPEC "${CMAKE_CURRENT_SOURCE_DIR}/../../specs/ur5.yaml" CACHE FILEPATH "kingen spec of the arm")
kingen_add_kinematics(arm_kinematics SPEC "${UR5_SPEC}")  # generates ur5.hpp at build time

add_executable(ur5_controller ur5_controller.cpp)
target_link_libraries(ur5_controller PRIVATE arm_kinematics kingen::runtime)

# The same control loop under an allocation counter: global operator new replaced, malloc/calloc/realloc
# wrapped by the linker (GNU ld, gold, lld).
add_executable(ur5_controller_no_allocation test_no_allocation.cpp allocation_counter.cpp)
target_link_libraries(ur5_controller_no_allocation PRIVATE arm_kinematics kingen::runtime)
target_link_options(ur5_controller_no_allocation PRIVATE LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc)

# The same spec generated again with --simd, under its own name, for a batch workload (needs libsleef-dev and
# libxsimd-dev); the scalar header checks it. Built for the compiler's default target (2 lanes on x86-64);
# -march=native gives the machine's widest vectors.
kingen_add_kinematics(arm_kinematics_simd SPEC "${UR5_SPEC}" NAME ur5_simd SIMD)
add_executable(ur5_workspace_map ur5_workspace_map.cpp)
target_link_libraries(ur5_workspace_map PRIVATE arm_kinematics arm_kinematics_simd)

enable_testing()
add_test(NAME ur5_controller COMMAND ur5_controller)
add_test(NAME ur5_controller_no_allocation COMMAND ur5_controller_no_allocation)
add_test(NAME ur5_workspace_map COMMAND ur5_workspace_map)
