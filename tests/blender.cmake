# scenes/markers.pov's balls as a .blend, built once per test run (tests/markers_blend.sh)
# where blender_test_support.h's markersBlend() finds it; the tests that render it require
# the fixture. Without Blender the fixture is skipped, and so are the tests.
set(FLYPATH_MARKERS_BLEND ${CMAKE_CURRENT_BINARY_DIR}/output/blender/markers.blend)
add_test(NAME blender.markers_blend
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/markers_blend.sh --build ${PROJECT_SOURCE_DIR}
                 ${FLYPATH_MARKERS_BLEND})
set_tests_properties(blender.markers_blend PROPERTIES
    SKIP_RETURN_CODE 77 LABELS blender FIXTURES_SETUP markers_blend)
# flypath_require_markers_blend(TEST...): the tests run after the fixture and copy its file.
function(flypath_require_markers_blend)
    set_tests_properties(${ARGN} PROPERTIES FIXTURES_REQUIRED markers_blend)
    set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT
                 FLYPATH_MARKERS_BLEND=${FLYPATH_MARKERS_BLEND})
endfunction()
