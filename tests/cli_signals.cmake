# SIGTERM and SIGINT end every command, blocked in I/O or busy computing, leaving
# no temporaries (tests/cli_signals_test.sh). Cases that need povray or blender
# exit 77: ctest reports them as skipped.
foreach(command render compare assemble status check sample emit export import farm)
    foreach(mode io busy)
        add_test(NAME cli_signals_${command}-${mode}
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_signals_test.sh ${command}-${mode}
                         $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                         ${CMAKE_CURRENT_BINARY_DIR}/output/cli_signals)
        set_tests_properties(cli_signals_${command}-${mode} PROPERTIES SKIP_RETURN_CODE 77
                             LABELS "render;signals" TIMEOUT 120)
    endforeach()
endforeach()
# A second signal ends the process in its handler: import's scratch folder goes too.
# And check --clearance stopped while its probes run.
foreach(case import-forced render-forced clearance-probe)
    add_test(NAME cli_signals_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_signals_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/cli_signals)
    set_tests_properties(cli_signals_${case} PROPERTIES SKIP_RETURN_CODE 77
                         LABELS "render;signals" TIMEOUT 120)
endforeach()
