# URDF reference tests: MuJoCo and a KDL tree, both reading the vendored URDFs in tests/data/robots, agree on every
# link's pose and Jacobian; urdf_references is the library later tests compare kingen's URDF kernels against.
# Debian's libmujoco-dev 2.2.2 ships a CMake package whose target names /usr/include/libqhull_r/, a directory no
# package it depends on installs; the header and library are found directly instead.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

add_library(urdf_references STATIC urdf_references.cpp)
target_include_directories(urdf_references PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(urdf_references PUBLIC Eigen3::Eigen ${orocos_kdl_LIBRARIES} PkgConfig::URDFDOM
                                      PRIVATE ${MUJOCO_LIBRARY} PkgConfig::TINYXML)
target_include_directories(urdf_references PRIVATE ${MUJOCO_INCLUDE_DIR})
target_compile_options(urdf_references PRIVATE -Wall -Wextra)

add_executable(urdf_reference_tests test_references.cpp)
target_link_libraries(urdf_reference_tests PRIVATE urdf_references kingen_catch_main)
# tests/data holds the vendored robot descriptions (sources and licences in tests/data/robots/README.md).
target_compile_definitions(urdf_reference_tests PRIVATE KINGEN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_compile_options(urdf_reference_tests PRIVATE -Wall -Wextra)
catch_discover_tests(urdf_reference_tests)

# Every vendored URDF against the header kingen generates from it (test_urdf_kernels.cpp.in, configured per
# robot): every link's pose and every leaf's Jacobian against MuJoCo and KDL, the joints, mimic joints and limits
# against the file. The header and its namespace are named after the file (ur5.urdf: ur5.hpp, namespace ur5).
set(urdf_robots ur5 ur10 panda double_pendulum kuka_iiwa xarm6_with_gripper nao vision60)
set(urdf_kernel_sources "")
set(urdf_kinematics "")
foreach(NAME IN LISTS urdf_robots)
  set(URDF ${PROJECT_SOURCE_DIR}/tests/data/robots/${NAME}.urdf)
  kingen_add_kinematics(urdf_${NAME} SPEC ${URDF} OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
  configure_file(test_urdf_kernels.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/test_urdf_kernels_${NAME}.cpp @ONLY)
  list(APPEND urdf_kernel_sources ${CMAKE_CURRENT_BINARY_DIR}/test_urdf_kernels_${NAME}.cpp)
  list(APPEND urdf_kinematics urdf_${NAME})
endforeach()
# The maker's DH tables of specs/, named apart from the URDF headers, for test_urdf_dh.cpp.
kingen_add_kinematics(urdf_dh_ur5 SPEC ${PROJECT_SOURCE_DIR}/specs/ur5.yaml NAME ur5_dh
                      OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
kingen_add_kinematics(urdf_dh_panda SPEC ${PROJECT_SOURCE_DIR}/specs/panda.yaml NAME panda_dh
                      OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The Panda's arm alone, up to its flange: the sub-tree TIP selects (kingen generate --tip).
kingen_add_kinematics(urdf_panda_arm SPEC ${PROJECT_SOURCE_DIR}/tests/data/robots/panda.urdf TIP panda_link8
                      NAME panda_arm OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(urdf_kernel_tests ${urdf_kernel_sources} test_urdf_dh.cpp)
target_include_directories(urdf_kernel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/kernels)
target_link_libraries(urdf_kernel_tests PRIVATE ${urdf_kinematics} urdf_dh_ur5 urdf_dh_panda urdf_panda_arm urdf_references
                                                kingen_generator kingen_catch_main)
target_compile_definitions(urdf_kernel_tests PRIVATE KINGEN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_compile_options(urdf_kernel_tests PRIVATE -Wall -Wextra)
catch_discover_tests(urdf_kernel_tests)

# kingen import loses nothing: generate on the imported spec equals generate on the URDF, byte for byte.
add_test(NAME urdf_import_round_trip
         COMMAND ${CMAKE_COMMAND} -DKINGEN=$<TARGET_FILE:kingen> -DROBOTS=${PROJECT_SOURCE_DIR}/tests/data/robots
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/import_round_trip
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_import_round_trip.cmake)
