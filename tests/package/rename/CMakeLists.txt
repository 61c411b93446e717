# A consumer project for scripts/test_package.sh: the test renames the header (NAME arm to arm2) and changes a
# parameter, and then uses_arm, which still includes arm.hpp, must fail to compile while uses_arm2 builds.
cmake_minimum_required(VERSION 3.16)
project(kingen_rename CXX)

find_package(kingen REQUIRED)
kingen_add_kinematics(arm SPEC arm.yaml NAME arm)
# Shares arm's include directory: renaming arm must leave its header alone.
kingen_add_kinematics(base SPEC arm.yaml NAME base OUTPUT_DIR arm)

# Built one at a time by the test; which of them compiles depends on the NAME above.
add_executable(uses_arm EXCLUDE_FROM_ALL uses_arm.cpp)
target_link_libraries(uses_arm PRIVATE arm base)
add_executable(uses_arm2 EXCLUDE_FROM_ALL uses_arm2.cpp)
target_link_libraries(uses_arm2 PRIVATE arm base)
