// The plant as a bus node (amtcal-plant-node): the vehicle-shift plant (engine, driveline,
// vehicle, hydraulics, actuators; amtcal::plant) with its sensor model, coupled to the TCU node
// only through frames. Per 1 ms cycle it
//   * sends the TCU's hard-wired sensors as bench-I/O sensor frames (amtcal_bench_io.dbc) and
//     the vehicle's other ECUs on the TCU's DBC (EMS_Engine, EMS_Pedal, ESC_Wheels,
//     SCU_Driver, E2E-protected, at their cycle times: calib::CanBusSynthesizer), and
//   * takes the TCU's actuator frames (E2E checked; a missing message is de-energized after
//     its timeout, as a power stage's watchdog does), converts them with the SiL coupling
//     (calib::to_plant_inputs: duty x battery voltage) and advances the plant by 1 ms.
// Frames it does not take (unknown identifiers, wrong DLC, bad CRC, sequence errors) are
// counted and ignored. Until the TCU's first actuator frames arrive the plant does not advance.
#ifndef AMTCAL_BUS_PLANT_NODE_HPP
#define AMTCAL_BUS_PLANT_NODE_HPP

#include <cstdint>
#include <optional>

#include "amtcal/bus/bench_io_codec.hpp"
#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/can_transmit.hpp"
#include "amtcal/bus/tcu_diag_text.hpp"
#include "amtcal/bus/tcu_frame_receiver.hpp"
#include "amtcal/calib/sil/can_bus_synthesizer.hpp"
#include "amtcal/calib/sil/co_simulation.hpp"
#include "amtcal/calib/sil/driver_pedal.hpp"
#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/calib/sil/vehicle_shift.hpp"
#include "amtcal/plant/plant.hpp"
#include "amtcal/plant/sensors.hpp"

namespace amtcal::bus {

/// The TCU_Status signals as the engine ECU sees them (10 ms, E2E checked).
struct TcuStatusSignals {
  bool seen = false;  ///< a TCU_Status frame passed E2E
  uint8_t current_gear = 0, target_gear = 0, shift_state = 0;
  float torque_request_Nm = 0.0F;
  bool torque_intervention_active = false;
};

struct PlantNodeCounters {
  CanReceiveCounters rx;
  BenchIoRxCounters bench_rx;
  uint64_t unknown_frames = 0;     ///< identifiers the plant node does not receive
  uint64_t tcu_status_frames = 0;  ///< TCU_Status seen (the engine ECU's view; not used by the plant)
  uint64_t tcu_diag_frames = 0;
  uint64_t tcu_diag_rejected = 0;    ///< failed E2E
  uint64_t tcu_status_rejected = 0;  ///< TCU_Status that failed E2E (DLC, CRC, sequence)
  CanTransmitCounters tx;
  uint64_t safe_steps = 0;     ///< steps advanced with a de-energized message (its frames timed out)
  uint64_t waiting_steps = 0;  ///< cycles before the TCU's first actuator frames
};

class PlantNode {
 public:
  /// The scenario of the in-process vehicle shift (calib::run_vehicle_shift): start point,
  /// pedal, grade, driving mode, battery voltage, sensor noise and seed.
  PlantNode(const plant::PlantParams& params, const calib::VehicleShiftSetup& setup);

  /// Sends the sensor frames of the current plant state and the DBC frames due this cycle.
  void send_frames(CanChannel& channel);
  /// Drains the channel, then advances the plant by 1 ms with the command of the accepted
  /// actuator frames. False when the plant failed (error()); it is not advanced again.
  bool receive_and_advance(CanChannel& channel);

  const plant::PlantOutputs& outputs() const { return plant_.outputs(); }
  /// What the sensors reported in the last send_frames().
  const plant::SensorReadings& readings() const { return readings_; }
  /// The TCU command applied in the last advance (decoded from the frames).
  const tcu::TcuOutputs& command() const { return command_; }
  /// The last accepted TCU_Status (shift state and gears for telemetry on the plant side).
  const TcuStatusSignals& tcu_status() const { return tcu_status_; }
  /// The last TCU_Diag that passed E2E (nullptr before the first).
  const TcuDiagSignals* tcu_diag() const { return tcu_diag_seen_ ? &tcu_diag_ : nullptr; }
  /// Milliseconds the plant has advanced.
  uint32_t advanced_ms() const { return advanced_ms_; }
  bool running() const { return running_; }
  const std::optional<calib::SilError>& error() const { return error_; }
  PlantNodeCounters counters() const;

 private:
  void take_tcu_status(const tcu::CanFrame& f);
  void take_tcu_diag(const tcu::CanFrame& f);

  calib::VehicleShiftSetup setup_;
  /// The driver: launch pedal, then setup.pedal_after_launch_pct once the clutch has locked up
  /// (the default TCU calibration's lock-up rule, as calib::run_vehicle_shift).
  calib::DriverPedal driver_pedal_;
  plant::Plant plant_;
  plant::SensorModel sensors_;
  /// The SiL step split at the bus: sense() before the sensor frames go out, advance() once the
  /// actuator frames are in.
  calib::CoSimulation loop_{plant_, sensors_, setup_.battery_voltage_V};
  plant::SensorReadings readings_{};
  calib::CanBusSynthesizer vehicle_bus_;
  BenchIoSender bench_tx_;
  BenchIoReceiver bench_rx_{BenchIoReceiver::Side::Plant};
  tcu::TcuOutputs received_ = tcu::safe_outputs();  ///< the last accepted actuator signals
  tcu::TcuOutputs command_ = tcu::safe_outputs();   ///< what the power stage applied
  tcu::E2eP01ReceiverState tcu_status_e2e_{};
  tcu::E2eP01ReceiverState tcu_diag_e2e_{};
  TcuStatusSignals tcu_status_;
  TcuDiagSignals tcu_diag_;
  bool tcu_diag_seen_ = false;
  uint32_t tx_cycles_ = 0;
  uint32_t advanced_ms_ = 0;
  bool running_ = false;
  std::optional<calib::SilError> error_;
  PlantNodeCounters counters_;
};

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_PLANT_NODE_HPP
