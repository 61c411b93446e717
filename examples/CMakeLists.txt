# Examples built against kernels generated at build time, inside this build (kingen_add_kinematics with the
# kingen::kingen built here). ur5_controller/ is a project of its own, built against the installed
# package: scripts/test_package.sh (run by scripts/test.sh).
kingen_add_kinematics(tower_crane_kinematics SPEC ${PROJECT_SOURCE_DIR}/specs/tower_crane.yaml)
add_executable(tower_crane_controller tower_crane_controller.cpp)
target_link_libraries(tower_crane_controller PRIVATE tower_crane_kinematics)
if(KINGEN_BUILD_TESTS)
  add_test(NAME example_tower_crane_controller COMMAND tower_crane_controller)

  # A header from an incompatible kingen must not compile: the guard against the target's
  # KINGEN_GENERATED_FORMAT (cmake/CheckFormatGuard.cmake).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
    get_target_property(crane_definitions tower_crane_kinematics INTERFACE_COMPILE_DEFINITIONS)
    string(REPLACE ";" "|" guard_includes "${CMAKE_CURRENT_BINARY_DIR}/tower_crane_kinematics;${eigen_includes}")
    string(REPLACE ";" "|" guard_definitions "${crane_definitions}")
    add_test(NAME generated_format_guard
             COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                     -DHEADER=${CMAKE_CURRENT_BINARY_DIR}/tower_crane_kinematics/tower_crane.hpp
                     "-DINCLUDES=${guard_includes}" "-DDEFINITIONS=${guard_definitions}"
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/format_guard
                     -P ${PROJECT_SOURCE_DIR}/cmake/CheckFormatGuard.cmake)
  endif()
endif()
