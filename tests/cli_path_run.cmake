# Runs one flypath command and checks its exit code and output (a ctest helper
# for tests/cli_path.cmake). Variables, lists separated by '|':
#   FLYPATH           the executable
#   ARGS              its arguments
#   EXPECT_RC         the exit code
#   STDOUT_STARTS     stdout must begin with this text
#   STDOUT_HAS        texts stdout must contain
#   STDERR_HAS        texts stderr must contain
#   STDOUT_EMPTY      ON: nothing on stdout (nothing written on errors)
#   STDERR_EMPTY      ON: nothing on stderr
#   STDOUT_LINES      the number of lines on stdout
string(REPLACE "|" ";" _args "${ARGS}")
execute_process(COMMAND "${FLYPATH}" ${_args}
                RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
set(_failed "")
if(NOT "${_rc}" STREQUAL "${EXPECT_RC}")
    string(APPEND _failed "exit code ${_rc}, expected ${EXPECT_RC}\n")
endif()
if(DEFINED STDOUT_STARTS)
    string(LENGTH "${STDOUT_STARTS}" _n)
    string(SUBSTRING "${_out}" 0 ${_n} _head)
    if(NOT _head STREQUAL STDOUT_STARTS)
        string(APPEND _failed "stdout does not start with: ${STDOUT_STARTS}\n")
    endif()
endif()
foreach(_stream out err)
    string(TOUPPER "STD${_stream}_HAS" _var)
    if(DEFINED ${_var})
        string(REPLACE "|" ";" _texts "${${_var}}")
        foreach(_text IN LISTS _texts)
            string(FIND "${_${_stream}}" "${_text}" _at)
            if(_at EQUAL -1)
                string(APPEND _failed "std${_stream} lacks: ${_text}\n")
            endif()
        endforeach()
    endif()
endforeach()
if(STDOUT_EMPTY AND NOT _out STREQUAL "")
    string(APPEND _failed "stdout is not empty\n")
endif()
if(STDERR_EMPTY AND NOT _err STREQUAL "")
    string(APPEND _failed "stderr is not empty\n")
endif()
if(DEFINED STDOUT_LINES)
    string(REGEX MATCHALL "\n" _newlines "${_out}")
    list(LENGTH _newlines _lines)
    if(NOT _lines EQUAL STDOUT_LINES)
        string(APPEND _failed "stdout has ${_lines} lines, expected ${STDOUT_LINES}\n")
    endif()
endif()
if(_failed)
    message(FATAL_ERROR "flypath ${ARGS}\n${_failed}--- stdout:\n${_out}--- stderr:\n${_err}")
endif()
