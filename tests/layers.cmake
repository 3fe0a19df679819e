# The layering rules (CONTRIBUTING.md, "Layout") as ctests (label `layers`).

# No stage of src/ includes a later stage's headers.
add_test(NAME layers.no_upward_includes
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(layers.no_upward_includes PROPERTIES LABELS layers)

# Each folder of src/ adds its sources to one library (or, cli/, the executable).
add_test(NAME layers.one_library_per_folder
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_folder_libraries.sh ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(layers.one_library_per_folder PROPERTIES LABELS layers)

# flypath_core is compiled with a poisoned copy of OpenImageIO's headers first
# on its include path (src/CMakeLists.txt), so that building core fails when
# it includes one. This checks that the trap springs: a file including an
# OpenImageIO header, compiled with core's include directories, fails and
# names the rule.
add_test(NAME layers.core_rejects_openimageio
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
            "-I$<JOIN:$<TARGET_PROPERTY:flypath_core,INCLUDE_DIRECTORIES>,;-I>"
            ${CMAKE_CURRENT_SOURCE_DIR}/data/layers/includes_openimageio.cpp
    COMMAND_EXPAND_LISTS)
set_tests_properties(layers.core_rejects_openimageio PROPERTIES LABELS layers
    PASS_REGULAR_EXPRESSION "includes <OpenImageIO/imagebuf.h>: OpenImageIO belongs to flypath_images only")

# Rooms of one purpose (issue 21): no .cpp over 600 lines, no function over
# 100 (scripts/count_sizes.py says how it counts), and a check that can fail:
# the same script on a generated 120-line function must exit 1.
add_test(NAME layers.file_and_function_sizes
    COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/count_sizes.py ${PROJECT_SOURCE_DIR}/src)
add_test(NAME layers.file_and_function_sizes.detects
    COMMAND sh -c "d=$(mktemp -d) && python3 -c \"print('int f() {'); [print('    g();') for i in range(120)]; print('}')\" > \"$d/long.cpp\" && python3 '${PROJECT_SOURCE_DIR}/scripts/count_sizes.py' \"$d\" | grep -q 'f: 122 lines (function over 100)'; status=$?; rm -rf \"$d\"; exit $status")
set_tests_properties(layers.file_and_function_sizes layers.file_and_function_sizes.detects
    PROPERTIES LABELS layers)
