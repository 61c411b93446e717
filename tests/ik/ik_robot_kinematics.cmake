# The specs of the robots in tests/ik/ik_robots.hpp, for the programs built over them (ik_closed_form_tests in
# tests/ik/, kingen_bench_ik and kingen_ik_callgrind_driver in bench/): kingen_add_ik_robot_kinematics(PREFIX VAR) adds a kinematics target
# PREFIX_<spec>_kinematics for each (kingen_add_kinematics) and sets VAR to the list of them.
function(kingen_add_ik_robot_kinematics prefix var)
  set(specs
      ${PROJECT_SOURCE_DIR}/specs/two_link_arm.yaml
      ${PROJECT_SOURCE_DIR}/tests/ik/specs/two_link_arm_limited.yaml
      ${PROJECT_SOURCE_DIR}/specs/euler_zyz.yaml
      ${PROJECT_SOURCE_DIR}/specs/rpy.yaml
      ${PROJECT_SOURCE_DIR}/specs/scara.yaml
      ${PROJECT_SOURCE_DIR}/specs/tower_crane.yaml
      ${PROJECT_SOURCE_DIR}/specs/ur5.yaml
      ${PROJECT_SOURCE_DIR}/tests/ik/specs/ur10.yaml
      ${PROJECT_SOURCE_DIR}/tests/ik/specs/puma560.yaml
      ${PROJECT_SOURCE_DIR}/tests/ik/specs/kr6_r900_sixx.yaml
      ${PROJECT_SOURCE_DIR}/tests/ik/specs/irb120.yaml
      ${PROJECT_SOURCE_DIR}/tests/ik/specs/stanford_arm.yaml
      ${PROJECT_SOURCE_DIR}/tests/ik/specs/iiwa14.yaml
      ${PROJECT_SOURCE_DIR}/specs/panda.yaml)
  set(targets "")
  foreach(spec IN LISTS specs)
    get_filename_component(name "${spec}" NAME_WE)
    kingen_add_kinematics(${prefix}_${name}_kinematics SPEC "${spec}")
    list(APPEND targets ${prefix}_${name}_kinematics)
  endforeach()
  set(${var} ${targets} PARENT_SCOPE)
endfunction()
