#include "amtcal/calib/sil/vehicle_scenario.hpp"

#include "amtcal/calib/sil/ring_locks.hpp"
#include "amtcal/calib/sil/setting_ranges.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "amtcal/tcu/diagnostic_events.hpp"

namespace amtcal::calib {
namespace {

// In DemEvent order (tcu/include/amtcal/tcu/diagnostic_events.hpp).
constexpr std::array<const char*, tcu::kDemEventCount> kDemEventNames{
    "GearPositionRange",      "GearPositionRate",        "GatePositionRange", "GatePositionRate",
    "ClutchPositionRange",    "ClutchPositionRate",      "SpeedPlausibility", "AccumulatorPressureLow",
    "Pcv1OpenCircuit",        "Pcv1ShortCircuit",        "Pcv2OpenCircuit",   "Pcv2ShortCircuit",
    "ClutchValveOpenCircuit", "ClutchValveShortCircuit", "ShiftTimeout",      "CanTimeoutEms",
    "CanTimeoutEsc",          "CanTimeoutScu",           "CanE2eError",       "StepOverrun",
    "SensorSignalInvalid"};

const std::vector<std::string> kChannels{"gear_position",        "gate_position",     "clutch_position",
                                         "engine_speed",         "input_shaft_speed", "output_shaft_speed",
                                         "accumulator_pressure", "pcv1_current",      "pcv2_current",
                                         "clutch_valve_current", "battery_voltage",   "longitudinal_accel"};

tcu::DrivingMode mode_from(const std::string& m) {
  if (m == "comfort") return tcu::DrivingMode::Comfort;
  if (m == "sport") return tcu::DrivingMode::Sport;
  return tcu::DrivingMode::Middle;
}

VehicleFault read_fault(ConfigTable& t) {
  VehicleFault f;
  const std::string kind =
      t.string("kind", {"sensor-stuck", "sensor-offset", "sensor-noise", "sensor-dropout", "valve-open-circuit",
                        "pressure-loss", "blocked-synchronizer", "can-message-lost"});
  f.start_ms = static_cast<int>(t.integer_or("start_ms", 0, 0, 600000));
  if (kind.rfind("sensor-", 0) == 0) {
    f.kind = VehicleFault::Kind::Sensor;
    using K = plant::SensorFault::Kind;
    f.sensor.kind = kind == "sensor-stuck"    ? K::Stuck
                    : kind == "sensor-offset" ? K::Offset
                    : kind == "sensor-noise"  ? K::Noise
                                              : K::Dropout;
    const std::string ch = t.string("channel", kChannels);
    f.sensor.channel = static_cast<plant::SensorChannel>(
        std::distance(kChannels.begin(), std::find(kChannels.begin(), kChannels.end(), ch)));
    f.sensor.start_time_s = 1e-3 * f.start_ms;
    if (f.sensor.kind == K::Offset || f.sensor.kind == K::Noise) {
      f.sensor.value = t.number("value", Range{-1e6, 1e6});
    }
  } else if (kind == "valve-open-circuit") {
    f.kind = VehicleFault::Kind::ValveOpenCircuit;
    const std::string v = t.string("valve", {"pcv1", "pcv2", "clutch"});
    f.valve = v == "pcv1" ? 0 : v == "pcv2" ? 1 : 2;
  } else if (kind == "pressure-loss") {
    f.kind = VehicleFault::Kind::PressureLoss;
    // A leak to tank, laminar: cm^3/s per bar of supply pressure (the pump gives 13.3 cm^3/s).
    f.leak_m3_s_Pa = 1e-6 / 1e5 * t.number("leak_cm3_s_bar", Range{0.0, 100.0});
  } else if (kind == "blocked-synchronizer") {
    f.kind = VehicleFault::Kind::BlockedSynchronizer;
  } else {
    f.kind = VehicleFault::Kind::CanMessageLost;
    const std::string m = t.string("message", {"EMS_Engine", "EMS_Pedal", "ESC_Wheels", "SCU_Driver"});
    f.can_message = m == "EMS_Engine" ? 0 : m == "EMS_Pedal" ? 1 : m == "ESC_Wheels" ? 2 : 3;
  }
  t.finish();
  return f;
}

}  // namespace

std::optional<std::uint8_t> dem_event_from_name(const std::string& name) {
  for (std::size_t i = 0; i < kDemEventNames.size(); ++i) {
    if (name == kDemEventNames[i]) return static_cast<std::uint8_t>(i);
  }
  return std::nullopt;
}

const char* dem_event_name(std::uint8_t id) { return id < kDemEventNames.size() ? kDemEventNames[id] : "?"; }

VehicleScenario read_vehicle_scenario(ConfigTable& root) {
  VehicleScenario vs;
  ConfigTable v = root.table("vehicle");
  VehicleShiftSetup base;
  const std::string start = v.string_or("start", "driving", {"driving", "standstill"});
  base.launch_from_standstill = start == "standstill";
  base.start_engine_speed_rpm = v.number_or("engine_speed_rpm", 2500.0, Range{800.0, 6000.0});
  base.accelerator_pedal_pct = v.number_or("accelerator_pedal_pct", 30.0, Range{0.0, 100.0});
  if (v.has("pedal_after_launch_pct")) {
    if (!base.launch_from_standstill) v.fail("pedal_after_launch_pct", "only for start = \"standstill\"");
    base.pedal_after_launch_pct = v.number("pedal_after_launch_pct", Range{0.0, 100.0});
  }
  // Grade in percent (rise per 100 m run), positive uphill.
  base.road_grade_rad = std::atan(0.01 * v.number_or("road_grade_pct", 0.0, Range{-30.0, 30.0}));
  base.mode = mode_from(v.string_or("mode", "middle", {"comfort", "middle", "sport"}));
  const std::string lever = v.string_or("lever", base.launch_from_standstill ? "D" : "M", {"D", "M"});
  base.lever = lever == "M" ? tcu::SelectorLever::Manual : tcu::SelectorLever::Drive;
  base.tip_at_ms = lever == "M" ? static_cast<int>(v.integer_or("tip_at_ms", 100, 0, 600000)) : -1;
  base.max_ms = static_cast<int>(v.integer_or("max_ms", 3000, 1, 600000));
  base.after_shift_ms = static_cast<int>(v.integer_or("after_shift_ms", 100, 0, 10000));
  base.battery_voltage_V = v.number_or("battery_voltage_V", 13.5, kBatteryVoltageRange_V);
  base.noise = v.boolean_or("noise", false);
  base.seed = static_cast<std::uint64_t>(v.integer_or("seed", 1, 0, static_cast<std::int64_t>(kMaxNoiseSeed)));
  const std::vector<std::string> shifts =
      v.strings("shifts", {"1-2", "2-3", "3-4", "4-5", "5-4", "4-3", "3-2", "2-1"}, 1, 8);
  if (base.launch_from_standstill && (shifts.size() != 1 || shifts.front() != "1-2")) {
    v.fail("shifts", "a launch from standstill drives on to the 1-2 upshift: shifts = [\"1-2\"]");
  }
  v.finish();
  if (auto fault = root.optional_table("fault")) base.faults.push_back(read_fault(*fault));
  if (auto e = root.optional_table("expect")) {
    VehicleExpectation& x = vs.expect;
    x.completes = e->boolean_or("completes", x.completes);
    if (e->has("dtcs")) {
      std::vector<std::string> names(kDemEventNames.begin(), kDemEventNames.end());
      x.dtcs = e->strings("dtcs", names, 0, names.size());
    }
    x.no_other_dtcs = e->boolean_or("no_other_dtcs", x.no_other_dtcs);
    if (e->has("fault_reaction_level"))
      x.fault_reaction_level = static_cast<int>(e->integer("fault_reaction_level", 0, 5));
    if (e->has("warning_lamp")) x.warning_lamp = e->boolean("warning_lamp");
    if (e->has("final_gear")) x.final_gear = static_cast<int>(e->integer("final_gear", 0, 5));
    x.ring_locks = static_cast<int>(e->integer_or("ring_locks", x.ring_locks, 1, 4));
    e->finish();
  }
  // A fault's reaction takes time: simulate the whole window.
  if (!base.faults.empty()) base.stop_after_shift = false;
  for (const std::string& name : shifts) {
    VehicleShiftSetup s = base;
    s.start_gear = name[0] - '0';
    s.target_gear = name[2] - '0';
    vs.shift_names.push_back(name);
    vs.runs.push_back(s);
  }
  return vs;
}

std::string vehicle_run_summary(const VehicleShiftResult& r) {
  char buf[256];
  std::string out;
  if (r.trigger_s) {
    std::snprintf(buf, sizeof buf, "trigger %.3f s at n1 %.0f 1/min (engine %.1f N.m); ", *r.trigger_s,
                  r.n1_at_trigger_rpm, r.engine_torque_at_trigger_Nm);
    out += buf;
  } else {
    out += "no shift triggered; ";
  }
  if (const auto dt = trigger_to_engine_sync_s(r)) {
    std::snprintf(buf, sizeof buf, "engine synchronized after %.3f s at n1 %.0f 1/min; ", *dt, r.n1_at_engine_sync_rpm);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "%s; gear %d (TCU %d); min accumulator %.1f bar; reaction level %d; lamp %s; DTCs:",
                r.synchronized_s ? "completed" : "not completed", r.final_engaged_gear, r.final_tcu_gear,
                r.min_accumulator_pressure_bar, r.max_fault_reaction_level, r.warning_lamp ? "on" : "off");
  out += buf;
  if (r.dtc_events.empty()) out += " none";
  for (std::uint8_t e : r.dtc_events) out += std::string(" ") + dem_event_name(e);
  if (r.shuffle && r.shuffle->window_ms > 0.0) {
    std::snprintf(buf, sizeof buf, "\n  shuffle over %.0f ms after lock-up: seat %.2f m/s^2 peak to peak",
                  r.shuffle->window_ms, r.shuffle->peak_to_peak_m_s2);
    out += buf;
    if (r.shuffle->mode_hz) {
      std::snprintf(buf, sizeof buf, ", %.2f Hz", *r.shuffle->mode_hz);
      out += buf;
    }
    if (r.shuffle->decay_ms) {
      std::snprintf(buf, sizeof buf, ", decay time %.0f ms", *r.shuffle->decay_ms);
      out += buf;
    }
  }
  return out;
}

std::vector<std::string> check_vehicle_run(const VehicleExpectation& x, const VehicleShiftResult& r) {
  std::vector<std::string> why;
  char buf[160];
  if (r.error) why.push_back("plant failed: " + r.error->describe());
  if (x.completes && !r.synchronized_s)
    why.push_back("the shift did not complete (target engaged, clutch closed, n_e = n1)");
  if (!x.completes && r.synchronized_s)
    why.push_back("the shift completed (target engaged, clutch closed, n_e = n1), expected it not to");
  if (x.completes && x.dtcs.empty() && !r.can_always_valid) why.push_back("a CAN message was invalid");
  const int locks = ring_locks_in_engagement(r.sync_stages);
  if (x.completes && r.synchronized_s && locks != x.ring_locks) {
    std::snprintf(buf, sizeof buf, "the sleeve locked on the ring %d times, expected %d", locks, x.ring_locks);
    why.emplace_back(buf);
  }
  for (const std::string& name : x.dtcs) {
    const std::uint8_t id = *dem_event_from_name(name);
    if (std::find(r.dtc_events.begin(), r.dtc_events.end(), id) == r.dtc_events.end()) {
      why.push_back("DTC " + name + " not set");
    }
  }
  if (x.no_other_dtcs) {
    for (std::uint8_t id : r.dtc_events) {
      if (std::find(x.dtcs.begin(), x.dtcs.end(), dem_event_name(id)) == x.dtcs.end()) {
        why.push_back(std::string("unexpected DTC ") + dem_event_name(id));
      }
    }
  }
  if (x.fault_reaction_level && r.max_fault_reaction_level != *x.fault_reaction_level) {
    std::snprintf(buf, sizeof buf, "fault reaction level %d, expected %d", r.max_fault_reaction_level,
                  *x.fault_reaction_level);
    why.emplace_back(buf);
  }
  if (x.warning_lamp && r.warning_lamp != *x.warning_lamp) {
    why.push_back(r.warning_lamp ? "warning lamp requested, expected off" : "no warning lamp, expected on");
  }
  if (x.final_gear && (r.final_engaged_gear != *x.final_gear || r.final_tcu_gear != *x.final_gear)) {
    std::snprintf(buf, sizeof buf, "final gear %d (TCU %d), expected %d", r.final_engaged_gear, r.final_tcu_gear,
                  *x.final_gear);
    why.emplace_back(buf);
  }
  return why;
}

}  // namespace amtcal::calib
