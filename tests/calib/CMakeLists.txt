amtcal_add_gtest(test_calib LABEL calib
  SOURCES test_sil_coupling.cpp test_shift_quality.cpp test_shift_quality_output_speed.cpp test_shuffle.cpp test_trace_csv.cpp test_mdf4.cpp test_config.cpp
  LIBS amtcal::calib ZLIB::ZLIB)

amtcal_add_gtest(test_map_csv LABEL calib SOURCES test_map_csv.cpp LIBS amtcal::calib)
find_package(Python3 QUIET COMPONENTS Interpreter)
amtcal_add_gtest(test_tune_calibration_file LABEL calib SOURCES test_tune_calibration_file.cpp LIBS amtcal::calib)
target_compile_definitions(test_tune_calibration_file PRIVATE AMTCAL_PYTHON="${Python3_EXECUTABLE}"
                           AMTCAL_CALGEN="${PROJECT_SOURCE_DIR}/cmake/generators/amtcal_calgen.py"
                           AMTCAL_TCU_CALIBRATION_FILE="${AMTCAL_TCU_CALIBRATION}" AMTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
amtcal_add_gtest(test_tune_job LABEL calib SOURCES test_tune_job.cpp LIBS amtcal::calib)
target_compile_definitions(test_tune_job PRIVATE AMTCAL_CALIB_EXE="$<TARGET_FILE:amtcal-calib>"
                           AMTCAL_SIL_EXE="$<TARGET_FILE:amtcal-sil>" AMTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_tune_job amtcal-calib amtcal-sil)
amtcal_add_gtest(test_compare_job LABEL calib SOURCES test_compare_job.cpp LIBS amtcal::calib)
target_compile_definitions(test_map_csv PRIVATE AMTCAL_MAP_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/data/maps"
                                                AMTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The build-time generator gives the same verdict, message for message, on every fixture.
add_test(NAME map_format_agreement
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DGENERATOR=${PROJECT_SOURCE_DIR}/cmake/generators/amtcal_mapgen.py
          -DFIXTURES=${CMAKE_CURRENT_SOURCE_DIR}/data/maps -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckMapgenFixtures.cmake)
set_tests_properties(map_format_agreement PROPERTIES LABELS calib)

amtcal_add_gtest(test_evaluate_cli LABEL calib
  SOURCES test_evaluate_cli.cpp
  LIBS amtcal::calib nlohmann_json::nlohmann_json)
target_compile_definitions(test_evaluate_cli PRIVATE AMTCAL_CALIB_EXE="$<TARGET_FILE:amtcal-calib>")
add_dependencies(test_evaluate_cli amtcal-calib)

# The executable answers --help and --version and rejects unknown subcommands.
add_test(NAME amtcal_calib_version COMMAND amtcal-calib --version)
set_tests_properties(amtcal_calib_version PROPERTIES LABELS calib PASS_REGULAR_EXPRESSION "amtcal-calib ${PROJECT_VERSION}")
add_test(NAME amtcal_calib_rejects_unknown_subcommand COMMAND amtcal-calib no-such-command)
set_tests_properties(amtcal_calib_rejects_unknown_subcommand PROPERTIES LABELS calib WILL_FAIL TRUE)

# The optimizers alone: these three link amtcal::opt and GoogleTest, nothing of tcu/, plant/ or
# the rest of calib/ (the adapters onto the SiL bench are tested in problems/ and sil/).
amtcal_add_gtest(test_calib_opt LABEL calib
  SOURCES opt/test_batch_evaluator.cpp
  LIBS amtcal::opt)

amtcal_add_gtest(test_controller_tuning LABEL sil SOURCES problems/test_controller_tuning.cpp LIBS amtcal::calib)

amtcal_add_gtest(test_calib_ga LABEL calib
  SOURCES opt/test_binary_coding.cpp opt/test_ga_operators.cpp opt/test_ga_settings.cpp opt/test_ga.cpp
  LIBS amtcal::opt)

amtcal_add_gtest(test_calib_moo LABEL calib
  SOURCES opt/test_pareto_tools.cpp opt/test_moo_metrics.cpp opt/test_variation_operators.cpp
          opt/test_moo_algorithms.cpp opt/test_front_picks.cpp
  LIBS amtcal::opt)

# Closed-loop SiL tests (TCU against the plant), label sil.
amtcal_add_gtest(test_sil LABEL sil
  SOURCES sil/test_sync_shift.cpp sil/test_sync_shift_early_stop.cpp sil/test_scenario_files.cpp sil/test_shift_problem.cpp
  LIBS amtcal::calib ZLIB::ZLIB)
list(GET AMTCAL_TCU_MAPS 0 AMTCAL_FIRST_TCU_MAP)
target_compile_definitions(test_sil PRIVATE AMTCAL_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                                           AMTCAL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                           AMTCAL_FIRST_TCU_MAP="${AMTCAL_FIRST_TCU_MAP}")

# The complete TCU (tcu_step) against the plant with engine, driveline and vehicle.
file(GLOB AMTCAL_VEHICLE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sil/test_vehicle_*.cpp)
amtcal_add_gtest(test_sil_vehicle LABEL sil SOURCES ${AMTCAL_VEHICLE_TESTS} LIBS amtcal::calib)
target_compile_definitions(test_sil_vehicle PRIVATE AMTCAL_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                                                    AMTCAL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                    AMTCAL_SIL_EXE="$<TARGET_FILE:amtcal-sil>"
                                                    AMTCAL_CALIB_EXE="$<TARGET_FILE:amtcal-calib>")
add_dependencies(test_sil_vehicle amtcal-sil amtcal-calib)

amtcal_add_gtest(test_sil_cli LABEL sil
  SOURCES sil/test_sil_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_sil_cli PRIVATE AMTCAL_SIL_EXE="$<TARGET_FILE:amtcal-sil>"
                                                AMTCAL_CALIB_EXE="$<TARGET_FILE:amtcal-calib>"
                                                AMTCAL_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(test_sil_cli amtcal-sil amtcal-calib)

# amtcal-calib optimize: small SiL runs (about 100 shifts each), resume, thread counts, config errors.
amtcal_add_gtest(test_optimize_job LABEL sil SOURCES test_optimize_job.cpp LIBS amtcal::calib)
target_compile_definitions(test_optimize_job PRIVATE AMTCAL_CALIB_EXE="$<TARGET_FILE:amtcal-calib>"
                                                     AMTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_optimize_job amtcal-calib)

# NSGA-II against an independent implementation (pymoo, project virtual environment) on ZDT2,
# whose concave front is lost when evaluations go to copies of parents: median hypervolume of
# seeds 1-5 at 10,000 evaluations at least 0.97 of pymoo's.
amtcal_add_python_test(moo_nsga2_matches_pymoo_on_zdt2 LABEL calib SCRIPT ${PROJECT_SOURCE_DIR}/bench/compare_with_pymoo.py
  ARGS --amtcal-calib $<TARGET_FILE:amtcal-calib> --problems zdt2 --algorithms nsga2 --seeds 5 --min-ratio 0.97)

# Campaigns (docs/CALIBRATION.md): config and grid; the job on a tiny grid in SiL.
amtcal_add_gtest(test_campaign_config LABEL calib SOURCES test_campaign_config.cpp LIBS amtcal::calib)
target_compile_definitions(test_campaign_config PRIVATE AMTCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
amtcal_add_gtest(test_campaign_job LABEL sil SOURCES test_campaign_job.cpp LIBS amtcal::calib)
target_compile_definitions(test_campaign_job PRIVATE AMTCAL_CALIB_EXE="$<TARGET_FILE:amtcal-calib>")
add_dependencies(test_campaign_job amtcal-calib)

# The same campaign on 2 MPI ranks (loopback only) and in one process: identical maps, fronts
# and DCM, byte for byte (the maps' created stamp is fixed with --created).
add_test(NAME campaign_mpi_matches_one_process
  COMMAND ${CMAKE_COMMAND} -DCALIB=$<TARGET_FILE:amtcal-calib> -DMPIRUN=${AMTCAL_MPIEXEC}
          -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/data/campaign/mpi.toml -DWORK=${CMAKE_CURRENT_BINARY_DIR}/campaign_mpi
          -P ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_mpi.cmake)
# LeakSanitizer (debug preset) reports allocations inside libmpi at exit; they are not ours.
set_tests_properties(campaign_mpi_matches_one_process PROPERTIES LABELS sil TIMEOUT ${AMTCAL_TEST_TIMEOUT_S} ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)

# Map round trip: campaign -> maps -> generated tables -> rebuilt TCU -> SiL shifts follow the map.
add_test(NAME map_round_trip
  COMMAND ${CMAKE_COMMAND} -DCALIB=$<TARGET_FILE:amtcal-calib> -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/data/campaign/tiny.toml
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/map_round_trip -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DCALIB_LIB=$<TARGET_FILE:amtcal_calib> -DPLANT_LIB=$<TARGET_FILE:amtcal_plant> -DMDF4_LIB=$<TARGET_FILE:amtcal_mdf4>
          -DGENERATOR=${CMAKE_GENERATOR} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DCXX=${CMAKE_CXX_COMPILER}
          "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sil/test_map_round_trip.cmake)
math(EXPR round_trip_timeout_s "2 * ${AMTCAL_TEST_TIMEOUT_S}")  # it builds a TCU from source first
# Label builds-project: the debug (sanitizer) preset leaves it out -- under ASan it spends minutes
# compiling the sub-project, and the map path it checks is the same code the default preset runs.
set_tests_properties(map_round_trip PROPERTIES LABELS "sil;builds-project" TIMEOUT ${round_trip_timeout_s})

# Plots (tools/plots, matplotlib Agg): a python3 that has matplotlib -- Debian's lives in
# /usr/bin, which another python3 earlier on PATH (pyenv, venv) may hide.
set(AMTCAL_PLOT_PYTHON "")
foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
  if(NOT AMTCAL_PLOT_PYTHON AND EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import matplotlib" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(AMTCAL_PLOT_PYTHON ${candidate})
    endif()
  endif()
endforeach()
add_test(NAME campaign_plots
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${AMTCAL_PLOT_PYTHON} -DPLOTS=${PROJECT_SOURCE_DIR}/tools/plots
          -DSIL=$<TARGET_FILE:amtcal-sil> -DFRONT=${CMAKE_CURRENT_SOURCE_DIR}/data/campaign/front_1-2_1500rpm.csv
          -DMAP=${PROJECT_SOURCE_DIR}/tcu/maps/thesis_1_2_power_upshift.csv -DWORK=${CMAKE_CURRENT_BINARY_DIR}/campaign_plots
          -P ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_plots.cmake)
set_tests_properties(campaign_plots PROPERTIES LABELS calib SKIP_REGULAR_EXPRESSION "SKIP: no python3 with matplotlib")

# Accuracy guard of the plant's integrator settings against a tight reference (docs/MODEL.md §7).
amtcal_add_gtest(test_sil_solver_accuracy LABEL sil SOURCES sil/test_sil_solver_accuracy.cpp LIBS amtcal::calib)

# SIGINT/SIGTERM during tune, optimize and campaign (the executable as a child process).
amtcal_add_gtest(test_job_interrupt LABEL sil SOURCES test_job_interrupt.cpp LIBS amtcal::calib)
target_compile_definitions(test_job_interrupt PRIVATE AMTCAL_CALIB_EXE="$<TARGET_FILE:amtcal-calib>"
                           AMTCAL_CAMPAIGN_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/data/campaign/tiny.toml")
add_dependencies(test_job_interrupt amtcal-calib)

# MDF4 traces against asammdf (docs/TRACE_FORMAT.md "MDF4 measurements"): amtcal-sil's MDF4 in
# asammdf, asammdf's MDF4 (plain and transposed-deflate DZ) in evaluate, CSV -> MDF4 -> CSV.
amtcal_add_python_test(mdf4_matches_asammdf LABEL calib SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mdf4_asammdf.py
  ARGS --amtcal-sil $<TARGET_FILE:amtcal-sil> --amtcal-calib $<TARGET_FILE:amtcal-calib>
       --docs ${PROJECT_SOURCE_DIR}/docs/TRACE_FORMAT.md)
