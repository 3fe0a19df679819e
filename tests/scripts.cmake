# Scripts are source (docs/architecture.md, "Scripts as files"): every file flypath embeds
# for another language (src/*/scripts/) is checked as what it is, one case per file:
# Python compiles (python3 -m py_compile, its cache kept in the build tree) and sh parses
# (sh -n, then shellcheck when installed; scripts/setup.sh installs it). The scripts as
# flypath fills them in are checked too (tests/generated_scripts_test.sh). A missing tool
# skips (exit 77).
file(GLOB _python CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/scripts/*.py)
file(GLOB _shell CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/scripts/*.sh)
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/script_check.sh)
set(_cache ${CMAKE_CURRENT_BINARY_DIR}/output/pycache)
foreach(_file IN LISTS _python)
    file(RELATIVE_PATH _name ${PROJECT_SOURCE_DIR}/src ${_file})
    add_test(NAME scripts.py_compile.${_name} COMMAND bash ${_check} python ${_file} ${_cache})
endforeach()
foreach(_file IN LISTS _shell)
    file(RELATIVE_PATH _name ${PROJECT_SOURCE_DIR}/src ${_file})
    add_test(NAME scripts.sh_n.${_name} COMMAND bash ${_check} sh ${_file} ${_cache})
    add_test(NAME scripts.shellcheck.${_name} COMMAND bash ${_check} shellcheck ${_file} ${_cache})
endforeach()
add_test(NAME scripts.generated
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generated_scripts_test.sh generated
                 $<TARGET_FILE:flypath> ${CMAKE_CURRENT_SOURCE_DIR}/data
                 ${CMAKE_CURRENT_BINARY_DIR}/output/scripts)
get_property(_scripts_tests DIRECTORY PROPERTY TESTS)
list(FILTER _scripts_tests INCLUDE REGEX "^scripts\\.")
set_tests_properties(${_scripts_tests} PROPERTIES SKIP_RETURN_CODE 77 LABELS scripts)
