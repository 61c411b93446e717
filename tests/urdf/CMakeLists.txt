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
