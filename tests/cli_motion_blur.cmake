# Motion blur from the command line with the real povray (tests/cli_motion_blur_test.sh):
# interrupt and resume, status and --frames, emit's render.sh, compare. Skipped without povray.
foreach(case interrupt status emit compare)
    add_test(NAME cli_motion_blur_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_motion_blur_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/cli_motion_blur)
    set_tests_properties(cli_motion_blur_${case} PROPERTIES SKIP_RETURN_CODE 77
                         LABELS "render;motion-blur" TIMEOUT 300)
endforeach()
# Motion blur in Blender (tests/motion_blur/blender_streak_test.py): the streak of a ball under
# a yawing camera through `flypath render`, with Cycles' and EEVEE's own motion blur and with
# Workbench's sub-frames averaged. Skipped without Blender, numpy or PIL.
foreach(engine cycles eevee workbench)
    add_test(NAME motion_blur.blender_streak.${engine}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/motion_blur/blender_streak_test.py
                     $<TARGET_FILE:flypath>
                     ${CMAKE_CURRENT_BINARY_DIR}/output/motion_blur/blender_streak_${engine}
                     ${engine})
    set_tests_properties(motion_blur.blender_streak.${engine} PROPERTIES SKIP_RETURN_CODE 77
                         LABELS "render;motion-blur;blender" TIMEOUT 300)
endforeach()
# Lens and shutter together (tests/motion_blur/lens_shutter_test.py): a focused streak keeps
# its length, a static camera's out-of-focus disc keeps its thin-lens size with the shutter
# open, and the focus, f-stop and shutter each make the frame stale.
foreach(renderer povray blender)
    add_test(NAME motion_blur.lens_shutter.${renderer}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/motion_blur/lens_shutter_test.py
                     ${renderer} $<TARGET_FILE:flypath>
                     ${CMAKE_CURRENT_BINARY_DIR}/output/motion_blur/lens_shutter_${renderer})
    set_tests_properties(motion_blur.lens_shutter.${renderer} PROPERTIES SKIP_RETURN_CODE 77
                         LABELS "render;motion-blur;lens;${renderer}" TIMEOUT 300)
endforeach()
