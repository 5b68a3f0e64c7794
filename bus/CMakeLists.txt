# The bus library (docs/BUSES.md): CAN channels, the TCU and plant nodes, LCM telemetry; app/ holds
# their executables. Host code for Linux, never part of the tcu firmware. bus depends on tcu, and its
# plant node and telemetry on plant and calib; the library amtcal::calib never links bus (only
# calib's executable amtcal-sil does, for --lcm-url).

# LCM telemetry types (lcm/*.lcm), generated at build time into the build tree.
set(AMTCAL_LCM_TYPES plant_state tcu_state shift_event shift_quality)
set(AMTCAL_LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/lcm_gen)
set(AMTCAL_LCM_HEADERS "")
foreach(type IN LISTS AMTCAL_LCM_TYPES)
  set(header ${AMTCAL_LCM_GEN_DIR}/amtcal_lcm/${type}.hpp)
  add_custom_command(OUTPUT ${header}
    COMMAND ${LCM_GEN_EXECUTABLE} -x --cpp-hpath ${AMTCAL_LCM_GEN_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/lcm/${type}.lcm
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lcm/${type}.lcm
    COMMENT "lcm-gen ${type}.lcm"
    VERBATIM)
  list(APPEND AMTCAL_LCM_HEADERS ${header})
endforeach()
add_custom_target(amtcal_lcm_generate DEPENDS ${AMTCAL_LCM_HEADERS})
add_library(amtcal_lcm_types INTERFACE)
add_dependencies(amtcal_lcm_types amtcal_lcm_generate)
# SYSTEM: the generated code is LCM's, not held to amtcal's warning set.
target_include_directories(amtcal_lcm_types SYSTEM INTERFACE ${AMTCAL_LCM_GEN_DIR})
target_link_libraries(amtcal_lcm_types INTERFACE PkgConfig::LCM)
# LCM 1.3.1's C++ binding (lcm-cpp-impl.hpp) calls a subscription through a pointer of the
# wrong dynamic type, which UBSan's vptr check aborts on in the debug preset: not our code,
# so that one check is off wherever the LCM headers are compiled.
target_compile_options(amtcal_lcm_types INTERFACE -fno-sanitize=vptr)

add_library(amtcal_bus_lcm STATIC src/telemetry_messages.cpp src/lcm_publisher.cpp src/lcm_log_trace.cpp
  src/shift_telemetry.cpp src/node_telemetry.cpp)
add_library(amtcal::bus_lcm ALIAS amtcal_bus_lcm)
add_dependencies(amtcal_bus_lcm amtcal_lcm_generate)
target_include_directories(amtcal_bus_lcm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(amtcal_bus_lcm PUBLIC amtcal_lcm_types amtcal::calib amtcal::plant amtcal::tcu)
amtcal_host_flags(amtcal_bus_lcm)

add_executable(amtcal-lcm2csv app/amtcal_lcm2csv_main.cpp)
target_link_libraries(amtcal-lcm2csv PRIVATE amtcal::bus_lcm amtcal::cli fmt::fmt)
amtcal_host_flags(amtcal-lcm2csv)

# CAN channels: a raw SocketCAN socket, a SOCK_SEQPACKET socketpair and an in-memory pair.
add_library(amtcal_bus_can STATIC
  src/can_status.cpp
  src/can_wire_frame.cpp
  src/fd_can_io.cpp
  src/socketcan_channel.cpp
  src/seqpacket_can_channel.cpp
  src/memory_can_channel.cpp
  src/tcu_frame_receiver.cpp
  src/bench_io_codec.cpp
  src/can_log.cpp)
add_library(amtcal::bus_can ALIAS amtcal_bus_can)
target_include_directories(amtcal_bus_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(amtcal_bus_can PUBLIC amtcal::tcu fmt::fmt)
amtcal_host_flags(amtcal_bus_can)

# The TCU as a CAN node at 1 ms (CLOCK_MONOTONIC, absolute deadlines).
add_library(amtcal_bus_node STATIC
  src/period_stats.cpp
  src/periodic_timer.cpp
  src/tcu_node.cpp
  src/remote_ecu_simulator.cpp)
add_library(amtcal::bus_node ALIAS amtcal_bus_node)
target_link_libraries(amtcal_bus_node PUBLIC amtcal::bus_can)
amtcal_host_flags(amtcal_bus_node)

add_executable(amtcal-tcu-node app/amtcal_tcu_node_main.cpp)
find_package(Threads REQUIRED)
target_link_libraries(amtcal-tcu-node PRIVATE amtcal::bus_node amtcal::bus_lcm amtcal::cli fmt::fmt Threads::Threads)
amtcal_host_flags(amtcal-tcu-node)

# The plant as a CAN node: bench-I/O sensor frames out, actuator frames in (amtcal_bench_io.dbc).
add_library(amtcal_bus_plant_node STATIC src/plant_node.cpp)
add_library(amtcal::bus_plant_node ALIAS amtcal_bus_plant_node)
target_link_libraries(amtcal_bus_plant_node PUBLIC amtcal::bus_can amtcal::calib amtcal::plant)
amtcal_host_flags(amtcal_bus_plant_node)

add_executable(amtcal-plant-node app/amtcal_plant_node_main.cpp)
target_link_libraries(amtcal-plant-node PRIVATE amtcal::bus_plant_node amtcal::bus_node amtcal::bus_lcm amtcal::cli fmt::fmt Threads::Threads)
amtcal_host_flags(amtcal-plant-node)
