// The 1 ms co-simulation step of every SiL run, written once (docs/SCENARIOS.md):
//   1. the sensor model reads the plant state at t_k (sense);
//   2. the TCU side turns that reading into the plant inputs of this step, or ends the run;
//   3. those inputs are held while the plant advances 1 ms (zero-order hold, advance).
// The bench shift (the TCU's actuator control) and the vehicle shift (tcu_step with the bus)
// run whole runs through run(); the TCU side's callback is where they record, decide to stop and
// inject faults into the inputs it returns. The plant bus node, whose TCU sits at the other end
// of a CAN channel, calls sense() and advance() as the two halves of the step around the bus.
// on_advance observes every input the plant is given (the solver profiler replays them).
#ifndef AMTCAL_CALIB_CO_SIMULATION_HPP
#define AMTCAL_CALIB_CO_SIMULATION_HPP

#include <functional>
#include <optional>
#include <string>

#include "amtcal/plant/plant.hpp"
#include "amtcal/plant/sensors.hpp"

namespace amtcal::calib {

/// A plant failure: where and why the run stopped.
struct SilError {
  double time_s = 0.0;  ///< plant time
  std::string component;
  int solver_flag = 0;
  std::string message;
  std::string describe() const;
};

/// What the TCU side sees at step k.
struct CoSimStep {
  int k = 0;                                        ///< t = k ms after the loop's start
  const plant::PlantOutputs* truth = nullptr;       ///< plant state at t
  const plant::SensorReadings* readings = nullptr;  ///< what the sensors report of it
};

class CoSimulation {
 public:
  /// The loop drives plant and sensors it does not own (the caller keeps them, e.g. for snapshots).
  CoSimulation(plant::Plant& plant, plant::SensorModel& sensors, double battery_voltage_V);

  /// Step 1: the sensors' reading of the plant's present state.
  plant::SensorReadings sense();
  /// Step 3: holds u over the next 1 ms and advances the plant; the failure if it fails.
  std::optional<SilError> advance(const plant::PlantInputs& u);

  /// Called with every input the plant is advanced with.
  void on_advance(std::function<void(const plant::PlantInputs&)> observer) { observer_ = std::move(observer); }
  /// Splits the thread CPU time of run() into the plant's advance and the rest (the TCU side).
  void measure_time(bool on) { measure_time_ = on; }
  double plant_cpu_s() const { return plant_cpu_s_; }
  double tcu_cpu_s() const { return tcu_cpu_s_; }

  /// Steps k = 0 .. max_steps: sense, tcu_side(step) gives the inputs to hold (std::nullopt: end
  /// the run here, before advancing), advance. Returns the plant's failure, if it fails.
  template <class TcuSide>
  std::optional<SilError> run(int max_steps, TcuSide&& tcu_side) {
    for (int k = 0; k <= max_steps; ++k) {
      const double t0 = now_s();
      const plant::PlantOutputs truth = plant_.outputs();
      const plant::SensorReadings readings = sense();
      const std::optional<plant::PlantInputs> u = tcu_side(CoSimStep{k, &truth, &readings});
      const double t1 = now_s();
      tcu_cpu_s_ += t1 - t0;
      if (!u) return std::nullopt;
      std::optional<SilError> error = advance(*u);
      plant_cpu_s_ += now_s() - t1;
      if (error) return error;
    }
    return std::nullopt;
  }

 private:
  double now_s() const;  ///< thread CPU time if measuring, else 0

  plant::Plant& plant_;
  plant::SensorModel& sensors_;
  double battery_voltage_V_;
  std::function<void(const plant::PlantInputs&)> observer_;
  bool measure_time_ = false;
  double plant_cpu_s_ = 0.0;
  double tcu_cpu_s_ = 0.0;
};

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_CO_SIMULATION_HPP
