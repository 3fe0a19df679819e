# End-to-end tests of the render-farm features (tests/farm_test.sh). Cases
# that need a missing program (povray, unshare's namespaces) exit 77: ctest
# reports them as skipped.
foreach(case pid-namespaces portable-hashes)
    add_test(NAME farm_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/farm)
    set_tests_properties(farm_${case} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;farm")
endforeach()
