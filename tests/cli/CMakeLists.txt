# The command line of every executable and script (README "Exit codes", calib/cli/command_line.hpp,
# cmake/generators/amtcal_cli.py): --help and a usage error per program, the shared validators and
# input-file rule, the bad inputs each executable must reject, and AMTCAL_TCU_MAPS path resolution.
find_package(Python3 QUIET COMPONENTS Interpreter)

# amtcal_cli_check(<name> NAME <program name> COMMAND <command...> [PREFIX <args...>] [BAD <args...>])
function(amtcal_cli_check test)
  cmake_parse_arguments(ARG "" "NAME" "COMMAND;PREFIX;BAD" ${ARGN})
  string(REPLACE ";" "\\;" command "${ARG_COMMAND}")
  set(defs "-DCOMMAND=${command}" -DNAME=${ARG_NAME})
  if(ARG_PREFIX)
    string(REPLACE ";" "\\;" prefix "${ARG_PREFIX}")
    list(APPEND defs "-DPREFIX=${prefix}")
  endif()
  if(ARG_BAD)
    string(REPLACE ";" "\\;" bad "${ARG_BAD}")
    list(APPEND defs "-DBAD=${bad}")
  endif()
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckCommandLine.cmake)
  set_tests_properties(${test} PROPERTIES LABELS cli TIMEOUT 60)
endfunction()

foreach(exe amtcal-calib amtcal-sil amtcal-tcu-node amtcal-plant-node amtcal-lcm2csv)
  amtcal_cli_check(cli_${exe} NAME ${exe} COMMAND $<TARGET_FILE:${exe}>)
endforeach()
foreach(sub evaluate compare tune optimize campaign)
  amtcal_cli_check(cli_amtcal-calib_${sub} NAME "amtcal-calib ${sub}" COMMAND $<TARGET_FILE:amtcal-calib> PREFIX ${sub})
endforeach()
if(AMTCAL_BUILD_BENCHMARKS)
  foreach(exe amtcal-bench amtcal-ga-study amtcal-sil-solver-profile)
    amtcal_cli_check(cli_${exe} NAME ${exe} COMMAND $<TARGET_FILE:${exe}>)
  endforeach()
  # A malformed value is a usage error too (CLI11 alone would exit 105..).
  amtcal_cli_check(cli_amtcal-sil-solver-profile_bad_value NAME amtcal-sil-solver-profile
                   COMMAND $<TARGET_FILE:amtcal-sil-solver-profile> BAD --t 92 abc 84)
endif()
foreach(script amtcal_mapgen amtcal_calgen amtcal_schemagen)
  amtcal_cli_check(cli_${script} NAME ${script}
                   COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/generators/${script}.py)
endforeach()
# The map generator's --out: a missing directory and a directory are usage errors, no traceback.
amtcal_cli_check(cli_amtcal_mapgen_out_missing_dir NAME "amtcal_mapgen: argument --out: /nonexistent/tables.cpp: directory /nonexistent does not exist"
                 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/generators/amtcal_mapgen.py
                 BAD --out /nonexistent/tables.cpp ${PROJECT_SOURCE_DIR}/tcu/maps/thesis_1_2_power_upshift.csv)
amtcal_cli_check(cli_amtcal_mapgen_out_is_directory NAME "amtcal_mapgen: argument --out: ${PROJECT_SOURCE_DIR}/tcu: is a directory"
                 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/generators/amtcal_mapgen.py
                 BAD --out ${PROJECT_SOURCE_DIR}/tcu ${PROJECT_SOURCE_DIR}/tcu/maps/thesis_1_2_power_upshift.csv)
foreach(script plot_front plot_map plot_trace)
  # --help and usage errors do not need matplotlib (imported once a plot is drawn).
  amtcal_cli_check(cli_${script} NAME ${script}.py COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/plots/${script}.py)
endforeach()

amtcal_add_gtest(test_command_line LABEL cli SOURCES test_command_line.cpp LIBS amtcal::cli)

amtcal_add_gtest(test_cli_inputs LABEL cli SOURCES test_cli_inputs.cpp LIBS amtcal::calib)
target_compile_definitions(test_cli_inputs PRIVATE AMTCAL_CALIB_EXE="$<TARGET_FILE:amtcal-calib>"
                           AMTCAL_SIL_EXE="$<TARGET_FILE:amtcal-sil>" AMTCAL_LCM2CSV_EXE="$<TARGET_FILE:amtcal-lcm2csv>"
                           AMTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_inputs amtcal-calib amtcal-sil amtcal-lcm2csv)
if(AMTCAL_BUILD_BENCHMARKS)
  target_compile_definitions(test_cli_inputs PRIVATE
                             AMTCAL_SIL_SOLVER_PROFILE_EXE="$<TARGET_FILE:amtcal-sil-solver-profile>")
  add_dependencies(test_cli_inputs amtcal-sil-solver-profile)
endif()

add_test(NAME tcu_maps_relative_to_source_root
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tcu_maps_path
          -DGENERATOR=${CMAKE_GENERATOR} -DPYTHON=${Python3_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTcuMapsPath.cmake)
set_tests_properties(tcu_maps_relative_to_source_root PROPERTIES LABELS cli TIMEOUT 120)

# The bad-input corpus (tests/corpus/bad_input_corpus.py, docs/TESTING.md): every input kind of
# every executable with one defect per case, made at test time from the shipped good files.
add_test(NAME bad_input_corpus
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/corpus/bad_input_corpus.py
          --calib $<TARGET_FILE:amtcal-calib> --sil $<TARGET_FILE:amtcal-sil> --lcm2csv $<TARGET_FILE:amtcal-lcm2csv>
          --mapgen ${PROJECT_SOURCE_DIR}/cmake/generators/amtcal_mapgen.py --source ${PROJECT_SOURCE_DIR}
          --work ${CMAKE_CURRENT_BINARY_DIR}/bad_input_corpus)
set_tests_properties(bad_input_corpus PROPERTIES LABELS cli TIMEOUT 600)
