include(Catch)

# Unit tests: one file per module, Catch2 tags per area ([rotation], [squad],
# [euler], [yaml], [sampling], [pov], [render], [image], [report], [golden]).
add_executable(flypath_tests
    test_main.cpp
    quaternion_test.cpp
    trig_test.cpp
    euler_test.cpp
    squad_test.cpp
    squad_timed_test.cpp
    spline_test.cpp
    tcb_test.cpp
    closed_track_test.cpp
    interpolation_path_test.cpp
    path_file_test.cpp
    yaml_documents_test.cpp
    yaml_tree_test.cpp
    exact_number_test.cpp
    number_format_test.cpp
    messages_test.cpp
    path_limits_test.cpp
    input_file_test.cpp
    sampling_test.cpp
    lens_test.cpp
    follow_test.cpp
    shake_test.cpp
    shutter_test.cpp
    easing_test.cpp
    eased_commands_test.cpp
    speed_ramps_test.cpp
    pose_match_test.cpp
    scene_writer_test.cpp
    camera_frames_test.cpp
    blender_export_test.cpp
    export_subframes_test.cpp
    blender_proof_test.cpp
    blender_import_test.cpp
    blender_render_test.cpp
    blender_gallery_test.cpp
    blender_clearance_test.cpp
    frame_spec_test.cpp
    manifest_test.cpp
    manifest_entries_test.cpp
    manifest_journal_test.cpp
    huge_page_heap_test.cpp
    directory_names_test.cpp
    output_folder_test.cpp
    atomic_file_test.cpp
    child_process_test.cpp
    render_runner_test.cpp
    chunked_render_test.cpp
    motion_blur_test.cpp
    png_check_test.cpp
    failure_policy_test.cpp
    povray_log_test.cpp
    frame_sequence_test.cpp
    contact_sheet_test.cpp
    gif_writer_test.cpp
    video_writer_test.cpp
    sequence_assembler_test.cpp
    image_compare_test.cpp
    plot_test.cpp
    motion_report_test.cpp
    comparison_sequence_test.cpp
    side_by_side_test.cpp
    path_motion_test.cpp
    judder_test.cpp
    comfort_limits_test.cpp
    retime_test.cpp
    path_map_test.cpp
    compare_command_test.cpp
    report_page_test.cpp
    report_pages_test.cpp
    exit_status_test.cpp
    sample_command_test.cpp
    key_fit_test.cpp
    clearance_test.cpp
    status_command_test.cpp
    frame_hash_test.cpp
    frame_stamps_test.cpp
    usable_cpus_test.cpp
    parallel_tasks_test.cpp
    scene_name_test.cpp
    render_hardening_test.cpp
    farm_settings_test.cpp
    quoting_test.cpp
)
target_link_libraries(flypath_tests PRIVATE
    flypath::core flypath::images Catch2::Catch2 flypath_warnings nlohmann_json::nlohmann_json)
# Tests read data copied into the repository (tests/data), never ../shared.
target_compile_definitions(flypath_tests PRIVATE
    FLYPATH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FLYPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLYPATH_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
# A case that needs a missing tool (povray, ffmpeg) exits with 77: ctest shows
# it as skipped, never as passed (tests/test_skip.h).
# --warn NoTests: a case whose name the filter cannot match (a `;` cut by
# discovery) fails instead of passing with no test run.
# The [blender] cases run after the fixture that builds markers.blend (tests/blender.cmake).
catch_discover_tests(flypath_tests TEST_SPEC "~[blender]" EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_RETURN_CODE 77)
catch_discover_tests(flypath_tests TEST_SPEC "[blender]" EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_REQUIRED markers_blend)

# Command-line smoke tests (ctest cases running the flypath executable).
include(blender.cmake)
include(scripts.cmake)
include(cli_path.cmake)
include(cli_fit.cmake)
include(cli_retime.cmake)
include(cli_clearance.cmake)
include(cli_bad_inputs.cmake)
include(cli_scenes.cmake)
include(cli_render.cmake)
include(cli_motion_blur.cmake)
include(farm.cmake)
include(cli_image.cmake)
include(cli_options.cmake)
include(cli_compare.cmake)
include(layers.cmake)
include(cli_harden.cmake)
include(cli_hostile_files.cmake)
include(cli_signals.cmake)
include(report_page.cmake)
include(lens.cmake)
include(doc_links.cmake)
flypath_require_markers_blend(cli_blender_render_interrupt cli_blender_threads
    cli_blender_emit_threads farm_blender farm_slurm_blender hostile_names.render-blender)

# Golden-image tests (ctest label `golden`): their own executable, because
# they render with povray. The hidden case "[.golden-render]" renders every golden
# frame afresh as a fixture; the discovered cases then compare. Without
# povray every case exits 77 (skipped). FLYPATH_UPDATE_GOLDEN=1 rewrites
# golden/*.png (docs/golden-tests.md).
add_executable(flypath_golden_tests
    test_main.cpp
    golden_test.cpp
    golden_support.cpp
)
target_link_libraries(flypath_golden_tests PRIVATE
    flypath::core flypath::images Catch2::Catch2 flypath_warnings)
target_compile_definitions(flypath_golden_tests PRIVATE
    FLYPATH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FLYPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLYPATH_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
add_test(NAME golden.render COMMAND flypath_golden_tests "[golden-render]")
set_tests_properties(golden.render PROPERTIES
    LABELS golden SKIP_RETURN_CODE 77 FIXTURES_SETUP golden_renders)
catch_discover_tests(flypath_golden_tests TEST_PREFIX "golden." EXTRA_ARGS --warn NoTests
    PROPERTIES LABELS golden SKIP_RETURN_CODE 77 FIXTURES_REQUIRED golden_renders)

# The installed tree runs without the build tree (README, "Installing").
add_test(NAME install.smoke
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/output/install
            -DBINDIR=${CMAKE_INSTALL_BINDIR} -DLIBDIR=${FLYPATH_PRIVATE_LIBDIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_smoke.cmake)
