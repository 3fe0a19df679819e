# End-to-end tests of the render-farm features (tests/farm_test.sh). Cases
# that need a missing program (povray, blender, unshare's namespaces) exit 77: ctest
# reports them as skipped.
foreach(case pid-namespaces portable-hashes blender-portable-hashes status bundle lock-free)
    add_test(NAME farm_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/farm)
    set_tests_properties(farm_${case} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;farm")
endforeach()
# A real single-node Slurm cluster (scripts/slurm_cluster.sh): needs root,
# slurm-wlm, munge and povray, else skipped. Alone: it starts daemons on
# fixed ports.
add_test(NAME farm_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:flypath>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/output/farm)
set_tests_properties(farm_slurm PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;farm;slurm"
                     TIMEOUT 240 RUN_SERIAL TRUE)
add_test(NAME cli_status_help COMMAND $<TARGET_FILE:flypath> status --help)
set_tests_properties(cli_status_help PROPERTIES PASS_REGULAR_EXPRESSION "Example: flypath status")
add_test(NAME cli_farm_slurm_help COMMAND $<TARGET_FILE:flypath> farm slurm --help)
set_tests_properties(cli_farm_slurm_help PROPERTIES
    PASS_REGULAR_EXPRESSION "Example: flypath farm slurm")
