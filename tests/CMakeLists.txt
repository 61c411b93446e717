find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main shared by all test programs.
add_library(kingen_catch_main STATIC catch_main.cpp)
target_link_libraries(kingen_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(runtime)
add_subdirectory(generator)
add_subdirectory(kernels)
add_subdirectory(ik)
add_subdirectory(loops)
add_subdirectory(orientation)
add_subdirectory(simd)
add_subdirectory(c)
add_subdirectory(urdf)
add_subdirectory(browser)
add_subdirectory(python)

add_test(NAME generated_is_fresh
         COMMAND ${CMAKE_COMMAND} -DKINGEN=$<TARGET_FILE:kingen> -DSPECS=${PROJECT_SOURCE_DIR}/specs
                 -DGENERATED=${PROJECT_SOURCE_DIR}/generated -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fresh
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
add_test(NAME docs_pictures_are_fresh
         COMMAND ${CMAKE_COMMAND} -DKINGEN=$<TARGET_FILE:kingen> -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/docs_pictures.sh
                 -DDOCS=${PROJECT_SOURCE_DIR}/docs -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fresh_docs
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.cmake)
