// amtcal_codec_frames: packs frames of both DBCs (tcu/can/amtcal_tcu.dbc,
// bus/amtcal_bench_io.dbc) through the real codec and prints one JSON object per frame:
//   {"bus": "tcu", "stream": "...", "message": "TCU_Status", "id": 512, "data": "hex",
//    "values": {"Signal": physical, ...}}
// `values` are the physical values handed to the packer. test_dbc_codec_cantools.py decodes
// `data` with cantools against the DBC and checks every value within one LSB, the E2E CRC
// with an independent implementation and the alive counters (each stream starts at 0).
// Streams: "table" = every signal of every message by the codec's tables (can_encode_signal +
// e2e_p01_protect, what the simulated ECUs and the bus synthesizer do); "tcu_tx" = the TCU's
// own can_pack_tcu_status / can_pack_tcu_diag; "bench_io" = BenchIoSender.
#include <fmt/core.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "amtcal/bus/bench_io_codec.hpp"
#include "amtcal/bus/bench_io_messages.hpp"
#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/can_tx.hpp"
#include "amtcal/tcu/dem.hpp"
#include "amtcal/tcu/fault_reaction.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/tcu.hpp"

namespace {

using namespace amtcal;
using Values = std::vector<std::pair<std::string, double>>;

void print_frame(const char* bus, const char* stream, const char* message, const tcu::CanFrame& f,
                 const Values& values) {
  std::string hex;
  for (uint32_t i = 0; i < f.dlc; ++i) hex += fmt::format("{:02X}", f.data[i]);
  std::string v;
  for (const auto& [name, value] : values) v += fmt::format("{}\"{}\": {:.9g}", v.empty() ? "" : ", ", name, value);
  fmt::print(
      "{{\"bus\": \"{}\", \"stream\": \"{}\", \"message\": \"{}\", \"id\": {}, \"data\": \"{}\", "
      "\"values\": {{{}}}}}\n",
      bus, stream, message, f.id, hex, v);
}

/// Every signal but the E2E header of each message at chosen points of its range, packed by
/// the table and protected; enumerations (factor 1, at most 32 values) swept over every value.
void table_frames(const char* bus, const tcu::CanMessageDef* messages, uint32_t message_count,
                  const tcu::CanSignalDef* signals) {
  for (uint32_t m = 0; m < message_count; ++m) {
    const tcu::CanMessageDef& def = messages[m];
    tcu::E2eP01SenderState e2e{};
    tcu::e2e_p01_sender_init(e2e);
    // Fractions of the range: 0 = minimum, 1 = maximum; 0.37 lies off the raw grid.
    std::vector<std::vector<double>> cases;
    const uint32_t n = def.signal_count;
    for (double fraction : {0.0, 1.0, 0.37, 0.5, 0.999}) {
      std::vector<double> c;
      for (uint32_t k = 2; k < n; ++k) {
        const tcu::CanSignalDef& s = signals[def.first_signal + k];
        c.push_back(double(s.minimum) + fraction * (double(s.maximum) - double(s.minimum)));
      }
      cases.push_back(c);
    }
    {  // zero, and half the minimum (negative for signed signals)
      std::vector<double> zero, half_min;
      for (uint32_t k = 2; k < n; ++k) {
        const tcu::CanSignalDef& s = signals[def.first_signal + k];
        zero.push_back(s.minimum > 0.0F ? s.minimum : (s.maximum < 0.0F ? s.maximum : 0.0));
        half_min.push_back(0.5 * double(s.minimum));
      }
      cases.push_back(zero);
      cases.push_back(half_min);
    }
    for (uint32_t k = 2; k < n; ++k) {  // enumerations: every value, the other signals at zero
      const tcu::CanSignalDef& s = signals[def.first_signal + k];
      if (s.factor != 1.0F || s.offset != 0.0F || s.minimum != 0.0F || s.maximum > 31.0F || s.length_bits < 2U)
        continue;
      for (int v = 0; v <= int(s.maximum); ++v) {
        std::vector<double> c(n - 2U, 0.0);
        c[k - 2U] = v;
        cases.push_back(c);
      }
    }
    for (const std::vector<double>& c : cases) {
      tcu::CanFrame f{def.can_id, def.dlc, {0U, 0U, 0U, 0U, 0U, 0U, 0U, 0U}};
      Values values;
      for (uint32_t k = 2; k < n; ++k) {
        const tcu::CanSignalDef& s = signals[def.first_signal + k];
        const auto physical = static_cast<float>(c[k - 2U]);
        tcu::can_encode_signal(f.data, f.dlc, s, physical);
        values.emplace_back(s.name, physical);
      }
      tcu::e2e_p01_protect(def.e2e, e2e, f.data);
      print_frame(bus, "table", def.name, f, values);
    }
  }
}

tcu::CanTxSignals tx_signals(tcu::Gear current, tcu::Gear target, tcu::ShiftState state, float torque_Nm,
                             bool intervention) {
  return tcu::CanTxSignals{current, target, static_cast<uint8_t>(state), torque_Nm, intervention, 0U, 0U, false,
                           0U,      0U};
}

void tcu_tx_frames() {
  using tcu::Gear;
  using tcu::ShiftState;
  const float no_limit_Nm = tcu::default_calibration().gear_shift.max_torque_Nm;
  std::vector<tcu::CanTxSignals> status = {
      tx_signals(Gear::Neutral, Gear::Neutral, ShiftState::Idle, 0.0F, false),  // the first frame after init
      tx_signals(Gear::First, Gear::Second, ShiftState::TorqueDown, 0.0F, true),
      tx_signals(Gear::Second, Gear::Second, ShiftState::TorqueUp, 123.4F, true),
      tx_signals(Gear::Fifth, Gear::Fourth, ShiftState::Synchronize, -37.5F,
                 true),  // the signal is signed; tcu_step itself never requests below 0
      tx_signals(Gear::Reverse, Gear::Reverse, ShiftState::Failsafe, no_limit_Nm, false),  // "no limit"
  };
  for (uint32_t s = 0; s < tcu::kShiftStateCount; ++s) {
    status.push_back(tx_signals(Gear::Third, Gear::Third, static_cast<ShiftState>(s), 250.0F, false));
  }
  tcu::E2eP01SenderState e2e{};
  tcu::e2e_p01_sender_init(e2e);
  for (const tcu::CanTxSignals& t : status) {
    tcu::CanFrame f{};
    tcu::can_pack_tcu_status(t, e2e, f);
    print_frame("tcu", "tcu_tx", "TCU_Status", f,
                {{"CurrentGear", double(static_cast<uint8_t>(t.current_gear))},
                 {"TargetGear", double(static_cast<uint8_t>(t.target_gear))},
                 {"ShiftState", t.shift_state},
                 {"TorqueRequest", t.torque_request_Nm},
                 {"TorqueInterventionActive", t.torque_intervention_active ? 1.0 : 0.0}});
  }
  // TCU_Diag: no DTC, then every DTC of the default table with typical status bytes.
  const tcu::DemParams dem = tcu::default_dem_params();
  std::vector<tcu::CanTxSignals> diag = {
      tcu::CanTxSignals{Gear::Neutral, Gear::Neutral, 0U, 0.0F, false, 0U, 0U, false, 0U, 0U}};
  const uint8_t statuses[] = {0xAFU, 0x2EU, 0x28U, 0xFFU};
  for (uint32_t i = 0; i < tcu::kDemEventCount; ++i) {
    const auto reaction = static_cast<uint8_t>(i % (static_cast<uint32_t>(tcu::FaultReaction::ClutchOpenNeutral) + 1U));
    diag.push_back(tcu::CanTxSignals{Gear::Neutral, Gear::Neutral, 0U, 0.0F, false, static_cast<uint8_t>(i + 1U),
                                     reaction, (i % 2U) == 0U, dem.event[i].dtc, statuses[i % 4U]});
  }
  tcu::e2e_p01_sender_init(e2e);
  for (const tcu::CanTxSignals& t : diag) {
    tcu::CanFrame f{};
    tcu::can_pack_tcu_diag(t, e2e, f);
    print_frame("tcu", "tcu_tx", "TCU_Diag", f,
                {{"ActiveDtcCount", t.active_dtc_count},
                 {"FaultReaction", t.fault_reaction},
                 {"WarningLamp", t.warning_lamp ? 1.0 : 0.0},
                 {"LatestConfirmedDtc", t.latest_confirmed_dtc},
                 {"LatestConfirmedDtcStatus", t.latest_confirmed_dtc_status}});
  }
}

void bench_io_frames() {
  bus::BenchIoSender sender;
  const std::vector<tcu::SensorInputs> sensors = {
      {20.0F, 12.5F, 0.0F, 800.0F, 795.25F, 0.0F, 150.0F, 1.2345F, 0.0F, 0.8F, 13.5F, 0.0F},
      {10.0005F, 5.0F, -0.0004F, -1234.5F, -40.125F, -7999.75F, 299.995F, -6.9999F, 7.0F, -15.9995F, 28.001F, -9.81F},
      {40.0F, 40.0F, 30.0F, 8000.0F, 8000.0F, 8000.0F, 300.0F, 16.0F, 16.0F, 16.0F, 30.0F, 30.0F},
      {0.0F, 0.0F, -10.0F, -8000.0F, -8000.0F, -8000.0F, 0.0F, -16.0F, -16.0F, -16.0F, 0.0F, -30.0F},
  };
  for (const tcu::SensorInputs& s : sensors) {
    const auto frames = sender.sensor_frames(s);
    print_frame("bench_io", "bench_io", "BIO_Positions", frames[0],
                {{"GearPosition", s.gear_position_mm},
                 {"GatePosition", s.gate_position_mm},
                 {"ClutchPosition", s.clutch_position_mm}});
    print_frame("bench_io", "bench_io", "BIO_Speeds", frames[1],
                {{"EngineSpeed", s.engine_speed_rpm},
                 {"InputShaftSpeed", s.input_shaft_speed_rpm},
                 {"OutputShaftSpeed", s.output_shaft_speed_rpm}});
    print_frame("bench_io", "bench_io", "BIO_Supply", frames[2],
                {{"AccumulatorPressure", s.accumulator_pressure_bar},
                 {"BatteryVoltage", s.battery_voltage_V},
                 {"LongitudinalAccel", s.longitudinal_accel_m_s2}});
    print_frame("bench_io", "bench_io", "BIO_Currents", frames[3],
                {{"Pcv1Current", s.pcv1_current_A},
                 {"Pcv2Current", s.pcv2_current_A},
                 {"ClutchValveCurrent", s.clutch_valve_current_A}});
  }
  const std::array<std::array<float, 4>, 4> duties_torque = {{{0.0F, 0.0F, 0.0F, 0.0F},
                                                              {0.25F, -0.5F, 0.9999F, 123.45F},
                                                              {1.0F, 1.0F, 1.0F, 300.0F},
                                                              {-1.0F, -1.0F, -1.0F, -300.0F}}};
  for (uint32_t i = 0; i < duties_torque.size(); ++i) {
    tcu::TcuOutputs out = tcu::safe_outputs();
    out.pcv1_duty = duties_torque[i][0];
    out.pcv2_duty = duties_torque[i][1];
    out.clutch_valve_duty = duties_torque[i][2];
    out.engine_torque_request_Nm = duties_torque[i][3];
    out.sv1_on = (i % 2U) == 1U;
    out.sv2_on = i >= 2U;
    out.torque_intervention_active = i != 0U;
    const auto frames = sender.actuator_frames(out);
    print_frame("bench_io", "bench_io", "BIO_Valves", frames[0],
                {{"Sv1On", out.sv1_on ? 1.0 : 0.0},
                 {"Sv2On", out.sv2_on ? 1.0 : 0.0},
                 {"Pcv1Duty", out.pcv1_duty},
                 {"Pcv2Duty", out.pcv2_duty},
                 {"ClutchValveDuty", out.clutch_valve_duty}});
    print_frame("bench_io", "bench_io", "BIO_Engine", frames[1],
                {{"TorqueInterventionActive", out.torque_intervention_active ? 1.0 : 0.0},
                 {"EngineTorqueRequest", out.engine_torque_request_Nm}});
  }
}

}  // namespace

int main() {
  table_frames("tcu", tcu::kCanMessages, tcu::kCanMessageCount, tcu::kCanSignals);
  table_frames("bench_io", bus::kBenchIoMessages, bus::kBenchIoMessageCount, bus::kBenchIoSignals);
  tcu_tx_frames();
  bench_io_frames();
  return 0;
}
