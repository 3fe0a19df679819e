# Fuzz targets (fuzz/README.md). Each <name>_fuzzer.cpp defines one
# LLVMFuzzerTestOneInput and is built twice:
#   <name>_fuzzer  with libFuzzer, only when FLYPATH_BUILD_FUZZERS is ON (clang;
#                  the `fuzz` preset, run by fuzz/run.sh and CI);
#   <name>_replay  with replay_main.cpp in every build with tests: ctest runs it
#                  over the kept regression inputs and the seed corpus, so an
#                  input that once crashed or hung the fuzzer stays fixed in
#                  the release and asan suites too.
set(_fuzz_targets path_loader frame_spec)

if(FLYPATH_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLYPATH_BUILD_FUZZERS needs clang (libFuzzer); use the `fuzz` preset")
endif()

foreach(_name IN LISTS _fuzz_targets)
    if(FLYPATH_BUILD_FUZZERS)
        add_executable(${_name}_fuzzer ${_name}_fuzzer.cpp)
        target_link_libraries(${_name}_fuzzer PRIVATE flypath::core flypath_warnings)
        target_link_options(${_name}_fuzzer PRIVATE -fsanitize=fuzzer)
    endif()
    if(FLYPATH_BUILD_TESTS)
        add_executable(${_name}_replay ${_name}_fuzzer.cpp replay_main.cpp)
        target_link_libraries(${_name}_replay PRIVATE flypath::core flypath_warnings)
    endif()
endforeach()

if(FLYPATH_BUILD_TESTS)
    # The seeds are the repository's own path files: every one of them must
    # load without a crash, a leak (asan preset) or a hang.
    add_test(NAME fuzz.replay.path_loader
             COMMAND path_loader_replay
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/path_loader
                     ${PROJECT_SOURCE_DIR}/paths
                     ${PROJECT_SOURCE_DIR}/tests/data/path
                     ${PROJECT_SOURCE_DIR}/tests/data/render
                     ${PROJECT_SOURCE_DIR}/tests/data/golden)
    add_test(NAME fuzz.replay.frame_spec
             COMMAND frame_spec_replay
                     ${CMAKE_CURRENT_SOURCE_DIR}/seeds/frame_spec)
    set_tests_properties(fuzz.replay.path_loader fuzz.replay.frame_spec
                         PROPERTIES LABELS "fuzz" TIMEOUT 120)
endif()
