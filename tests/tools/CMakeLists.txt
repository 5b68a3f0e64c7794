# Buses (tools/, docs/BUSES.md): LCM telemetry and the CAN channels. Label: tools.
amtcal_add_gtest(test_lcm_telemetry LABEL tools
  SOURCES test_lcm_telemetry.cpp
  LIBS amtcal::bus_lcm)
target_include_directories(test_lcm_telemetry PRIVATE ${PROJECT_SOURCE_DIR}/tests/calib)
target_compile_definitions(test_lcm_telemetry PRIVATE AMTCAL_LCM2CSV_EXE="$<TARGET_FILE:amtcal-lcm2csv>")
add_dependencies(test_lcm_telemetry amtcal-lcm2csv)

amtcal_add_gtest(test_can_channels LABEL tools
  SOURCES test_can_channels.cpp
  LIBS amtcal::bus_can)

# The real SocketCAN path: skips with the reason where the kernel has no CAN or no vcan.
amtcal_add_gtest(test_socketcan_vcan LABEL tools
  SOURCES test_socketcan_vcan.cpp
  LIBS amtcal::bus_can)

# Two processes over tcpq:// with LCM's Java hub; skips without java or lcm.jar.
amtcal_add_gtest(test_lcm_tcpq LABEL tools
  SOURCES test_lcm_tcpq.cpp
  LIBS amtcal::bus_lcm)
