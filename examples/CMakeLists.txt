# Examples built against kernels generated at build time.
kingen_add_kinematics(tower_crane_kinematics SPEC ${PROJECT_SOURCE_DIR}/specs/tower_crane.yaml)
add_executable(tower_crane_controller tower_crane_controller.cpp)
target_link_libraries(tower_crane_controller PRIVATE tower_crane_kinematics)
if(KINGEN_BUILD_TESTS)
  add_test(NAME example_tower_crane_controller COMMAND tower_crane_controller)
endif()
