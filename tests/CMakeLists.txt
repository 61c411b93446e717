find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main shared by all test programs.
add_library(kingen_catch_main STATIC catch_main.cpp)
target_link_libraries(kingen_catch_main PUBLIC Catch2::Catch2)

# The Python tests need an interpreter with NumPy and pytest: Debian's python3, for which scripts/setup.sh installs
# them, may come after another python3 on PATH (pyenv, a virtualenv) that has neither. Without
# -DPython3_EXECUTABLE, the first of these two that imports both is the one every test and module uses.
if(NOT Python3_EXECUTABLE)
  find_program(kingen_path_python3 NAMES python3)
  foreach(candidate IN ITEMS ${kingen_path_python3} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy, pytest" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
    if(missing EQUAL 0)
      set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "the Python 3 interpreter of the tests and modules")
      break()
    endif()
  endforeach()
endif()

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
