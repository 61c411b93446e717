# A real browser renders every spec's report (Chromium headless, installed by scripts/setup.sh): the screenshot is
# not blank and the page logs no console message. The PNG is read by png.py, with Python's zlib alone.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME report_renders_in_chromium
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/render_reports.py --kingen $<TARGET_FILE:kingen>
                 --specs ${PROJECT_SOURCE_DIR}/specs --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(report_renders_in_chromium PROPERTIES TIMEOUT 900)
