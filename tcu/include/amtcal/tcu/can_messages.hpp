// The messages and signals of the TCU's bus, transcribed from tcu/can/amtcal_tcu.dbc — the
// single source of truth. tests/tcu/test_can_dbc_tables.cpp parses the .dbc and checks
// every message (id, DLC, cycle time, timeout, E2E data ID) and every signal (start bit,
// length, byte order, sign, factor, offset, minimum, maximum) of these tables against it,
// in both directions; change the DBC first, then these tables.
#ifndef AMTCAL_TCU_CAN_MESSAGES_HPP
#define AMTCAL_TCU_CAN_MESSAGES_HPP

#include <cstdint>

#include "amtcal/tcu/can_frame.hpp"
#include "amtcal/tcu/can_signal_codec.hpp"
#include "amtcal/tcu/e2e_profile1.hpp"

namespace amtcal {
namespace tcu {

enum class CanMessage : uint8_t {
  EmsEngine = 0U,  ///< 0x100, received
  EmsPedal = 1U,   ///< 0x110, received
  EscWheels = 2U,  ///< 0x120, received
  ScuDriver = 3U,  ///< 0x130, received
  TcuStatus = 4U,  ///< 0x200, sent
  TcuDiag = 5U,    ///< 0x210, sent
};
constexpr uint32_t kCanMessageCount = 6U;
constexpr uint32_t kCanRxMessageCount = 4U;  ///< the received messages come first

/// Signal indices into kCanSignals, in DBC order. Every message starts with its E2E CRC
/// (bits 0..7) and alive counter (bits 8..11).
enum class CanSignal : uint8_t {
  EmsEngineCrc = 0U,
  EmsEngineAliveCounter,
  EngineSpeed,
  EngineTorque,
  EmsPedalCrc,
  EmsPedalAliveCounter,
  AcceleratorPedal,
  EscWheelsCrc,
  EscWheelsAliveCounter,
  BrakePressed,
  WheelSpeedFL,
  WheelSpeedFR,
  WheelSpeedRL,
  WheelSpeedRR,
  ScuDriverCrc,
  ScuDriverAliveCounter,
  SelectorLever,
  DrivingMode,
  TipUp,
  TipDown,
  TcuStatusCrc,
  TcuStatusAliveCounter,
  CurrentGear,
  TargetGear,
  ShiftState,
  TorqueRequest,
  TorqueInterventionActive,
  TcuDiagCrc,
  TcuDiagAliveCounter,
  ActiveDtcCount,
  FaultReaction,
  WarningLamp,
  LatestConfirmedDtc,
  LatestConfirmedDtcStatus,
};
constexpr uint32_t kCanSignalCount = 34U;

struct CanMessageDef {
  const char* name;
  uint32_t can_id;         ///< 11-bit identifier
  uint16_t cycle_time_ms;  ///< GenMsgCycleTime
  uint16_t rx_timeout_ms;  ///< RxTimeoutMs (0 for messages the TCU sends)
  E2eP01Config e2e;        ///< E2E_DataID, DLC, E2E_MaxDeltaCounterInit
  uint8_t dlc;             ///< bytes
  bool sent_by_tcu;
  uint8_t first_signal;  ///< index into kCanSignals
  uint8_t signal_count;
};

constexpr CanByteOrder kIntel = CanByteOrder::Intel;
constexpr CanByteOrder kMotorola = CanByteOrder::Motorola;

// clang-format off
inline constexpr CanSignalDef kCanSignals[kCanSignalCount] = {
    // name                       start len order     signed factor offset   min      max
    {"EMS_Engine_CRC",              0U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,  255.0F},
    {"EMS_Engine_AliveCounter",     8U,  4U, kIntel,    false, 1.0F,  0.0F,    0.0F,   14.0F},
    {"EngineSpeed",                23U, 16U, kMotorola, false, 0.25F, 0.0F,    0.0F, 8000.0F},
    {"EngineTorque",               39U, 16U, kMotorola, true,  0.1F,  0.0F, -500.0F,  500.0F},
    {"EMS_Pedal_CRC",               0U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,  255.0F},
    {"EMS_Pedal_AliveCounter",      8U,  4U, kIntel,    false, 1.0F,  0.0F,    0.0F,   14.0F},
    {"AcceleratorPedal",           16U,  8U, kIntel,    false, 0.4F,  0.0F,    0.0F,  100.0F},
    {"ESC_Wheels_CRC",              0U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,  255.0F},
    {"ESC_Wheels_AliveCounter",     8U,  4U, kIntel,    false, 1.0F,  0.0F,    0.0F,   14.0F},
    {"BrakePressed",               12U,  1U, kIntel,    false, 1.0F,  0.0F,    0.0F,    1.0F},
    {"WheelSpeedFL",               16U, 12U, kIntel,    false, 0.5F,  0.0F,    0.0F, 2000.0F},
    {"WheelSpeedFR",               28U, 12U, kIntel,    false, 0.5F,  0.0F,    0.0F, 2000.0F},
    {"WheelSpeedRL",               40U, 12U, kIntel,    false, 0.5F,  0.0F,    0.0F, 2000.0F},
    {"WheelSpeedRR",               52U, 12U, kIntel,    false, 0.5F,  0.0F,    0.0F, 2000.0F},
    {"SCU_Driver_CRC",              0U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,  255.0F},
    {"SCU_Driver_AliveCounter",     8U,  4U, kIntel,    false, 1.0F,  0.0F,    0.0F,   14.0F},
    {"SelectorLever",              12U,  3U, kIntel,    false, 1.0F,  0.0F,    0.0F,    4.0F},
    {"DrivingMode",                16U,  2U, kIntel,    false, 1.0F,  0.0F,    0.0F,    2.0F},
    {"TipUp",                      18U,  1U, kIntel,    false, 1.0F,  0.0F,    0.0F,    1.0F},
    {"TipDown",                    19U,  1U, kIntel,    false, 1.0F,  0.0F,    0.0F,    1.0F},
    {"TCU_Status_CRC",              0U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,  255.0F},
    {"TCU_Status_AliveCounter",     8U,  4U, kIntel,    false, 1.0F,  0.0F,    0.0F,   14.0F},
    {"CurrentGear",                12U,  4U, kIntel,    false, 1.0F,  0.0F,    0.0F,    6.0F},
    {"TargetGear",                 16U,  4U, kIntel,    false, 1.0F,  0.0F,    0.0F,    6.0F},
    {"ShiftState",                 24U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,    8.0F},
    {"TorqueRequest",              32U, 16U, kIntel,    true,  0.1F,  0.0F, -500.0F,  500.0F},
    {"TorqueInterventionActive",   48U,  1U, kIntel,    false, 1.0F,  0.0F,    0.0F,    1.0F},
    {"TCU_Diag_CRC",                0U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,  255.0F},
    {"TCU_Diag_AliveCounter",       8U,  4U, kIntel,    false, 1.0F,  0.0F,    0.0F,   14.0F},
    {"ActiveDtcCount",             16U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,   21.0F},
    {"FaultReaction",              24U,  3U, kIntel,    false, 1.0F,  0.0F,    0.0F,    5.0F},
    {"WarningLamp",                27U,  1U, kIntel,    false, 1.0F,  0.0F,    0.0F,    1.0F},
    {"LatestConfirmedDtc",         32U, 24U, kIntel,    false, 1.0F,  0.0F,    0.0F, 16777215.0F},
    {"LatestConfirmedDtcStatus",   56U,  8U, kIntel,    false, 1.0F,  0.0F,    0.0F,  255.0F},
};

inline constexpr CanMessageDef kCanMessages[kCanMessageCount] = {
    // name          id    cycle timeout {data id, dlc, max delta} dlc sent  first nsig
    {"EMS_Engine", 0x100U, 10U, 50U, {0x1100U, 8U, 2U}, 8U, false, 0U, 4U},
    {"EMS_Pedal",  0x110U, 10U, 50U, {0x1110U, 4U, 2U}, 4U, false, 4U, 3U},
    {"ESC_Wheels", 0x120U, 20U, 100U, {0x1120U, 8U, 2U}, 8U, false, 7U, 7U},
    {"SCU_Driver", 0x130U, 20U, 100U, {0x1130U, 4U, 2U}, 4U, false, 14U, 6U},
    {"TCU_Status", 0x200U, 10U, 0U, {0x2200U, 8U, 2U}, 8U, true, 20U, 7U},
    {"TCU_Diag",   0x210U, 100U, 0U, {0x2210U, 8U, 2U}, 8U, true, 27U, 7U},
};
// clang-format on

constexpr const CanSignalDef& can_signal(CanSignal s) { return kCanSignals[static_cast<uint32_t>(s)]; }
constexpr const CanMessageDef& can_message(CanMessage m) { return kCanMessages[static_cast<uint32_t>(m)]; }

/// An all-zero frame with the message's identifier and DLC.
constexpr CanFrame can_frame_for(CanMessage message) {
  return CanFrame{can_message(message).can_id, can_message(message).dlc, {0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U}};
}

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_CAN_MESSAGES_HPP
