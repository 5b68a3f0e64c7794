#include "amtcal/calib/sil/co_simulation.hpp"

#include <time.h>

#include "amtcal/calib/constants.hpp"

namespace amtcal::calib {

std::string SilError::describe() const {
  std::string s = "plant failed at t = " + std::to_string(time_s) + " s in " + component;
  if (solver_flag != 0)
    s += " (solver flag " + std::to_string(solver_flag) + ")";  // CVODE or ARKODE (SolverParams::method)
  return s + ": " + message;
}

CoSimulation::CoSimulation(plant::Plant& plant, plant::SensorModel& sensors, double battery_voltage_V)
    : plant_(plant), sensors_(sensors), battery_voltage_V_(battery_voltage_V) {}

plant::SensorReadings CoSimulation::sense() {
  const plant::PlantOutputs& truth = plant_.outputs();
  return sensors_.read(truth, battery_voltage_V_, truth.time_s);
}

std::optional<SilError> CoSimulation::advance(const plant::PlantInputs& u) {
  if (observer_) observer_(u);
  const plant::AdvanceResult step = plant_.advance(u, kStep_s);
  if (step.ok()) return std::nullopt;
  const plant::PlantError& e = step.error();
  return SilError{e.time_s, e.component, e.solver_flag, e.message};
}

double CoSimulation::now_s() const {
  if (!measure_time_) return 0.0;
  // CPU time of the calling thread: the TCU/plant split stays meaningful on a loaded machine.
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace amtcal::calib
