# kernel tests: freshly generated code for every spec against the runtime (double, float, AutoDiff), Jacobian
# kernels also against differences and AutoDiff of the pose kernels and two by-hand closed forms, and the UR5 and
# Panda against KDL chains built from the makers' DH tables.
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)

file(GLOB specs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/specs/*.yaml)
set(spec_tests "")
set(spec_kinematics "")
foreach(spec IN LISTS specs)
  get_filename_component(NAME ${spec} NAME_WE)  # the header and namespace kingen_add_kinematics names after the file
  set(SPEC ${spec})
  kingen_add_kinematics(kernels_${NAME} SPEC ${spec} OUTPUT_DIR ${generated_dir})
  configure_file(kernel_test.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/kernel_test_${NAME}.cpp @ONLY)
  list(APPEND spec_tests ${CMAKE_CURRENT_BINARY_DIR}/kernel_test_${NAME}.cpp)
  list(APPEND spec_kinematics kernels_${NAME})
endforeach()

add_executable(kernel_tests ${spec_tests} test_closed_forms.cpp)
target_include_directories(kernel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kernel_tests PRIVATE ${spec_kinematics} kingen_generator kingen_catch_main)
target_compile_definitions(kernel_tests PRIVATE KINGEN_SPECS_DIR="${PROJECT_SOURCE_DIR}/specs")
target_compile_options(kernel_tests PRIVATE -Wall -Wextra)
# Every spec's test parses the same heavy headers (GiNaC through the model, Eigen, Catch): parse them once.
target_precompile_headers(kernel_tests PRIVATE <catch2/catch.hpp> <Eigen/Core> <unsupported/Eigen/AutoDiff>
                                               <kingen/model/build.hpp> <kingen/model/to_runtime.hpp>
                                               <kingen/derive/kernels.hpp>)
catch_discover_tests(kernel_tests)

find_package(orocos_kdl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
add_executable(kernel_kdl_tests test_kdl.cpp)
target_include_directories(kernel_kdl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kernel_kdl_tests PRIVATE kernels_ur5 kernels_panda kingen_generator kingen_catch_main
                                               ${orocos_kdl_LIBRARIES} PkgConfig::URDFDOM)
# tests/data holds the vendored robot descriptions (sources and licences in tests/data/robots/README.md).
target_compile_definitions(kernel_kdl_tests PRIVATE KINGEN_SPECS_DIR="${PROJECT_SOURCE_DIR}/specs"
                                                    KINGEN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_compile_options(kernel_kdl_tests PRIVATE -Wall -Wextra)
catch_discover_tests(kernel_kdl_tests)
