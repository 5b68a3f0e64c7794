# The bus library (bus/, docs/BUSES.md): LCM telemetry, the CAN channels and nodes. Label: bus.
amtcal_add_gtest(test_lcm_telemetry LABEL bus
  SOURCES test_lcm_telemetry.cpp
  LIBS amtcal::bus_lcm)
target_include_directories(test_lcm_telemetry PRIVATE ${PROJECT_SOURCE_DIR}/tests/calib)
target_compile_definitions(test_lcm_telemetry PRIVATE AMTCAL_LCM2CSV_EXE="$<TARGET_FILE:amtcal-lcm2csv>")
add_dependencies(test_lcm_telemetry amtcal-lcm2csv)

amtcal_add_gtest(test_can_channels LABEL bus
  SOURCES test_can_channels.cpp
  LIBS amtcal::bus_can)

# The real SocketCAN path: skips with the reason where the kernel has no CAN or no vcan.
amtcal_add_gtest(test_socketcan_vcan LABEL bus
  SOURCES test_socketcan_vcan.cpp
  LIBS amtcal::bus_can amtcal::calib)
target_compile_definitions(test_socketcan_vcan PRIVATE AMTCAL_TCU_NODE_EXE="$<TARGET_FILE:amtcal-tcu-node>"
  AMTCAL_PLANT_NODE_EXE="$<TARGET_FILE:amtcal-plant-node>")
add_dependencies(test_socketcan_vcan amtcal-tcu-node amtcal-plant-node)

# Two processes over tcpq:// with LCM's Java hub; skips without java or lcm.jar.
amtcal_add_gtest(test_lcm_tcpq LABEL bus
  SOURCES test_lcm_tcpq.cpp
  LIBS amtcal::bus_lcm)

amtcal_add_gtest(test_tcu_node LABEL bus
  SOURCES test_tcu_node.cpp
  LIBS amtcal::bus_node)

# The node executable runs its loop over a socketpair bus and prints its report.
add_test(NAME amtcal_tcu_node_short_run COMMAND amtcal-tcu-node --channel socketpair --duration-s 0.2)
set_tests_properties(amtcal_tcu_node_short_run PROPERTIES LABELS bus
  PASS_REGULAR_EXPRESSION "200 steps of 1 ms.*deadline misses: [0-9]+.*period error.*p99.9.*TCU_Status")
add_test(NAME amtcal_tcu_node_reports_missing_interface COMMAND amtcal-tcu-node --channel socketcan --interface amtcalnone0 --duration-s 0.01)
# Exit code 2 with the reason: no kernel CAN here, or no such interface where CAN exists.
set_tests_properties(amtcal_tcu_node_reports_missing_interface PROPERTIES LABELS bus
  PASS_REGULAR_EXPRESSION "this kernel has no CAN support|no such CAN interface")

amtcal_add_gtest(test_tcu_node_lcm LABEL bus
  SOURCES test_tcu_node_lcm.cpp
  LIBS amtcal::bus_lcm)
target_compile_definitions(test_tcu_node_lcm PRIVATE AMTCAL_TCU_NODE_EXE="$<TARGET_FILE:amtcal-tcu-node>")
add_dependencies(test_tcu_node_lcm amtcal-tcu-node)

# The plant node and the TCU node in lock-step over socketpair / memory channels: the 1->2
# vehicle shift as the in-process run does it, bad frames counted.
amtcal_add_gtest(test_plant_tcu_pair LABEL bus
  SOURCES test_plant_tcu_pair.cpp
  LIBS amtcal::bus_plant_node amtcal::bus_node amtcal::bus_lcm)

amtcal_add_gtest(test_bench_io_dbc LABEL bus
  SOURCES test_bench_io_dbc.cpp
  LIBS amtcal::bus_can amtcal::plant)
target_compile_definitions(test_bench_io_dbc PRIVATE AMTCAL_BENCH_IO_DBC_FILE="${PROJECT_SOURCE_DIR}/bus/amtcal_bench_io.dbc")

amtcal_add_gtest(test_bench_io_nodes LABEL bus
  SOURCES test_bench_io_nodes.cpp
  LIBS amtcal::bus_plant_node amtcal::bus_node)

# The plant node executable in real time with a TCU node thread over a socketpair: it starts
# when the TCU answers, no frame is corrupted, and the launch runs (TCU_Status back to Idle).
# Not asserted: sequence errors and timeouts, which a stall of this shared machine can cause.
add_test(NAME amtcal_plant_node_short_run COMMAND amtcal-plant-node --channel socketpair --duration-s 2.5)
set_tests_properties(amtcal_plant_node_short_run PROPERTIES LABELS bus
  PASS_REGULAR_EXPRESSION "plant advanced 2500 ms.* 0 wrong DLC, 0 CRC errors, .*TCU_Status shift states: 0 [0-9 ]+ 0\n")
add_test(NAME amtcal_plant_node_reports_missing_interface COMMAND amtcal-plant-node --channel socketcan --interface amtcalnone0 --duration-s 0.01)
set_tests_properties(amtcal_plant_node_reports_missing_interface PROPERTIES LABELS bus
  PASS_REGULAR_EXPRESSION "this kernel has no CAN support|no such CAN interface")

# LCM telemetry of the node pair (memq://, file://) and of amtcal-sil (file://); never multicast.
amtcal_add_gtest(test_pair_lcm LABEL bus
  SOURCES test_pair_lcm.cpp
  LIBS amtcal::bus_plant_node amtcal::bus_node amtcal::bus_lcm)
target_compile_definitions(test_pair_lcm PRIVATE AMTCAL_SIL_EXE="$<TARGET_FILE:amtcal-sil>")
add_dependencies(test_pair_lcm amtcal-sil)

# Both DBCs in cantools (strict) and canmatrix, and the C++ codec's frames decoded by cantools
# (every signal within one LSB), their E2E CRCs by autosar-e2e and their alive counters.
add_executable(amtcal_codec_frames codec_frames_main.cpp)
target_link_libraries(amtcal_codec_frames PRIVATE amtcal::bus_can fmt::fmt)
amtcal_host_flags(amtcal_codec_frames)
set_target_properties(amtcal_codec_frames PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
amtcal_add_python_test(dbc_codec_cantools LABEL bus SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_dbc_codec_cantools.py
  ARGS $<TARGET_FILE:amtcal_codec_frames> ${PROJECT_SOURCE_DIR}/tcu/can/amtcal_tcu.dbc
       ${PROJECT_SOURCE_DIR}/bus/amtcal_bench_io.dbc)

# TCU_Diag: the DTC value table against the DTC texts, the latest confirmed DTC from the TCU
# node to the plant node.
amtcal_add_gtest(test_tcu_diag LABEL bus
  SOURCES test_tcu_diag.cpp
  LIBS amtcal::bus_plant_node amtcal::bus_node)
target_compile_definitions(test_tcu_diag PRIVATE AMTCAL_DBC_FILE="${PROJECT_SOURCE_DIR}/tcu/can/amtcal_tcu.dbc")

# --can-log of both nodes: the logs of a short two-node run read by python-can and cantools,
# every frame decoded against the DBCs and E2E-checked by autosar-e2e.
amtcal_add_python_test(can_log_two_node_run LABEL bus SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_node_can_logs.py
  ARGS $<TARGET_FILE:amtcal-plant-node> $<TARGET_FILE:amtcal-tcu-node> ${PROJECT_SOURCE_DIR}/tcu/can/amtcal_tcu.dbc
       ${PROJECT_SOURCE_DIR}/bus/amtcal_bench_io.dbc)

amtcal_add_gtest(test_can_log LABEL bus
  SOURCES test_can_log.cpp
  LIBS amtcal::bus_can)
amtcal_add_python_test(sil_can_log LABEL bus SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/test_sil_can_log.py
  ARGS $<TARGET_FILE:amtcal-sil> ${PROJECT_SOURCE_DIR}/tcu/can/amtcal_tcu.dbc
       ${PROJECT_SOURCE_DIR}/bus/amtcal_bench_io.dbc ${PROJECT_SOURCE_DIR}/scenarios/sync_upshift_1_2.toml)
