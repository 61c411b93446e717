# Installs the CMake package: the targets that generator/ and runtime/ put into the export set
# kingenTargets (kingen::kingen, kingen::runtime), kingenConfig.cmake with kingen_add_kinematics and the
# header format baked in, and kingenConfigVersion.cmake.
include(CMakePackageConfigHelpers)

set(KINGEN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/kingen" CACHE STRING
    "Where the CMake package goes, relative to the install prefix")

# The version kingen --version reports must be the package's.
file(STRINGS "${PROJECT_SOURCE_DIR}/generator/kingen/version.hpp" _kingen_version_line
     REGEX "inline constexpr const char\\* version = \"[^\"]*\";")
string(REGEX REPLACE "^.*\"([^\"]*)\".*$" "\\1" _kingen_source_version "${_kingen_version_line}")
if(NOT _kingen_source_version STREQUAL PROJECT_VERSION)
  message(WARNING "generator/kingen/version.hpp says ${_kingen_source_version}, project() says "
                  "${PROJECT_VERSION}: the package would carry the wrong version")
endif()

install(EXPORT kingenTargets
        NAMESPACE kingen::
        FILE kingenTargets.cmake
        DESTINATION "${KINGEN_INSTALL_CMAKEDIR}")

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/kingenConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/kingenConfig.cmake"
                              INSTALL_DESTINATION "${KINGEN_INSTALL_CMAKEDIR}")
# 0.x releases may break their API at every minor version; from 1.0 on, within a major version only.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(_kingen_compatibility SameMinorVersion)
else()
  set(_kingen_compatibility SameMajorVersion)
endif()
write_basic_package_version_file("${PROJECT_BINARY_DIR}/kingenConfigVersion.cmake"
                                 VERSION "${PROJECT_VERSION}"
                                 COMPATIBILITY ${_kingen_compatibility})
install(FILES "${PROJECT_BINARY_DIR}/kingenConfig.cmake"
              "${PROJECT_BINARY_DIR}/kingenConfigVersion.cmake"
              "${CMAKE_CURRENT_LIST_DIR}/KingenGenerate.cmake"
        DESTINATION "${KINGEN_INSTALL_CMAKEDIR}")
