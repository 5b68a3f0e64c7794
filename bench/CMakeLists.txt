# One benchmark executable, build/bin/amtcal-bench (Google Benchmark).
add_executable(amtcal-bench bench_tcu_step.cpp)
target_link_libraries(amtcal-bench PRIVATE amtcal::tcu benchmark::benchmark_main)
amtcal_host_flags(amtcal-bench)
target_sources(amtcal-bench PRIVATE bench_shift_management.cpp)
