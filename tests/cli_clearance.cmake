# `flypath check --clearance` through POV-Ray (issue 25; tests/cli_clearance_test.sh): a
# path grazing a wall of scenes/gallery.pov, one through it, a clock-animated ball crossing
# a path, a path in the open, check --plot's clearance curve, render and compare
# --clearance, and the scenes it cannot probe. Cases that run povray skip without it.
foreach(case wall through-wall moving open plot commands no-geometry unprobeable)
    add_test(NAME cli_clearance_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_clearance_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data
                     ${CMAKE_CURRENT_BINARY_DIR}/output/cli_clearance)
    set_tests_properties(cli_clearance_${case} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render")
endforeach()
