# One benchmark executable, build/bin/amtcal-bench (Google Benchmark).
add_executable(amtcal-bench bench_tcu_step.cpp)
target_sources(amtcal-bench PRIVATE bench_actuator_step.cpp)
target_link_libraries(amtcal-bench PRIVATE amtcal::tcu benchmark::benchmark_main)
amtcal_host_flags(amtcal-bench)

# GA overhead per generation (bench_ga.cpp).
target_sources(amtcal-bench PRIVATE bench_ga.cpp)
target_link_libraries(amtcal-bench PRIVATE amtcal::calib)

# The GA behaviour figures of docs/GA.md (success rates, open settings, reused evaluations).
add_executable(amtcal-ga-study ga_study.cpp)
target_link_libraries(amtcal-ga-study PRIVATE amtcal::calib)
amtcal_host_flags(amtcal-ga-study)
# Solution quality of the multi-objective algorithms on the benchmark problems (not a timing benchmark).
add_executable(amtcal-moo-quality moo_quality.cpp)
target_link_libraries(amtcal-moo-quality PRIVATE amtcal::calib CLI11::CLI11)
amtcal_host_flags(amtcal-moo-quality)
target_sources(amtcal-bench PRIVATE bench_shift_management.cpp)
