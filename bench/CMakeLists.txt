# One benchmark executable, build/bin/amtcal-bench (Google Benchmark): TCU step, actuator
# control, shift management, plant, GA overhead, SiL shift evaluation.
add_executable(amtcal-bench
  bench_main.cpp
  bench_tcu_step.cpp
  bench_actuator_step.cpp
  bench_shift_management.cpp
  bench_plant.cpp
  bench_ga.cpp
  bench_sil.cpp
)
target_link_libraries(amtcal-bench PRIVATE amtcal::cli amtcal::tcu amtcal::plant benchmark::benchmark)
amtcal_host_flags(amtcal-bench)
target_include_directories(amtcal-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# The GA behaviour figures of docs/GA.md (success rates, open settings, reused evaluations).
add_executable(amtcal-ga-study ga_study.cpp)
target_link_libraries(amtcal-ga-study PRIVATE amtcal::cli)
amtcal_host_flags(amtcal-ga-study)

# Solution quality of the multi-objective algorithms: `amtcal-calib compare` with the
# configs/compare_*.toml job files (docs/MOO.md).

# Where the SiL shift's plant time goes, per trajectory phase (docs/MODEL.md §7).
add_executable(amtcal-sil-solver-profile sil_solver_profile.cpp)
target_link_libraries(amtcal-sil-solver-profile PRIVATE amtcal::cli amtcal::tcu amtcal::plant fmt::fmt)
amtcal_host_flags(amtcal-sil-solver-profile)
