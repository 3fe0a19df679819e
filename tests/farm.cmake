# End-to-end tests of the render-farm features (tests/farm_test.sh). Cases
# that need a missing program (povray, blender, unshare's namespaces) exit 77: ctest
# reports them as skipped.
foreach(case pid-namespaces portable-hashes blender-portable-hashes status status-programs
             status-record status-json status-verbosity bundle lock-free blender)
    add_test(NAME farm_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/farm)
    set_tests_properties(farm_${case} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;farm")
endforeach()
# A real single-node Slurm cluster (scripts/slurm_cluster.sh): needs root,
# slurm-wlm, munge and povray (farm_slurm) or Blender (farm_slurm_blender),
# else skipped. Alone: each starts daemons on fixed ports.
add_test(NAME farm_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh povray $<TARGET_FILE:flypath>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/output/farm)
add_test(NAME farm_slurm_blender
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh blender $<TARGET_FILE:flypath>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/output/farm)
set_tests_properties(farm_slurm farm_slurm_blender PROPERTIES SKIP_RETURN_CODE 77
                     LABELS "render;farm;slurm" TIMEOUT 240 RUN_SERIAL TRUE)
add_test(NAME cli_status_help COMMAND $<TARGET_FILE:flypath> status --help)
set_tests_properties(cli_status_help PROPERTIES PASS_REGULAR_EXPRESSION "Example: flypath status")
add_test(NAME cli_farm_slurm_help COMMAND $<TARGET_FILE:flypath> farm slurm --help)
set_tests_properties(cli_farm_slurm_help PROPERTIES
    PASS_REGULAR_EXPRESSION "Example: flypath farm slurm")
# --quiet and --verbose of farm slurm (no povray needed: it only writes files).
set(_farm_out "${CMAKE_CURRENT_BINARY_DIR}/output/farm")
flypath_cli_run_test(cli.quiet.farm "cli;farm"
    "ARGS=farm|slurm|${CMAKE_CURRENT_SOURCE_DIR}/data/render/tiny.yaml|-o|${_farm_out}/quiet|--chunk-size|4|-q"
    EXPECT_RC=0 STDOUT_EMPTY=ON STDERR_EMPTY=ON)
flypath_cli_run_test(cli.verbose.farm "cli;farm"
    "ARGS=farm|slurm|${CMAKE_CURRENT_SOURCE_DIR}/data/render/tiny.yaml|-o|${_farm_out}/verbose|--chunk-size|4|--verbose"
    EXPECT_RC=0 "STDOUT_HAS=10 frames in 3 chunks of 4"
    "STDERR_HAS=flypath: farm: 10 frames of |rendered with povray over |flypath: farm: wrote ${_farm_out}/verbose/farm/render.sbatch: the job array, whose tasks run |--chunk-size 4 --no-assemble|flypath: farm: wrote ${_farm_out}/verbose/farm/resubmit.sh: ")
