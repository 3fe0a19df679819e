# The report page in a real browser (tests/report_page_test.py: python3 drives
# Debian's headless chromium over the DevTools protocol). Each case exits 77,
# shown as skipped, without chromium, or without povray when it renders.
find_program(FLYPATH_PYTHON3 python3)
foreach(case compare render clearance no-render)
    if(FLYPATH_PYTHON3)
        add_test(NAME report.browser.${case}
                 COMMAND ${FLYPATH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_page_test.py
                         ${case} $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data
                         ${CMAKE_CURRENT_BINARY_DIR}/output/report_page)
    else()
        add_test(NAME report.browser.${case}
                 COMMAND sh -c "echo 'SKIPPED: needs python3 (apt-get install python3)'; exit 77")
    endif()
    set_tests_properties(report.browser.${case} PROPERTIES
        SKIP_RETURN_CODE 77 LABELS "report;browser" TIMEOUT 120)
endforeach()
