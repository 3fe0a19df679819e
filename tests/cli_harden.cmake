# Command-line tests of what flypath guarantees under hostile conditions
# (docs/rendering.md, "Reliability"): CPU limits, SIGKILL of flypath, a full disk.
# Cases that need povray, taskset or a tmpfs mount
# exit 77: ctest reports them as skipped.
foreach(case threads-capped orphans full-disk)
    add_test(NAME cli_harden_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_harden_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/cli_harden)
    set_tests_properties(cli_harden_${case} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render")
endforeach()
