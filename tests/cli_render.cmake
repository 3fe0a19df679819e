# Command-line tests of `flypath render` and `flypath emit`. The cases that run
# povray exit 77 when it is missing: ctest reports them as skipped.
foreach(case resume interrupt syntax-error emit bad-frames chunks povray-missing assemble
             folder-size stale-frames stride assemble-defaults start-number emit-start-number
             folder-orientation wide-names report-cap
             assemble-interrupt render-assembly-interrupt progress full-disk)
    add_test(NAME cli_render_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_render_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/cli_render)
    set_tests_properties(cli_render_${case} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render")
endforeach()

add_test(NAME cli_render_help COMMAND $<TARGET_FILE:flypath> render --help)
set_tests_properties(cli_render_help PROPERTIES
    PASS_REGULAR_EXPRESSION "Example: flypath render paths/flythrough.yaml")
add_test(NAME cli_emit_help COMMAND $<TARGET_FILE:flypath> emit --help)
set_tests_properties(cli_emit_help PROPERTIES PASS_REGULAR_EXPRESSION "Example: flypath emit")
add_test(NAME cli_render_bad_frames_message
         COMMAND $<TARGET_FILE:flypath> render ${CMAKE_CURRENT_SOURCE_DIR}/data/render/tiny.yaml
                 -o ${CMAKE_CURRENT_BINARY_DIR}/output/cli_render/bad_frames --frames 5-2)
set_tests_properties(cli_render_bad_frames_message PROPERTIES
    PASS_REGULAR_EXPRESSION "--frames '5-2': '5-2' ends before it starts")

# A scene failing every frame alike stops the run (render/failure_policy.h).
foreach(case stops keep-going)
    add_test(NAME cli_render_scene_failure_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_failure_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/cli_failure)
    set_tests_properties(cli_render_scene_failure_${case} PROPERTIES
        SKIP_RETURN_CODE 77 LABELS "render")
endforeach()
# A Blender render interrupted mid-run (issue 13), skipped without Blender.
add_test(NAME cli_blender_render_interrupt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_blender_render_test.sh
                 $<TARGET_FILE:flypath> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/output)
set_tests_properties(cli_blender_render_interrupt PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;blender")
# --threads reaches Blender as -t (issue 13), skipped without Blender.
add_test(NAME cli_blender_threads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_blender_threads_test.sh threads
                 $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                 ${CMAKE_CURRENT_BINARY_DIR}/output)
set_tests_properties(cli_blender_threads PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;blender")
# emit's render.sh passes --threads to Blender as -t, as render does (issue 13).
add_test(NAME cli_blender_emit_threads
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_blender_threads_test.sh emit
                 $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                 ${CMAKE_CURRENT_BINARY_DIR}/output)
set_tests_properties(cli_blender_emit_threads PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;blender")
