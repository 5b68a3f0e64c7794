// libFuzzer target for every byte-level input of the TCU: CAN frames through reception
// (E2E profile 1 check, unpacking, range checks, timeouts) into the whole shift-management
// step, the signal codec with arbitrary signal layouts, and the gear-shift state machine
// under arbitrary feedback sequences.
//
// Input layout, consumed front to back until it runs out:
//   byte 0: flags (bit 0: repair each frame's E2E CRC so the payload reaches the decoder)
//   per step: 1 byte frame count (0..7), per frame 1 byte id selector, 1 byte DLC (raw,
//   may exceed 8), 8 data bytes; then 4 bytes of sensor data (floats, may be NaN/inf).
// Invariants checked (a violation traps, which libFuzzer reports as a crash): decoded CAN
// values stay inside their DBC ranges, the target gear and reaction are defined values,
// transmitted frames carry a valid E2E header.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "amtcal/tcu/can_signal_codec.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/shift_management.hpp"

using namespace amtcal::tcu;

namespace {

struct Reader {
  const uint8_t* data;
  size_t size;
  size_t pos = 0;
  bool take(uint8_t& b) {
    if (pos >= size) {
      return false;
    }
    b = data[pos++];
    return true;
  }
};

void check(bool ok) {
  if (!ok) {
    __builtin_trap();
  }
}

bool in_range(float v, CanSignal s) { return v >= can_signal(s).minimum && v <= can_signal(s).maximum; }

void check_can_inputs(const CanInputs& c) {
  check(in_range(c.engine_speed_rpm, CanSignal::EngineSpeed) || c.engine_speed_rpm == 0.0F);
  check(in_range(c.engine_torque_Nm, CanSignal::EngineTorque));
  check(in_range(c.accelerator_pedal_pct, CanSignal::AcceleratorPedal));
  check(in_range(c.wheel_speed_front_left_rpm, CanSignal::WheelSpeedFL));
  check(in_range(c.wheel_speed_rear_right_rpm, CanSignal::WheelSpeedRR));
}

void fuzz_codec(const uint8_t* data, size_t size) {
  if (size < 4U + kCanMaxDlc) {
    return;
  }
  const CanSignalDef s{"fuzz",
                       data[0],
                       data[1],
                       (data[2] & 1U) ? CanByteOrder::Motorola : CanByteOrder::Intel,
                       (data[2] & 2U) != 0U,
                       0.5F,
                       -3.0F,
                       -1.0e6F,
                       1.0e6F};
  const uint32_t dlc = data[3] % 16U;
  uint8_t frame[kCanMaxDlc];
  std::memcpy(frame, data + 4, kCanMaxDlc);
  const uint32_t raw = can_get_raw(frame, dlc, s);
  if (can_signal_fits(s, dlc)) {
    uint8_t copy[kCanMaxDlc];
    std::memcpy(copy, frame, kCanMaxDlc);
    can_set_raw(copy, dlc, s, raw);
    check(std::memcmp(copy, frame, kCanMaxDlc) == 0);  // get/set are inverse
    if (s.length_bits < 32U) {
      check(raw < (1U << s.length_bits));
    }
  } else {
    check(raw == 0U);
  }
  const CanDecodedValue v = can_decode_signal(frame, dlc, s);
  check(v.value >= s.minimum && v.value <= s.maximum);
}

/// The gear-shift state machine under arbitrary feedback and targets: one byte per step
/// (bits 0-6 feedback, bit 7 shift permitted), the next byte the target gear.
void fuzz_state_machine(const uint8_t* data, size_t size) {
  static const GearShiftParams params = default_gear_shift_params();
  GearShiftState sm{};
  gear_shift_init(sm, Gear::Second);
  for (size_t i = 0U; (i + 1U) < size && i < 4096U; i += 2U) {
    const uint8_t b = data[i];
    const ShiftFeedback fb{(b & 1U) != 0U,  (b & 2U) != 0U,  (b & 4U) != 0U, (b & 8U) != 0U,
                           (b & 16U) != 0U, (b & 32U) != 0U, (b & 64U) != 0U};
    const Gear target = static_cast<Gear>(data[i + 1U] % 7U);
    // Repeat each input a few ms so timeouts and ramps are reached too.
    for (uint32_t k = 0U; k < 1U + (data[i + 1U] >> 3U); ++k) {
      const GearShiftOutput out = gear_shift_step(
          sm, params, GearShiftInputs{target, (b & 128U) != 0U, fb, static_cast<float>(b & 63U) * 100.0F});
      check(static_cast<uint32_t>(out.state) < kShiftStateCount);
      check(static_cast<uint8_t>(out.engaged_gear) <= static_cast<uint8_t>(Gear::Reverse));
      // The sleeve only starts into a gear with the clutch commanded open.
      check(!out.command.sleeve_trajectory_start || out.command.clutch_target_mm >= params.clutch_open_mm);
      check(out.command.engine_torque_request_Nm >= params.intervention_torque_Nm &&
            out.command.engine_torque_request_Nm <= params.max_torque_Nm);
      check(out.shift_active == (out.state != ShiftState::Idle && out.state != ShiftState::Failsafe));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz_codec(data, size);
  fuzz_state_machine(data, size);
  Reader r{data, size};
  uint8_t flags = 0U;
  if (!r.take(flags)) {
    return 0;
  }
  static const ShiftManagementParams params = default_shift_management_params();
  ShiftManagementState state{};
  shift_management_init(state);
  ShiftManagementInputs in{};
  in.sensors = SensorInputs{20.0F, 15.0F, 0.0F, 1500.0F, 1500.0F, 700.0F, 40.0F, 0.0F, 0.0F, 0.0F, 13.5F, 0.0F};
  in.hardwired_driver = DriverInputs{SelectorLever::Drive, DrivingMode::Middle, false, false};
  in.engaged_gear = Gear::Second;
  ShiftManagementOutputs out{};
  static const uint32_t kIds[8] = {0x100U, 0x110U, 0x120U, 0x130U, 0x200U, 0x210U, 0x7FFU, 0x000U};
  for (uint32_t step = 0U; step < 64U; ++step) {
    uint8_t count = 0U;
    if (!r.take(count)) {
      break;
    }
    CanFrame frames[8];
    uint32_t n = 0U;
    for (uint32_t f = 0U; f < (count % 8U); ++f) {
      uint8_t sel = 0U;
      uint8_t dlc = 0U;
      if (!r.take(sel) || !r.take(dlc)) {
        break;
      }
      CanFrame& fr = frames[n];
      fr.id = kIds[sel % 8U];
      fr.dlc = dlc;
      for (uint32_t b = 0U; b < kCanMaxDlc; ++b) {
        uint8_t x = 0U;
        fr.data[b] = r.take(x) ? x : 0U;
      }
      if ((flags & 1U) != 0U && (sel % 8U) < kCanRxMessageCount) {
        const CanMessageDef& def = kCanMessages[sel % 8U];
        fr.dlc = ((dlc & 0x80U) != 0U) ? dlc : def.dlc;
        fr.data[kE2eP01CounterByte] = static_cast<uint8_t>((fr.data[kE2eP01CounterByte] & 0xF0U) | (dlc % 15U));
        fr.data[kE2eP01CrcByte] = e2e_p01_crc(def.e2e.data_id, fr.data, def.dlc);
      }
      ++n;
    }
    uint8_t sensor_bytes[4] = {0U, 0U, 0U, 0U};
    for (uint8_t& b : sensor_bytes) {
      static_cast<void>(r.take(b));
    }
    float value = 0.0F;
    std::memcpy(&value, sensor_bytes, sizeof(value));
    switch (step % 4U) {
      case 0U:
        in.sensors.output_shaft_speed_rpm = value;
        break;
      case 1U:
        in.sensors.gear_position_mm = value;
        break;
      case 2U:
        in.sensors.accumulator_pressure_bar = value;
        break;
      default:
        in.sensors.pcv1_current_A = value;
        break;
    }
    in.rx_frames = frames;
    in.rx_frame_count = n;
    shift_management_step(state, params, in, out);
    check_can_inputs(out.can);
    check(static_cast<uint8_t>(out.strategy.target_gear) <= static_cast<uint8_t>(Gear::Reverse));
    check(static_cast<uint8_t>(out.reaction.effective) <= static_cast<uint8_t>(FaultReaction::ClutchOpenNeutral));
    check(out.tx_frame_count <= kCanTxMessageCount);
    for (uint32_t t = 0U; t < out.tx_frame_count; ++t) {
      const CanFrame& f = out.tx_frames[t];
      const CanMessageDef& def =
          (f.id == 0x200U) ? can_message(CanMessage::TcuStatus) : can_message(CanMessage::TcuDiag);
      check(f.dlc == def.dlc);
      check(f.data[kE2eP01CrcByte] == e2e_p01_crc(def.e2e.data_id, f.data, f.dlc));
      check((f.data[kE2eP01CounterByte] & 0x0FU) < kE2eP01CounterModulo);
    }
  }
  return 0;
}
