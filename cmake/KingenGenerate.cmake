# kingen_add_kinematics(<target> SPEC <file.yaml> [OUTPUT_DIR <dir>])
# Generates <name>.hpp from the spec at build time (again whenever the spec or kingen changes) and defines
# <target>, an INTERFACE library that puts the header on the include path and links Eigen.
function(kingen_add_kinematics target)
  cmake_parse_arguments(ARG "" "SPEC;OUTPUT_DIR" "" ${ARGN})
  if(NOT ARG_SPEC)
    message(FATAL_ERROR "kingen_add_kinematics(${target}): SPEC is required")
  endif()
  get_filename_component(spec "${ARG_SPEC}" ABSOLUTE)
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  endif()
  # The header is named after the spec's `name:`, which the spec states on a line of its own.
  file(STRINGS "${spec}" name_line REGEX "^name:")
  string(REGEX REPLACE "^name:[ \t]*([A-Za-z_][A-Za-z0-9_]*).*$" "\\1" name "${name_line}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${spec}")
  set(header "${ARG_OUTPUT_DIR}/${name}.hpp")
  add_custom_command(
    OUTPUT "${header}"
    COMMAND kingen::kingen generate "${spec}" -o "${ARG_OUTPUT_DIR}"
    DEPENDS "${spec}" kingen::kingen
    COMMENT "kingen: generating ${name}.hpp"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS "${header}")
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} INTERFACE "${ARG_OUTPUT_DIR}")
  target_link_libraries(${target} INTERFACE Eigen3::Eigen)
endfunction()
