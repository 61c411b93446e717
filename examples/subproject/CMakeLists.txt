# The UR5 controller (../ur5_controller) with kingen included from source instead of installed:
# add_subdirectory() here, FetchContent in a real project:
#   include(FetchContent)
#   FetchContent_Declare(kingen GIT_REPOSITORY <kingen's repository> GIT_TAG <tag>)
#   FetchContent_MakeAvailable(kingen)
# Either way kingen builds its generator first, and kingen_add_kinematics and kingen::runtime work as with
# find_package(kingen). kingen's tests and examples stay off (KINGEN_BUILD_TESTS, KINGEN_BUILD_EXAMPLES).
cmake_minimum_required(VERSION 3.16)
project(ur5_controller_subproject LANGUAGES CXX)

set(KINGEN_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "kingen's source tree")
add_subdirectory("${KINGEN_SOURCE_DIR}" kingen)

kingen_add_kinematics(arm_kinematics SPEC "${KINGEN_SOURCE_DIR}/specs/ur5.yaml")
add_executable(ur5_controller ../ur5_controller/ur5_controller.cpp)
target_link_libraries(ur5_controller PRIVATE arm_kinematics kingen::runtime)
