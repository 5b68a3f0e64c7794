#include "amtcal/bus/plant_node.hpp"

#include "amtcal/calib/sil/sil_coupling.hpp"
#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/can_signal_codec.hpp"

namespace amtcal::bus {
namespace {

/// Frames drained per cycle: two actuator frames and the TCU's status frames, with room for
/// a backlog (the rest is counted as overflow by receive_tcu_frames).
constexpr uint32_t kPlantRxCapacity = 32U;

plant::OperatingPoint start_point(const calib::VehicleShiftSetup& s) {
  return s.launch_from_standstill ? plant::OperatingPoint::neutral_idle_standstill()
                                  : plant::OperatingPoint::first_gear_driving(s.start_engine_speed_rpm);
}

/// Counts the frame and checks its E2E protection; false (and counted as rejected) when its
/// data may not be used.
bool accept_tcu_frame(tcu::CanMessage m, const tcu::CanFrame& f, tcu::E2eP01ReceiverState& e2e, uint64_t& frames,
                      uint64_t& rejected) {
  ++frames;
  if (tcu::e2e_p01_data_usable(tcu::e2e_p01_check(tcu::can_message(m).e2e, e2e, true, f.data, f.dlc))) return true;
  ++rejected;
  return false;
}

}  // namespace

PlantNode::PlantNode(const plant::PlantParams& params, const calib::VehicleShiftSetup& setup)
    : setup_(setup),
      driver_pedal_(setup.accelerator_pedal_pct, setup.pedal_after_launch_pct, tcu::default_calibration().launch),
      plant_(params, start_point(setup)),
      sensors_(setup.seed, setup.noise ? plant::SensorNoiseParams{} : plant::SensorNoiseParams::noiseless()) {
  tcu::e2e_p01_receiver_init(tcu_status_e2e_);
  tcu::e2e_p01_receiver_init(tcu_diag_e2e_);
}

void PlantNode::take_tcu_diag(const tcu::CanFrame& f) {
  if (!accept_tcu_frame(tcu::CanMessage::TcuDiag, f, tcu_diag_e2e_, counters_.tcu_diag_frames,
                        counters_.tcu_diag_rejected)) {
    return;
  }
  const auto raw = [&f](tcu::CanSignal s) { return tcu::can_get_raw(f.data, f.dlc, tcu::can_signal(s)); };
  tcu_diag_seen_ = true;
  tcu_diag_.active_dtc_count = static_cast<uint8_t>(raw(tcu::CanSignal::ActiveDtcCount));
  tcu_diag_.fault_reaction = static_cast<uint8_t>(raw(tcu::CanSignal::FaultReaction));
  tcu_diag_.warning_lamp = raw(tcu::CanSignal::WarningLamp) != 0U;
  tcu_diag_.latest_confirmed_dtc = raw(tcu::CanSignal::LatestConfirmedDtc);
  tcu_diag_.latest_confirmed_dtc_status = static_cast<uint8_t>(raw(tcu::CanSignal::LatestConfirmedDtcStatus));
}

void PlantNode::take_tcu_status(const tcu::CanFrame& f) {
  if (!accept_tcu_frame(tcu::CanMessage::TcuStatus, f, tcu_status_e2e_, counters_.tcu_status_frames,
                        counters_.tcu_status_rejected)) {
    return;
  }
  const auto get = [&f](tcu::CanSignal s) { return tcu::can_decode_signal(f.data, f.dlc, tcu::can_signal(s)).value; };
  tcu_status_.seen = true;
  tcu_status_.current_gear = static_cast<uint8_t>(get(tcu::CanSignal::CurrentGear));
  tcu_status_.target_gear = static_cast<uint8_t>(get(tcu::CanSignal::TargetGear));
  tcu_status_.shift_state = static_cast<uint8_t>(get(tcu::CanSignal::ShiftState));
  tcu_status_.torque_request_Nm = get(tcu::CanSignal::TorqueRequest);
  tcu_status_.torque_intervention_active = get(tcu::CanSignal::TorqueInterventionActive) > 0.5F;
}

void PlantNode::send_frames(CanChannel& channel) {
  const plant::PlantOutputs& truth = plant_.outputs();
  readings_ = loop_.sense();
  for (const tcu::CanFrame& f : bench_tx_.sensor_frames(calib::to_tcu_sensors(readings_))) {
    send_counted(channel, f, counters_.tx);
  }
  // The vehicle's ECUs as the in-process vehicle shift synthesizes them.
  const calib::BusSignals sig = calib::vehicle_bus_signals(truth, driver_pedal_.pedal_pct(), setup_.mode);
  tcu::TcuInputs due{};
  vehicle_bus_.fill(tx_cycles_, sig, due);
  for (uint32_t i = 0; i < due.rx_frame_count; ++i) send_counted(channel, due.rx_frames[i], counters_.tx);
  ++tx_cycles_;
}

bool PlantNode::receive_and_advance(CanChannel& channel) {
  if (error_) return false;
  tcu::CanFrame received[kPlantRxCapacity];
  const uint32_t n = receive_tcu_frames(channel, received, kPlantRxCapacity, counters_.rx);
  tcu::CanFrame bench[kPlantRxCapacity];
  uint32_t b = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t id = received[i].id;
    if (bench_rx_.receives(id)) {
      bench[b++] = received[i];
    } else if (id == tcu::can_message(tcu::CanMessage::TcuStatus).can_id) {
      take_tcu_status(received[i]);
    } else if (id == tcu::can_message(tcu::CanMessage::TcuDiag).can_id) {
      take_tcu_diag(received[i]);
    } else {
      ++counters_.unknown_frames;
    }
  }
  bench_rx_.step(bench, b);
  for (uint32_t i = kBenchIoSensorMessageCount; i < kBenchIoMessageCount; ++i) {
    const auto m = static_cast<BenchIoMessage>(i);
    if (bench_rx_.accepted_this_step(m)) decode_actuator_frame(m, bench_rx_.last_accepted(m), received_);
  }
  running_ = running_ || bench_rx_.all_seen();
  if (!running_) {
    ++counters_.waiting_steps;
    return true;
  }
  // A message whose frames timed out is de-energized (the power stage's watchdog).
  const tcu::TcuOutputs safe = tcu::safe_outputs();
  command_ = received_;
  bool de_energized = false;
  if (!bench_rx_.fresh(BenchIoMessage::Valves)) {
    command_.pcv1_duty = safe.pcv1_duty;
    command_.pcv2_duty = safe.pcv2_duty;
    command_.clutch_valve_duty = safe.clutch_valve_duty;
    command_.sv1_on = safe.sv1_on;
    command_.sv2_on = safe.sv2_on;
    de_energized = true;
  }
  if (!bench_rx_.fresh(BenchIoMessage::Engine)) {
    command_.engine_torque_request_Nm = safe.engine_torque_request_Nm;
    command_.torque_intervention_active = safe.torque_intervention_active;
    de_energized = true;
  }
  if (de_energized) ++counters_.safe_steps;
  driver_pedal_.step(plant_.outputs());  // sees the state the sensors of this cycle reported
  const calib::DriverAndRoad scene{driver_pedal_.pedal_pct(), 0.0, setup_.road_grade_rad};
  error_ = loop_.advance(calib::to_plant_inputs(command_, setup_.battery_voltage_V, scene));
  if (error_) return false;
  ++advanced_ms_;
  return true;
}

PlantNodeCounters PlantNode::counters() const {
  PlantNodeCounters c = counters_;
  c.bench_rx = bench_rx_.counters();
  return c;
}

}  // namespace amtcal::bus
