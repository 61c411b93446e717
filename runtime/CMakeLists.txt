# kingen::runtime: numeric evaluation of a kinematic tree (Eigen only), for controllers and as the
# reference that tests hold generated code against.
# One source per concept; new files join by being there.
file(GLOB kingen_runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(kingen_runtime STATIC ${kingen_runtime_sources})
add_library(kingen::runtime ALIAS kingen_runtime)

target_include_directories(kingen_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
)
target_link_libraries(kingen_runtime PUBLIC Eigen3::Eigen)
target_compile_features(kingen_runtime PUBLIC cxx_std_17)
target_compile_options(kingen_runtime PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra>)
# Controllers are often shared-library plugins, which can only link position-independent code.
set_target_properties(kingen_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Installed as kingen::runtime (see cmake/KingenPackage.cmake): the library and every public header.
set_target_properties(kingen_runtime PROPERTIES EXPORT_NAME runtime)
if(KINGEN_INSTALL)
  install(TARGETS kingen_runtime EXPORT kingenTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
