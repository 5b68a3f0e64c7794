# The project virtual environment's interpreter (.venv/, made by tools/install-deps.sh from the
# pinned tools/python-requirements.txt): cantools, asammdf, pyxcp, pya2l, a2ltool, autosar-e2e
# and pymoo for the tests that check amtcal against independent implementations. Only tests
# and generators use it; no product needs Python at run time.
set(AMTCAL_TOOLS_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python3"
    CACHE FILEPATH "Python interpreter of the project virtual environment (tools/install-deps.sh)")

# amtcal_add_python_test(<name> LABEL <label> SCRIPT <script.py> [ARGS ...])
# Runs <script.py> with the environment's interpreter. Without the environment the test is still
# registered, and fails with the one command that creates it: a missing tool never passes silently.
function(amtcal_add_python_test name)
  cmake_parse_arguments(ARG "" "LABEL;SCRIPT" "ARGS" ${ARGN})
  if(EXISTS "${AMTCAL_TOOLS_PYTHON}")
    add_test(NAME ${name} COMMAND "${AMTCAL_TOOLS_PYTHON}" "${ARG_SCRIPT}" ${ARG_ARGS})
  else()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo
             "amtcal: ${AMTCAL_TOOLS_PYTHON} missing: run tools/install-deps.sh to create the Python test environment")
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "Python test environment")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${AMTCAL_TEST_TIMEOUT_S})
endfunction()
