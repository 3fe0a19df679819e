# Inputs that hung, exploded or were misread (issue 11).
#
# Path files that never ended: each case must exit 2 with a located message
# at once. TIMEOUT only turns a regression (a hang that grows memory
# by ~250 MB/s) into a failure instead of a stuck suite; it times nothing.
set(_data "${CMAKE_CURRENT_SOURCE_DIR}/data/path")

foreach(_command check sample)
    # yaml-cpp 0.7's LoadAll looped forever on ',' (path/yaml_documents.h).
    flypath_path_cli_test(cli.${_command}.stray-comma
        "ARGS=${_command}|${_data}/stray-comma.yaml" EXPECT_RC=2 STDOUT_EMPTY=ON
        "STDERR_HAS=stray-comma.yaml:1:1: error: YAML syntax error: unexpected ',' that starts no value")
    # A device was read until memory ran out.
    flypath_path_cli_test(cli.${_command}.dev-zero
        "ARGS=${_command}|/dev/zero" EXPECT_RC=2 STDOUT_EMPTY=ON
        "STDERR_HAS=/dev/zero: error: the path file is not a regular file (a character device)")
    set_tests_properties(cli.${_command}.stray-comma cli.${_command}.dev-zero
                         PROPERTIES TIMEOUT 20)
endforeach()
flypath_path_cli_test(cli.check.dev-urandom
    "ARGS=check|/dev/urandom" EXPECT_RC=2
    "STDERR_HAS=/dev/urandom: error: the path file is not a regular file (a character device)")
flypath_path_cli_test(cli.check.directory
    "ARGS=check|${_data}" EXPECT_RC=2 "STDERR_HAS=error: the path file is a directory")
flypath_path_cli_test(cli.render.stray-comma
    "ARGS=render|${_data}/stray-comma.yaml|-o|${CMAKE_CURRENT_BINARY_DIR}/output/stray-comma"
    EXPECT_RC=2 "STDERR_HAS=stray-comma.yaml:1:1: error: YAML syntax error")
set_tests_properties(cli.check.dev-urandom cli.render.stray-comma PROPERTIES TIMEOUT 20)

# A damaged or foreign manifest.json under `flypath render`, and a large one's journal
# (needs povray: 77 skips).
foreach(_case damaged-entry future-version journal huge-pages)
    add_test(NAME cli_manifest_${_case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_manifest_test.sh ${_case}
                     $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data/render
                     ${CMAKE_CURRENT_BINARY_DIR}/output/cli_manifest)
    set_tests_properties(cli_manifest_${_case} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render")
endforeach()

# Numbers too large to sample: an error naming the value, never bad_alloc.
flypath_path_cli_test(cli.sample.fps-too-high
    "ARGS=sample|${CMAKE_SOURCE_DIR}/paths/orbit.yaml|--fps|1e9" EXPECT_RC=2 STDOUT_EMPTY=ON
    "STDERR_HAS=--fps 1e+09 makes the path 8000000001 frames long|at most 10000000 frames")
flypath_path_cli_test(cli.render.size-too-large
    "ARGS=render|${CMAKE_SOURCE_DIR}/paths/orbit.yaml|--size|100000x100000|-o|${CMAKE_CURRENT_BINARY_DIR}/output/size-too-large"
    EXPECT_RC=2 "STDERR_HAS=--size '100000x100000': 10000000000 pixels")
set_tests_properties(cli.sample.fps-too-high cli.render.size-too-large PROPERTIES TIMEOUT 20)

# Command-line values: a usage error (exit 2) that states the allowed range in
# words, never CLI11's "not in range 0.000000 to 17976931348623157...".
set(_orbit "${CMAKE_SOURCE_DIR}/paths/orbit.yaml")
set(_nowhere "${CMAKE_CURRENT_BINARY_DIR}/output/cli-values")
flypath_path_cli_test(cli.render.threads-zero
    "ARGS=render|${_orbit}|--threads|0|-o|${_nowhere}" EXPECT_RC=2
    "STDERR_HAS=--threads: expected a whole number from 1 to 2147483647, got '0'")
flypath_path_cli_test(cli.render.jobs-negative
    "ARGS=render|${_orbit}|-j|-1|-o|${_nowhere}" EXPECT_RC=2
    "STDERR_HAS=--jobs: expected a whole number from 0 to 2147483647, got '-1'")
foreach(_value 1e300 nan -1)
    flypath_path_cli_test(cli.render.timeout-${_value}
        "ARGS=render|${_orbit}|--timeout|${_value}|-o|${_nowhere}" EXPECT_RC=2
        "STDERR_HAS=--timeout: expected 0 to 1e+06 seconds, got '${_value}'")
endforeach()
# An empty argument cannot travel through cli_path_run.cmake's lists: bash passes it.
add_test(NAME cli.render.frames-empty
         COMMAND bash -c [=[out=$("$0" render "$1" --frames '' -o "$2" 2>&1); rc=$?; echo "$out"; [ $rc = 2 ] && grep -q -- '--frames: is empty' <<<"$out"]=]
                 $<TARGET_FILE:flypath> ${_orbit} ${_nowhere})
set_tests_properties(cli.render.frames-empty PROPERTIES LABELS "cli;path")
flypath_path_cli_test(cli.sample.fps-nan
    "ARGS=sample|${_orbit}|--fps|nan" EXPECT_RC=2 STDOUT_EMPTY=ON
    "STDERR_HAS=--fps: expected a number greater than 0, got 'nan'")
foreach(_modes "," "squad,,euler" "squad,")
    string(MAKE_C_IDENTIFIER "${_modes}" _id)
    flypath_path_cli_test(cli.compare.modes-${_id}
        "ARGS=compare|${_orbit}|--modes|${_modes}|--no-render|-o|${_nowhere}" EXPECT_RC=2
        "STDERR_HAS=--modes: expected names separated by single commas, got '${_modes}'")
endforeach()

# Keys on which the spline has no solution (its angular rates diverge, as in scipy): a
# located error for the mode, never NaN in the output (exit 70); check's table leaves the
# column out and says so.
flypath_path_cli_test(cli.sample.spline-diverges
    "ARGS=sample|${_data}/spline-diverges.yaml|--orientation|spline" EXPECT_RC=2 STDOUT_EMPTY=ON
    "STDERR_HAS=spline-diverges.yaml:31:5: error: --orientation spline (given on the command line) has no solution for these keys|key 7 (line 31) to key 8 (line 34), turns 131.8 degrees in 0.050 s")
flypath_path_cli_test(cli.check.spline-diverges
    "ARGS=check|${_data}/spline-diverges.yaml" EXPECT_RC=1
    "STDOUT_HAS=(no spline column: it has no solution for these keys"
    "STDOUT_LACKS=nan")
flypath_path_cli_test(cli.check.spline-diverges-own
    "ARGS=check|${_data}/spline-diverges-own.yaml" EXPECT_RC=2
    "STDERR_HAS=spline-diverges-own.yaml:31:5: error: orientation: spline has no solution for these keys")
