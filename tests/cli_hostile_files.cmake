# What flypath reads or writes that others may have put there: FIFOs and /dev/zero in
# place of the files it reads and the logs it writes (tests/cli_hostile_files_test.sh). Cases that need
# povray or blender exit 77: ctest reports them as skipped.
foreach(case manifest-fifo manifest-zero fragment-fifo fragment-zero farm-settings-fifo
             farm-settings-zero scene-fifo scene-zero include-fifo include-zero blend-fifo
             blend-zero blend-large identity-cache-fifo identity-cache-zero log-fifo log-zero)
    add_test(NAME cli_hostile_files_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_hostile_files_test.sh ${case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/cli_hostile_files)
    set_tests_properties(cli_hostile_files_${case} PROPERTIES SKIP_RETURN_CODE 77
                         LABELS "render;hostile" TIMEOUT 200)
endforeach()
