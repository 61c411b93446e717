find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main shared by all test programs.
add_library(kingen_catch_main STATIC catch_main.cpp)
target_link_libraries(kingen_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(runtime)
add_subdirectory(generator)
