# One benchmark executable, build/bin/amtcal-bench (Google Benchmark).
add_executable(amtcal-bench bench_tcu_step.cpp bench_plant.cpp)
target_link_libraries(amtcal-bench PRIVATE amtcal::tcu amtcal::plant benchmark::benchmark_main)
amtcal_host_flags(amtcal-bench)
