# cmake -DCXX=<compiler> -DHEADER=<generated.hpp> -DINCLUDES=<dir|dir...> -DDEFINITIONS=<def|def...>
#       -DWORK=<dir> -P CheckFormatGuard.cmake
#
# Proves the format guard of a generated header: a translation unit including HEADER compiles with the
# DEFINITIONS that kingen_add_kinematics gives its target (KINGEN_GENERATED_FORMAT=<this kingen's format>),
# and fails, with the guard's message asking to regenerate, when KINGEN_GENERATED_FORMAT names another
# format (as a kingen that writes a newer format would define it).
foreach(var CXX HEADER INCLUDES DEFINITIONS WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "CheckFormatGuard.cmake: -D${var}=... is required")
  endif()
endforeach()
string(REPLACE "|" ";" INCLUDES "${INCLUDES}")
string(REPLACE "|" ";" DEFINITIONS "${DEFINITIONS}")
if(NOT DEFINITIONS MATCHES "KINGEN_GENERATED_FORMAT=[0-9]+")
  message(FATAL_ERROR "the target's definitions '${DEFINITIONS}' do not set KINGEN_GENERATED_FORMAT")
endif()

get_filename_component(name "${HEADER}" NAME)
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/format_guard.cpp" "#include \"${name}\"\nint main() { return 0; }\n")
set(flags -std=c++17 -fsyntax-only)
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags "-I${dir}")
endforeach()

# The definitions the target carries: compiles.
set(defines "")
foreach(def IN LISTS DEFINITIONS)
  list(APPEND defines "-D${def}")
endforeach()
execute_process(COMMAND "${CXX}" ${flags} ${defines} "${WORK}/format_guard.cpp"
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${name} does not compile with ${defines}:\n${output}")
endif()

# Another format: must fail, by the guard.
list(FILTER defines EXCLUDE REGEX "^-DKINGEN_GENERATED_FORMAT=")
list(APPEND defines "-DKINGEN_GENERATED_FORMAT=999")
execute_process(COMMAND "${CXX}" ${flags} ${defines} "${WORK}/format_guard.cpp"
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(result EQUAL 0)
  message(FATAL_ERROR "${name} compiled with KINGEN_GENERATED_FORMAT=999: the format guard did not fire")
endif()
if(NOT output MATCHES "incompatible kingen" OR NOT output MATCHES "regenerate")
  message(FATAL_ERROR "${name} failed with KINGEN_GENERATED_FORMAT=999, but not by the format guard:\n${output}")
endif()
string(REGEX MATCH "[^\n]*#error[^\n]*" guard_line "${output}")
message(STATUS "the guard fired as it should: ${guard_line}")
