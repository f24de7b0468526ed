# tools/view: the page writers (GoogleTest) and the pages in a real browser (headless chromium over the DevTools
# protocol, tests/view/browser.py; skipped, exit 77, when chromium is not installed).
unbolt_add_test(test_view
    SOURCES test_view_pages.cpp
    LIBS unbolt::view unbolt::assets unbolt::core)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND NOT UNBOLT_SANITIZE AND NOT UNBOLT_FUZZ)
    add_test(NAME view_browser
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_view.py $<TARGET_FILE:unbolt>
                     ${CMAKE_CURRENT_BINARY_DIR}/view)
    add_test(NAME report_browser
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py $<TARGET_FILE:unbolt>
                     ${CMAKE_CURRENT_BINARY_DIR}/report)
    set_tests_properties(view_browser report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
