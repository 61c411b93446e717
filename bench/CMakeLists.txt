# Timings, not tests: kingen_bench (Google Benchmark) and kingen_callgrind_driver (for scripts/bench_callgrind.sh)
# compare the generated UR5 and Panda kernels (scalar, and --simd with their batch functions) with KDL, kingen's
# runtime and the n × sincos floor; bench/python_batch.py times the UR5's Python modules against kingen_batch_timer.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

kingen_add_kinematics(bench_ur5_kinematics SPEC ${PROJECT_SOURCE_DIR}/specs/ur5.yaml)
kingen_add_kinematics(bench_panda_kinematics SPEC ${PROJECT_SOURCE_DIR}/specs/panda.yaml)
kingen_add_kinematics(bench_ur5_simd_kinematics SPEC ${PROJECT_SOURCE_DIR}/specs/ur5.yaml NAME ur5_simd SIMD)
kingen_add_kinematics(bench_panda_simd_kinematics SPEC ${PROJECT_SOURCE_DIR}/specs/panda.yaml NAME panda_simd SIMD)

foreach(program kingen_bench kingen_callgrind_driver)
  if(program STREQUAL kingen_bench)
    add_executable(${program} bench_kernels.cpp)
  else()
    add_executable(${program} callgrind_driver.cpp)
  endif()
  target_include_directories(${program} PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests/kernels)  # kdl_dh_chains.hpp
  target_link_libraries(${program} PRIVATE bench_ur5_kinematics bench_panda_kinematics bench_ur5_simd_kinematics
                                           bench_panda_simd_kinematics kingen_generator
                                           benchmark::benchmark ${orocos_kdl_LIBRARIES})
  # Eigen's alignment as the runtime and generator libraries were compiled (without -march): rt::Model and rt::Data
  # cross that boundary, and AVX would otherwise raise the alignment of their fixed-size members.
  target_compile_definitions(${program} PRIVATE KINGEN_SPECS_DIR="${PROJECT_SOURCE_DIR}/specs" EIGEN_MAX_ALIGN_BYTES=16
                                                EIGEN_MAX_STATIC_ALIGN_BYTES=16)
  # AVX-512 off: its frequency drop would skew the comparison on machines that have it.
  target_compile_options(${program} PRIVATE -O3 -march=native -mno-avx512f -Wall -Wextra)
endforeach()

# bench/python_batch.py: the UR5's Python modules ur5 and ur5_simd (kingen_add_kinematics PYTHON) in python/, and the
# same batch function called from C++ (kingen_batch_timer), all built as kingen_bench is.
find_package(Python3 3.7 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(Python3_FOUND AND pybind11_FOUND)
  kingen_add_kinematics(bench_ur5_python SPEC ${PROJECT_SOURCE_DIR}/specs/ur5.yaml NAME ur5 PYTHON
                        OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/python)
  kingen_add_kinematics(bench_ur5_simd_python SPEC ${PROJECT_SOURCE_DIR}/specs/ur5.yaml NAME ur5_simd SIMD PYTHON
                        OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/python)
  add_executable(kingen_batch_timer batch_timer.cpp)
  target_link_libraries(kingen_batch_timer PRIVATE bench_ur5_kinematics bench_ur5_simd_kinematics)
  foreach(program bench_ur5_python bench_ur5_simd_python kingen_batch_timer)
    target_compile_options(${program} PRIVATE -O3 -march=native -mno-avx512f -Wall -Wextra)
  endforeach()
endif()

# kingen_bench_ik: the closed-form IK kernels of tests/ik/ik_robots.hpp against their sqrt/atan2/sincos floor and
# kingen's numeric IK on the same targets, compiled as kingen_bench is; kingen_ik_callgrind_driver: the kernels and
# their floors for scripts/bench_callgrind.sh. The robots' kernels are generated from their specs as the tests' are
# (tests/ik/ik_robot_kinematics.cmake).
include(${PROJECT_SOURCE_DIR}/tests/ik/ik_robot_kinematics.cmake)
kingen_add_ik_robot_kinematics(bench_ik bench_ik_kinematics)
foreach(program kingen_bench_ik kingen_ik_callgrind_driver)
  if(program STREQUAL kingen_bench_ik)
    add_executable(${program} bench_ik.cpp)
  else()
    add_executable(${program} ik_callgrind_driver.cpp)
  endif()
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR}/tests/ik)  # ik_robots.hpp
  target_link_libraries(${program} PRIVATE ${bench_ik_kinematics} kingen::runtime benchmark::benchmark)
  target_compile_definitions(${program} PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MAX_STATIC_ALIGN_BYTES=16)
  target_compile_options(${program} PRIVATE -O3 -march=native -mno-avx512f -Wall -Wextra)
endforeach()
