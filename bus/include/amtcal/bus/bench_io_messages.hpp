// The bench-I/O bus between the plant node and the TCU node, transcribed from
// bus/amtcal_bench_io.dbc — the single source of truth (tests/bus/test_bench_io_dbc.cpp
// parses it and checks these tables both ways). On a car the TCU's sensors and power stages
// are ECU-local analog and PWM pins; on a HiL rig a CAN I/O box delivers them, and that is what
// these frames are: sensor frames plant -> TCU, actuator frames TCU -> plant, every 1 ms, E2E
// profile 1 like the TCU bus. Same table types as the TCU's own DBC (tcu/can_messages.hpp) so
// the TCU's codec (can_signal_codec) packs them.
#ifndef AMTCAL_BUS_BENCH_IO_MESSAGES_HPP
#define AMTCAL_BUS_BENCH_IO_MESSAGES_HPP

#include <cstdint>

#include "amtcal/tcu/can_messages.hpp"

namespace amtcal::bus {

enum class BenchIoMessage : uint8_t {
  Positions = 0U,  ///< 0x300, plant -> TCU
  Speeds = 1U,     ///< 0x301, plant -> TCU
  Supply = 2U,     ///< 0x302, plant -> TCU
  Currents = 3U,   ///< 0x303, plant -> TCU
  Valves = 4U,     ///< 0x310, TCU -> plant
  Engine = 5U,     ///< 0x311, TCU -> plant
};
constexpr uint32_t kBenchIoMessageCount = 6U;
constexpr uint32_t kBenchIoSensorMessageCount = 4U;  ///< the sensor frames come first

/// Signal indices into kBenchIoSignals, in DBC order.
enum class BenchIoSignal : uint8_t {
  PositionsCrc = 0U,
  PositionsAliveCounter,
  GearPosition,
  GatePosition,
  ClutchPosition,
  SpeedsCrc,
  SpeedsAliveCounter,
  EngineSpeed,
  InputShaftSpeed,
  OutputShaftSpeed,
  SupplyCrc,
  SupplyAliveCounter,
  AccumulatorPressure,
  BatteryVoltage,
  LongitudinalAccel,
  CurrentsCrc,
  CurrentsAliveCounter,
  Pcv1Current,
  Pcv2Current,
  ClutchValveCurrent,
  ValvesCrc,
  ValvesAliveCounter,
  Sv1On,
  Sv2On,
  Pcv1Duty,
  Pcv2Duty,
  ClutchValveDuty,
  EngineCrc,
  EngineAliveCounter,
  TorqueInterventionActive,
  EngineTorqueRequest,
};
constexpr uint32_t kBenchIoSignalCount = 31U;

// clang-format off
inline constexpr tcu::CanSignalDef kBenchIoSignals[kBenchIoSignalCount] = {
    // name                          start len order        signed factor   offset  min      max
    {"BIO_Positions_CRC",              0U,  8U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,  255.0F},
    {"BIO_Positions_AliveCounter",     8U,  4U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,   14.0F},
    {"GearPosition",                  16U, 16U, tcu::kIntel, false, 0.001F,  0.0F,    0.0F,   40.0F},
    {"GatePosition",                  32U, 16U, tcu::kIntel, false, 0.001F,  0.0F,    0.0F,   40.0F},
    {"ClutchPosition",                48U, 16U, tcu::kIntel, true,  0.001F,  0.0F,  -10.0F,   30.0F},
    {"BIO_Speeds_CRC",                 0U,  8U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,  255.0F},
    {"BIO_Speeds_AliveCounter",        8U,  4U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,   14.0F},
    {"EngineSpeed",                   16U, 16U, tcu::kIntel, true,  0.25F,   0.0F, -8000.0F, 8000.0F},
    {"InputShaftSpeed",               32U, 16U, tcu::kIntel, true,  0.25F,   0.0F, -8000.0F, 8000.0F},
    {"OutputShaftSpeed",              48U, 16U, tcu::kIntel, true,  0.25F,   0.0F, -8000.0F, 8000.0F},
    {"BIO_Supply_CRC",                 0U,  8U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,  255.0F},
    {"BIO_Supply_AliveCounter",        8U,  4U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,   14.0F},
    {"AccumulatorPressure",           16U, 16U, tcu::kIntel, false, 0.005F,  0.0F,    0.0F,  300.0F},
    {"BatteryVoltage",                32U, 16U, tcu::kIntel, false, 0.001F,  0.0F,    0.0F,   30.0F},
    {"LongitudinalAccel",             48U, 16U, tcu::kIntel, true,  0.001F,  0.0F,  -30.0F,   30.0F},
    {"BIO_Currents_CRC",               0U,  8U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,  255.0F},
    {"BIO_Currents_AliveCounter",      8U,  4U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,   14.0F},
    {"Pcv1Current",                   16U, 16U, tcu::kIntel, true,  0.0005F, 0.0F,  -16.0F,   16.0F},
    {"Pcv2Current",                   32U, 16U, tcu::kIntel, true,  0.0005F, 0.0F,  -16.0F,   16.0F},
    {"ClutchValveCurrent",            48U, 16U, tcu::kIntel, true,  0.0005F, 0.0F,  -16.0F,   16.0F},
    {"BIO_Valves_CRC",                 0U,  8U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,  255.0F},
    {"BIO_Valves_AliveCounter",        8U,  4U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,   14.0F},
    {"Sv1On",                         12U,  1U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,    1.0F},
    {"Sv2On",                         13U,  1U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,    1.0F},
    {"Pcv1Duty",                      16U, 16U, tcu::kIntel, true,  0.0001F, 0.0F,   -1.0F,    1.0F},
    {"Pcv2Duty",                      32U, 16U, tcu::kIntel, true,  0.0001F, 0.0F,   -1.0F,    1.0F},
    {"ClutchValveDuty",               48U, 16U, tcu::kIntel, true,  0.0001F, 0.0F,   -1.0F,    1.0F},
    {"BIO_Engine_CRC",                 0U,  8U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,  255.0F},
    {"BIO_Engine_AliveCounter",        8U,  4U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,   14.0F},
    {"TorqueInterventionActive",      12U,  1U, tcu::kIntel, false, 1.0F,    0.0F,    0.0F,    1.0F},
    {"EngineTorqueRequest",           16U, 16U, tcu::kIntel, true,  0.01F,   0.0F, -300.0F,  300.0F},
};

inline constexpr tcu::CanMessageDef kBenchIoMessages[kBenchIoMessageCount] = {
    // name             id    cycle timeout {data id, dlc, max delta} dlc sent  first nsig
    {"BIO_Positions", 0x300U, 1U, 5U, {0x3300U, 8U, 2U}, 8U, false, 0U, 5U},
    {"BIO_Speeds",    0x301U, 1U, 5U, {0x3301U, 8U, 2U}, 8U, false, 5U, 5U},
    {"BIO_Supply",    0x302U, 1U, 5U, {0x3302U, 8U, 2U}, 8U, false, 10U, 5U},
    {"BIO_Currents",  0x303U, 1U, 5U, {0x3303U, 8U, 2U}, 8U, false, 15U, 5U},
    {"BIO_Valves",    0x310U, 1U, 5U, {0x3310U, 8U, 2U}, 8U, true, 20U, 7U},
    {"BIO_Engine",    0x311U, 1U, 5U, {0x3311U, 4U, 2U}, 4U, true, 27U, 4U},
};
// clang-format on

constexpr const tcu::CanSignalDef& bench_io_signal(BenchIoSignal s) {
  return kBenchIoSignals[static_cast<uint32_t>(s)];
}
constexpr const tcu::CanMessageDef& bench_io_message(BenchIoMessage m) {
  return kBenchIoMessages[static_cast<uint32_t>(m)];
}

/// The bench-I/O message with this identifier, or kBenchIoMessageCount.
constexpr uint32_t bench_io_index(uint32_t can_id) {
  for (uint32_t i = 0U; i < kBenchIoMessageCount; ++i) {
    if (kBenchIoMessages[i].can_id == can_id) return i;
  }
  return kBenchIoMessageCount;
}

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_BENCH_IO_MESSAGES_HPP
