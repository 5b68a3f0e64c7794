# Bridges and utilities (SocketCAN, LCM telemetry, plots, table generation) join here.

# amtcal-sil: one SiL shift, scenario files, controller comparison (docs/SCENARIOS.md).
add_executable(amtcal-sil amtcal_sil_main.cpp)
target_link_libraries(amtcal-sil PRIVATE amtcal::calib CLI11::CLI11 fmt::fmt)
amtcal_host_flags(amtcal-sil)
