# kingen_add_kinematics(<target> SPEC <file.yaml|file.urdf> [ROOT <link>] [TIP <link>...] [NAME <name>]
#                       [LANGUAGE CXX|C] [SIMD] [PYTHON [PYTHON_INSTALL_DIR <dir>]] [OUTPUT_DIR <dir>]
#                       [OPTIONS <flag>...])
#
# Generates <name>.hpp from the spec, or from the robot description (URDF), at build time (again whenever the spec or the kingen executable
# changes) and defines <target>, an INTERFACE library that puts the header on the include path, links
# Eigen3::Eigen, requires C++17 and defines KINGEN_GENERATED_FORMAT to the header format this kingen
# writes: a header from an incompatible kingen then fails to compile, asking to be regenerated.
# LANGUAGE C generates the C99 header <name>.h instead (kingen generate --lang c): the target then links the
# math library and requires C99, and needs no Eigen.
# <name> is NAME if given, else the spec's file name up to its first dot (ur5.yaml: ur5), and must be a C++
# identifier. It is always passed as `kingen generate --name <name>`, so it names the header and its namespace
# whatever the spec's `name:` says: CMake never reads the spec (kingen may not be built yet when it configures),
# and NAME lets one spec be generated twice. SIMD generates with --simd (one vector sincos per kernel,
# <kernel>_batch functions) and links what that code needs: SLEEF (pkg-config sleef) and xsimd (find_package).
# PYTHON generates the Python module instead (kingen generate --lang python: <name>.hpp, <name>_py.cpp and the
# stub <name>.pyi) and makes <target> the extension module <name> (pybind11_add_module; needs pybind11 and Python 3
# with its headers, found here unless the project found Python or Python3 itself), built into OUTPUT_DIR beside
# its stub, so that PYTHONPATH=OUTPUT_DIR imports it. PYTHON_INSTALL_DIR installs module and stub into that
# directory (relative to the install prefix), where PYTHONPATH=<prefix>/<dir> imports them.
# ROOT and TIP select a URDF's sub-tree (kingen generate --root, --tip).
# OPTIONS are passed to `kingen generate` verbatim. OUTPUT_DIR defaults to ${CMAKE_CURRENT_BINARY_DIR}/<target>;
# the target removes from it the header it wrote before once that header's name or place changes
# (_kingen_prune_outputs).
#
# The same file serves three uses: this repository's own build, a project that includes kingen with
# add_subdirectory() or FetchContent (both use the kingen::kingen alias of the built executable), and the
# installed package (kingenConfig.cmake sets KINGEN_GENERATED_FORMAT and imports kingen::kingen).

set(_kingen_version_header "${CMAKE_CURRENT_LIST_DIR}/../generator/kingen/version.hpp")
if(EXISTS "${_kingen_version_header}")
  # A source tree: the format is the one generator/kingen/version.hpp states.
  file(STRINGS "${_kingen_version_header}" _kingen_format_line
       REGEX "^[ \t]*inline[ \t]+constexpr[ \t]+int[ \t]+generated_format[ \t]*=[ \t]*[0-9]+[ \t]*;")
  list(LENGTH _kingen_format_line _kingen_format_lines)  # file(STRINGS) escapes the ';' as '\;'
  if(NOT _kingen_format_lines EQUAL 1 OR NOT _kingen_format_line MATCHES "generated_format[ \t]*=[ \t]*([0-9]+)")
    message(FATAL_ERROR "KingenGenerate.cmake: expected one 'inline constexpr int generated_format = N;' "
                        "in ${_kingen_version_header}")
  endif()
  set(KINGEN_GENERATED_FORMAT "${CMAKE_MATCH_1}")
  # Reconfigure when the format changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_kingen_version_header}")
  unset(_kingen_format_line)
  unset(_kingen_format_lines)
elseif(NOT KINGEN_GENERATED_FORMAT MATCHES "^[0-9]+$")
  # The installed package: kingenConfig.cmake sets it before including this file.
  message(FATAL_ERROR "KingenGenerate.cmake: KINGEN_GENERATED_FORMAT is not set; use find_package(kingen) "
                      "or add kingen's source tree")
endif()
unset(_kingen_version_header)
# Global, so that the function sees it from any directory, also that of a project including kingen with
# add_subdirectory() (which does not see kingen's directory variables).
set_property(GLOBAL PROPERTY KINGEN_GENERATED_FORMAT "${KINGEN_GENERATED_FORMAT}")

# A target owns the files it writes into its OUTPUT_DIR, which other targets may share; two lists in its work dir
# record them (absolute paths, one a line). <writing> lists what the current call writes and is rewritten at every
# configure; the build copies it to <written> just before it writes them, so <written> lists only files the
# target wrote. This removes those of <written> that are not among <outputs>, so that a consumer still including
# one fails to compile instead of building against stale kinematics; a file the target did not write is never
# removed. It runs at configure time: NAME, the spec's file name, LANGUAGE and OUTPUT_DIR, all that decides the
# file names, are in the CMake call, so every change of them passes through a configure, whichever generator
# builds and whether or not the target is built afterwards.
function(_kingen_prune_outputs written writing outputs)
  if(EXISTS "${written}")
    file(STRINGS "${written}" previous)
    set(kept "")
    foreach(file IN LISTS previous)
      if(file IN_LIST outputs)
        string(APPEND kept "${file}\n")
      else()
        file(REMOVE "${file}")
      endif()
    endforeach()
    file(WRITE "${written}" "${kept}")
  endif()
  list(JOIN outputs "\n" lines)
  file(WRITE "${writing}" "${lines}\n")
endfunction()

# The extension module <name> from the generated <name>_py.cpp in <output_dir>, built there beside its stub.
function(_kingen_add_python_module target name output_dir format simd install_dir)
  if(NOT Python_FOUND AND NOT Python3_FOUND)
    find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
  endif()
  if(NOT TARGET pybind11::module)
    find_package(pybind11 2.6 CONFIG REQUIRED)
  endif()
  # NO_EXTRAS: no link-time optimisation, which cannot help a module of one translation unit and would compile it
  # once more at every link.
  pybind11_add_module(${target} MODULE NO_EXTRAS "${output_dir}/${name}_py.cpp")
  add_dependencies(${target} ${target}_generate)
  # Imported by its name: the file is <name> plus Python's extension suffix (.cpython-311-x86_64-linux-gnu.so).
  set_target_properties(${target} PROPERTIES OUTPUT_NAME "${name}" LIBRARY_OUTPUT_DIRECTORY "${output_dir}")
  target_include_directories(${target} PRIVATE "${output_dir}")
  target_compile_definitions(${target} PRIVATE KINGEN_GENERATED_FORMAT=${format})
  target_compile_features(${target} PRIVATE cxx_std_17)
  if(NOT TARGET Eigen3::Eigen)
    find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  endif()
  target_link_libraries(${target} PRIVATE Eigen3::Eigen)
  if(simd)
    _kingen_link_simd(${target} PRIVATE)
  endif()
  if(install_dir)
    install(TARGETS ${target} LIBRARY DESTINATION "${install_dir}")
    install(FILES "${output_dir}/${name}.pyi" DESTINATION "${install_dir}")
  endif()
endfunction()

# What --simd code needs: SLEEF and the xsimd headers.
function(_kingen_link_simd target scope)
  # xsimd is header-only; Debian's xsimd target also links an xtl it does not install, so only its headers.
  find_package(xsimd REQUIRED)
  if(NOT TARGET PkgConfig::SLEEF)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
  endif()
  target_include_directories(${target} ${scope} ${xsimd_INCLUDE_DIRS})
  target_link_libraries(${target} ${scope} PkgConfig::SLEEF)
endfunction()

function(kingen_add_kinematics target)
  cmake_parse_arguments(ARG "SIMD;PYTHON" "SPEC;ROOT;NAME;LANGUAGE;OUTPUT_DIR;PYTHON_INSTALL_DIR" "TIP;OPTIONS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "kingen_add_kinematics(${target}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_SPEC)
    message(FATAL_ERROR "kingen_add_kinematics(${target}): SPEC is required")
  endif()
  if(NOT ARG_LANGUAGE)
    set(ARG_LANGUAGE CXX)
  endif()
  if(ARG_LANGUAGE STREQUAL "CXX")
    set(extension ".hpp")
  elseif(ARG_LANGUAGE STREQUAL "C")
    set(extension ".h")
    if(ARG_SIMD)
      message(FATAL_ERROR "kingen_add_kinematics(${target}): SIMD writes C++; it cannot be combined with LANGUAGE C")
    endif()
  else()
    message(FATAL_ERROR "kingen_add_kinematics(${target}): LANGUAGE is CXX or C, not ${ARG_LANGUAGE}")
  endif()
  if(ARG_PYTHON AND NOT ARG_LANGUAGE STREQUAL "CXX")
    message(FATAL_ERROR "kingen_add_kinematics(${target}): PYTHON binds the C++ header; it cannot be combined with LANGUAGE C")
  endif()
  if(ARG_PYTHON_INSTALL_DIR AND NOT ARG_PYTHON)
    message(FATAL_ERROR "kingen_add_kinematics(${target}): PYTHON_INSTALL_DIR installs a Python module: give PYTHON")
  endif()
  if(NOT TARGET kingen::kingen)
    message(FATAL_ERROR "kingen_add_kinematics(${target}): no kingen::kingen target; "
                        "use find_package(kingen) or add kingen's source tree first")
  endif()
  get_filename_component(spec "${ARG_SPEC}" ABSOLUTE)
  if(NOT EXISTS "${spec}")
    message(FATAL_ERROR "kingen_add_kinematics(${target}): no spec ${spec}")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  endif()
  get_filename_component(output_dir "${ARG_OUTPUT_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  if(ARG_NAME)
    set(name "${ARG_NAME}")
  else()
    get_filename_component(name "${spec}" NAME_WE)
  endif()
  if(NOT name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    if(ARG_NAME)
      message(FATAL_ERROR "kingen_add_kinematics(${target}): NAME ${name} is not a C++ identifier")
    endif()
    message(FATAL_ERROR "kingen_add_kinematics(${target}): the header would be named '${name}' after the spec "
                        "file ${spec}, which is not a C++ identifier; give NAME <identifier>")
  endif()
  # The header kingen writes is then the one named here.
  set(options ${ARG_OPTIONS} --name "${name}")
  if(ARG_SIMD)
    list(APPEND options --simd)
  endif()
  if(ARG_ROOT)
    list(APPEND options --root "${ARG_ROOT}")
  endif()
  foreach(tip IN LISTS ARG_TIP)
    list(APPEND options --tip "${tip}")
  endforeach()
  if(ARG_LANGUAGE STREQUAL "C")
    list(APPEND options --lang c)
  endif()
  if(ARG_PYTHON)
    list(APPEND options --lang python)
  endif()
  get_property(format GLOBAL PROPERTY KINGEN_GENERATED_FORMAT)

  # kingen writes into a directory of the target's own; each file is copied only when its content changed, and
  # the stamp records the run. So a spec edit or a new kingen that leaves the output as it was rebuilds no
  # dependent (the byproducts keep their time stamps; Ninja restats them).
  set(work_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}.kingen")
  set(stamp "${work_dir}/${name}.stamp")
  set(written "${work_dir}/outputs")
  set(writing "${work_dir}/outputs.next")
  set(generated "${name}${extension}")  # what kingen writes: the header, for PYTHON also the module and its stub
  if(ARG_PYTHON)
    list(APPEND generated "${name}_py.cpp" "${name}.pyi")
  endif()
  set(outputs "")
  set(copies "")
  foreach(file IN LISTS generated)
    list(APPEND outputs "${output_dir}/${file}")
    list(APPEND copies COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${work_dir}/${file}" "${output_dir}/${file}")
  endforeach()
  _kingen_prune_outputs("${written}" "${writing}" "${outputs}")
  list(JOIN generated ", " comment)
  add_custom_command(
    OUTPUT "${stamp}"
    BYPRODUCTS ${outputs}
    COMMAND kingen::kingen generate "${spec}" -o "${work_dir}" ${options}
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${output_dir}"
    # Recorded before the copy, so that no file the target wrote goes unrecorded.
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${writing}" "${written}"
    ${copies}
    COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
    # The target name orders the build in-tree; the file makes an imported (installed) kingen a
    # dependency too.
    DEPENDS "${spec}" kingen::kingen "$<TARGET_FILE:kingen::kingen>"
    COMMENT "kingen: generating ${comment}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS "${stamp}")
  if(ARG_PYTHON)
    _kingen_add_python_module(${target} ${name} "${output_dir}" "${format}" "${ARG_SIMD}" "${ARG_PYTHON_INSTALL_DIR}")
    return()
  endif()

  add_library(${target} INTERFACE)
  # Dependencies of an interface library are followed by the targets that link it.
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} INTERFACE "${output_dir}")
  target_compile_definitions(${target} INTERFACE KINGEN_GENERATED_FORMAT=${format})
  if(ARG_LANGUAGE STREQUAL "C")
    if(UNIX)
      target_link_libraries(${target} INTERFACE m)  # libm, where the C library keeps it apart
    endif()
    target_compile_features(${target} INTERFACE c_std_99)
    return()
  endif()
  if(NOT TARGET Eigen3::Eigen)
    # Imported targets are visible only in the directory that found them: find Eigen here too.
    find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  endif()
  target_link_libraries(${target} INTERFACE Eigen3::Eigen)
  target_compile_features(${target} INTERFACE cxx_std_17)
  if(ARG_SIMD)
    _kingen_link_simd(${target} INTERFACE)
  endif()
endfunction()
