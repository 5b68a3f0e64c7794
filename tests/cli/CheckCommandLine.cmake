# ctest cli_<program>: the exit-code convention of every amtcal executable and script (README
# "Exit codes") at its command line: --help exits 0 and prints the usage on stdout; a usage error
# (BAD, default an unknown option) exits 2 with exactly one line on stderr that names the program.
# Inputs: COMMAND (the program, e.g. "python3;script.py"), NAME (its name in messages), optional
# PREFIX (arguments before the others, e.g. a subcommand) and BAD (the usage error's arguments).
if(NOT DEFINED BAD)
  set(BAD --no-such-option)
endif()

execute_process(COMMAND ${COMMAND} ${PREFIX} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR out STREQUAL "")
  message(FATAL_ERROR "${NAME} ${PREFIX} --help: exit ${rc} (expected 0 and the usage on stdout)\nstdout: ${out}\nstderr: ${err}")
endif()

execute_process(COMMAND ${COMMAND} ${PREFIX} ${BAD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "\n" newlines "${err}")
list(LENGTH newlines lines)
if(NOT rc EQUAL 2 OR NOT lines EQUAL 1 OR NOT err MATCHES "${NAME}.*\n$")
  message(FATAL_ERROR "${NAME} ${PREFIX} ${BAD}: exit ${rc}, ${lines} lines on stderr (expected exit 2 and one line "
                      "naming ${NAME})\nstderr: ${err}")
endif()
