# ctest tcu_maps_relative_to_source_root: a relative AMTCAL_TCU_MAPS entry is resolved against the
# project source root (where `cmake --preset ...` runs), whatever the current directory and the
# directory of the CMakeLists that compiles the maps; a missing map, or a directory, fails the
# configure step with its name. Configures tests/cli/tcu_maps_path/ (no compiler) from WORK.
# Inputs: SOURCE_DIR, WORK, GENERATOR, PYTHON.
set(map tcu/maps/thesis_1_2_power_upshift.csv)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# One build directory throughout: the second configure reuses the first one's Python search.
function(configure maps)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/cli/tcu_maps_path -B ${WORK}/probe
                          -G ${GENERATOR} -DAMTCAL_SOURCE_DIR=${SOURCE_DIR} -DPYTHON=${PYTHON} "-DAMTCAL_TCU_MAPS=${maps}"
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(rc ${rc} PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# Relative to the source root: neither WORK nor tests/cli/tcu_maps_path/ holds tcu/maps/.
configure(${map})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring with AMTCAL_TCU_MAPS=${map} failed (${rc}):\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/probe RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
set(tables ${WORK}/probe/generated/probe_trajectory_tables.cpp)
if(NOT rc EQUAL 0 OR NOT EXISTS ${tables})
  message(FATAL_ERROR "the map generator did not run on ${map} (${rc}):\n${out}\n${err}")
endif()
file(READ ${tables} text)
if(NOT text MATCHES "// Sources: thesis_1_2_power_upshift.csv")
  message(FATAL_ERROR "${tables} was not generated from ${map}:\n${text}")
endif()

# A missing map and a directory: one configure run fails and names each as given and resolved.
configure("${map};out/no-such-dir/map.csv;tcu/maps")
string(REPLACE "\n" " " flat "${err}")
string(REGEX REPLACE " +" " " flat "${flat}")
foreach(case "out/no-such-dir/map.csv|does not exist" "tcu/maps|is a directory")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 bad)
  list(GET case 1 reason)
  set(expected "AMTCAL_TCU_MAPS: map file ${bad} (relative to the project source root: ${SOURCE_DIR}/${bad}) ${reason}")
  string(FIND "${flat}" "${expected}" at)
  if(rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "AMTCAL_TCU_MAPS=${map};${bad}: expected a configure error '${expected}', got (${rc}):\n${err}")
  endif()
endforeach()
