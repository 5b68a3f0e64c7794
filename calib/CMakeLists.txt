# Calibration: SiL coupling, shift-quality evaluation, optimizers, campaigns.
# Depends on opt + tcu + plant + NLopt; the executables add the CLI/config/format libraries.

# The optimizers (GA, NSGA-II, SPEA2, NNIA, MLIA, metrics, test problems): generic, they know a
# Problem and nothing of the SiL bench; calib's problems/ lift them onto it.
add_library(amtcal_opt STATIC
  src/opt/batch_evaluator.cpp
  src/opt/benchmark_problems.cpp
  src/opt/binary_coding.cpp
  src/opt/chebyshev.cpp
  src/opt/coverage_metric.cpp
  src/opt/crowding_distance.cpp
  src/opt/front_distance_metrics.cpp
  src/opt/front_picks.cpp
  src/opt/ga.cpp
  src/opt/ga_operators.cpp
  src/opt/ga_settings.cpp
  src/opt/gp_hm_mutation.cpp
  src/opt/hypervolume.cpp
  src/opt/immune_selection.cpp
  src/opt/lamarckian_learning.cpp
  src/opt/mlia.cpp
  src/opt/moo_algorithms.cpp
  src/opt/moo_comparison.cpp
  src/opt/moo_evaluation_cache.cpp
  src/opt/moo_run.cpp
  src/opt/nlopt_local_search.cpp
  src/opt/nnia.cpp
  src/opt/nondominated_sort.cpp
  src/opt/nsga2.cpp
  src/opt/one_point_crossover.cpp
  src/opt/pareto_archive.cpp
  src/opt/polynomial_mutation.cpp
  src/opt/proportional_cloning.cpp
  src/opt/sbx_crossover.cpp
  src/opt/sbx_offspring.cpp
  src/opt/spea2.cpp
)
add_library(amtcal::opt ALIAS amtcal_opt)
target_include_directories(amtcal_opt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(amtcal_opt PUBLIC NLopt::nlopt_cxx Threads::Threads)
amtcal_host_flags(amtcal_opt)

# Dependency rule: opt includes only the standard library, NLopt and its own headers
# (amtcal/calib/opt/), never amtcal/tcu/, amtcal/plant/ or another calib header. It does not link
# tcu or plant, so their headers do not compile; calib's own headers share the include directory,
# so this configure-time scan is what keeps them out.
file(GLOB_RECURSE _opt_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/opt/*
     ${CMAKE_CURRENT_SOURCE_DIR}/include/amtcal/calib/opt/*)
foreach(_f IN LISTS _opt_sources)
  file(STRINGS ${_f} _amtcal_includes REGEX "#[ \t]*include[ \t]*[<\"]amtcal/")
  foreach(_line IN LISTS _amtcal_includes)
    if(NOT _line MATCHES "[<\"]amtcal/calib/opt/")
      message(FATAL_ERROR "opt rule violated in ${_f}: ${_line} (the optimizers include only amtcal/calib/opt/ "
                          "headers, see docs/ARCHITECTURE.md)")
    endif()
  endforeach()
endforeach()

# ASAM MDF4 blocks, reader and writer: standard library and zlib only, so the fuzz target
# (tests/fuzz) builds the same sources without the rest of calib.
add_library(amtcal_mdf4 STATIC src/formats/mdf4_blocks.cpp src/formats/mdf4_reader.cpp src/formats/mdf4_writer.cpp)
add_library(amtcal::mdf4 ALIAS amtcal_mdf4)
target_include_directories(amtcal_mdf4 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(amtcal_mdf4 PRIVATE ZLIB::ZLIB)
amtcal_host_flags(amtcal_mdf4)

add_library(amtcal_calib STATIC
  src/formats/actuator_calibration_csv.cpp
  src/formats/atomic_file.cpp
  src/formats/input_file.cpp
  src/jobs/campaign_config.cpp
  src/jobs/campaign_distribution.cpp
  src/jobs/campaign_job.cpp
  src/jobs/campaign_outputs.cpp
  src/jobs/campaign_point.cpp
  src/jobs/compare_job.cpp
  src/jobs/optimize_job.cpp
  src/jobs/shift_job_config.cpp
  src/jobs/tune_job.cpp
  src/formats/map_csv.cpp
  src/formats/config.cpp
  src/problems/controller_tuning.cpp
  src/problems/shift_problem.cpp
  src/quality/criteria_report.cpp
  src/formats/csv_text.cpp
  src/quality/output_speed_acceleration.cpp
  src/formats/parse_number.cpp
  src/quality/shift_quality.cpp
  src/quality/shuffle.cpp
  src/sil/sil_coupling.cpp
  src/sil/sil_trace_recorder.cpp
  src/sil/co_simulation.cpp
  src/sil/ring_locks.cpp
  src/sil/sync_shift.cpp
  src/sil/scenario.cpp
  src/quality/time_derivative.cpp
  src/sil/tracking_comparison.cpp
  src/sil/can_bus_synthesizer.cpp
  src/sil/vehicle_shift.cpp
  src/sil/vehicle_scenario.cpp
  src/formats/trace_csv.cpp
  src/formats/trace_mdf4.cpp
)
add_library(amtcal::calib ALIAS amtcal_calib)
target_include_directories(amtcal_calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(amtcal_calib PUBLIC amtcal::mdf4 amtcal::opt amtcal::tcu amtcal::plant NLopt::nlopt_cxx Threads::Threads
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
amtcal_host_flags(amtcal_calib)
target_compile_definitions(amtcal_calib PRIVATE AMTCAL_CALIB_VERSION="${PROJECT_VERSION}")

# Campaigns over MPI ranks (Open MPI from Debian): a separate library, so only what runs
# distributed links MPI.
add_library(amtcal_calib_mpi STATIC src/jobs/campaign_mpi.cpp)
add_library(amtcal::calib_mpi ALIAS amtcal_calib_mpi)
target_link_libraries(amtcal_calib_mpi PUBLIC amtcal::calib MPI::MPI_CXX)
amtcal_host_flags(amtcal_calib_mpi)

# The command line every executable shares (exit codes, option validators; README "Exit codes"):
# calib's, bus's and bench's executables link it, no library does.
add_library(amtcal_cli STATIC src/cli/command_line.cpp)
add_library(amtcal::cli ALIAS amtcal_cli)
target_link_libraries(amtcal_cli PUBLIC amtcal::calib CLI11::CLI11 PRIVATE fmt::fmt)
amtcal_host_flags(amtcal_cli)

add_executable(amtcal-calib app/amtcal_calib_main.cpp app/command_evaluate.cpp app/command_convert.cpp app/command_compare.cpp
               app/command_optimize.cpp app/command_campaign.cpp app/command_tune.cpp app/stop_signals.cpp)
target_link_libraries(amtcal-calib PRIVATE amtcal::cli amtcal::calib_mpi fmt::fmt)
target_compile_definitions(amtcal-calib PRIVATE AMTCAL_VERSION="${PROJECT_VERSION}")
amtcal_host_flags(amtcal-calib)

# amtcal-sil: one SiL shift, scenario files, controller comparison (docs/SCENARIOS.md). Its
# --lcm-url publishes through amtcal::bus_lcm (bus/, added after calib; docs/BUSES.md).
add_executable(amtcal-sil app/amtcal_sil_main.cpp)
target_link_libraries(amtcal-sil PRIVATE amtcal::cli amtcal::bus_lcm amtcal::bus_can fmt::fmt)
amtcal_host_flags(amtcal-sil)
