find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

# Everything but main: the pipeline spec -> model -> derive -> opt -> emit, and the subcommands.
file(GLOB_RECURSE kingen_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kingen/*.cpp)
add_library(kingen_generator STATIC ${kingen_sources})
target_include_directories(kingen_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kingen_generator PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt CLI11::CLI11 kingen::runtime
                                       PRIVATE PkgConfig::URDFDOM)
target_compile_options(kingen_generator PRIVATE -Wall -Wextra)

add_executable(kingen main.cpp)
target_link_libraries(kingen PRIVATE kingen_generator)
target_compile_options(kingen PRIVATE -Wall -Wextra)
add_executable(kingen::kingen ALIAS kingen)

# Installed as kingen::kingen (see cmake/KingenPackage.cmake), an imported executable for
# kingen_add_kinematics; the generator library stays in the build.
if(KINGEN_INSTALL)
  install(TARGETS kingen EXPORT kingenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
