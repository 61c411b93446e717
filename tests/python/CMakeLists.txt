# The Python modules (kingen_add_kinematics PYTHON) of every spec, and of the UR5 and Panda also with --simd, tested
# by pytest through CTest: python_reference (C++) writes every kernel's results at 1000 configurations from the
# same C++ headers, and every kernel through Python must give their bits, one configuration at a time and all at
# once; the closed-form IK kernels' solutions reproduce the poses they are given (test_ik); the modules' attributes,
# docstrings and stubs, their errors for bad calls, and their import in a fresh interpreter. Modules and reference
# are compiled alike, without FMA contraction, so that the same operations in the same order give the same bits.
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
set(modules_dir ${CMAKE_CURRENT_BINARY_DIR}/modules)  # PYTHONPATH for the tests: every module and its stub
file(GLOB specs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/specs/*.yaml)
set(references "")
set(modules "")
set(headers "")
foreach(spec IN LISTS specs)
  get_filename_component(name ${spec} NAME_WE)
  set(variants 0)
  if(name MATCHES "^(ur5|panda)$")
    list(APPEND variants 1)
  endif()
  foreach(SIMD IN LISTS variants)
    if(SIMD)
      set(MODULE ${name}_simd)
      set(simd_option SIMD)
      list(APPEND headers simd_${name})  # tests/simd: the --simd header <name>_simd.hpp
    else()
      set(MODULE ${name})
      set(simd_option "")
      list(APPEND headers kernels_${name})  # tests/kernels: the header <name>.hpp
    endif()
    kingen_add_kinematics(python_${MODULE} SPEC ${spec} NAME ${MODULE} PYTHON ${simd_option} OUTPUT_DIR ${modules_dir})
    target_compile_options(python_${MODULE} PRIVATE -ffp-contract=off)
    configure_file(reference.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/reference_${MODULE}.cpp @ONLY)
    list(APPEND references ${CMAKE_CURRENT_BINARY_DIR}/reference_${MODULE}.cpp)
    list(APPEND modules ${MODULE})
  endforeach()
endforeach()

add_executable(python_reference reference_main.cpp ${references})
target_include_directories(python_reference PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/kernels
                                                    ${PROJECT_SOURCE_DIR}/tests/c ${PROJECT_SOURCE_DIR}/tests/simd)
target_link_libraries(python_reference PRIVATE ${headers} kingen_generator Catch2::Catch2)
target_compile_options(python_reference PRIVATE -Wall -Wextra -ffp-contract=off)
# Eigen's alignment as the generator library was compiled: its Eigen types cross that boundary (as in tests/simd).
target_compile_definitions(python_reference PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MAX_STATIC_ALIGN_BYTES=16)
target_precompile_headers(python_reference PRIVATE <catch2/catch.hpp> <Eigen/Core> <kingen/model/build.hpp>)

set(reference_dir ${CMAKE_CURRENT_BINARY_DIR}/reference)
add_test(NAME python_reference COMMAND python_reference ${reference_dir})
set_tests_properties(python_reference PROPERTIES FIXTURES_SETUP python_reference)
# No bytecode and no pytest cache: the tests write nothing into the source tree.
list(JOIN modules "," module_list)
set(environment PYTHONPATH=${modules_dir} PYTHONDONTWRITEBYTECODE=1 KINGEN_PYTHON_MODULES=${module_list}
                KINGEN_PYTHON_REFERENCE=${reference_dir})
foreach(test kernels api ik import)
  add_test(NAME python_${test}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${test}.py)
  set_tests_properties(python_${test} PROPERTIES ENVIRONMENT "${environment}" FIXTURES_REQUIRED python_reference)
endforeach()
