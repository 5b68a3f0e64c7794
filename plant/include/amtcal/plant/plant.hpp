// The virtual vehicle: every component of plant_params.hpp integrated with CVODE (BDF, dense
// Newton, relative tolerance 1e-4), mode changes found by root finding, inputs held constant
// over each advance() call. See docs/MODEL.md.
#ifndef AMTCAL_PLANT_PLANT_HPP
#define AMTCAL_PLANT_PLANT_HPP

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "amtcal/plant/end_stop.hpp"
#include "amtcal/plant/hydraulic_supply.hpp"
#include "amtcal/plant/plant_io.hpp"
#include "amtcal/plant/plant_modes.hpp"
#include "amtcal/plant/plant_params.hpp"
#include "amtcal/plant/plant_snapshot.hpp"
#include "amtcal/plant/sleeve_stages.hpp"
#include "amtcal/plant/sundials_integrator.hpp"

namespace amtcal::plant {

/// Where the plant starts.
struct OperatingPoint {
  int gear = 0;  ///< 0 neutral, 1..5, −1 reverse (sleeve at the end stop in that gear)
  double engine_speed_rpm = 600.0;
  bool clutch_closed = true;
  /// Input-shaft speed with the clutch open (ignored when it is closed: then it equals the engine speed).
  double input_shaft_speed_rpm = 0.0;
  /// Vehicle speed when no gear is engaged (in gear it follows from the input speed).
  double vehicle_speed_m_s = 0.0;
  double accumulator_pressure_bar = 45.0;
  bool pump_on = false;
  /// Bench speed mode (§6.2.1): wheels and vehicle held at their initial speed.
  bool output_speed_held = false;

  /// "1st gear, clutch closed, <rpm>, flat road".
  static OperatingPoint first_gear_driving(double engine_speed_rpm = 1650.0);
  /// "neutral, standstill, engine idling" (clutch closed).
  static OperatingPoint neutral_idle_standstill();
};

/// Why an advance() failed.
struct PlantError {
  double time_s = 0.0;    ///< simulation time of the failure
  std::string component;  ///< "inputs", or the component whose state made the solver give up
  int solver_flag = 0;    ///< CVODE flag (0 when the solver was not involved)
  std::string message;
};

class AdvanceResult {
 public:
  explicit AdvanceResult(const PlantOutputs& outputs) : outputs_(outputs) {}
  explicit AdvanceResult(PlantError error) : error_(std::move(error)) {}
  bool ok() const { return !error_.has_value(); }
  const PlantOutputs& outputs() const { return outputs_; }
  const PlantError& error() const { return *error_; }

 private:
  PlantOutputs outputs_{};
  std::optional<PlantError> error_;
};

class PlantModel;  // the right-hand side and event functions (src/plant_model.hpp)
class PlantOde;    // the model in this plant's modes and inputs, for the integrator (src/plant.cpp)

class Plant {
 public:
  /// Throws std::invalid_argument for an operating point the parameters cannot represent.
  Plant(const PlantParams& params, const OperatingPoint& start);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /// Advance by dt_s with the inputs held constant. On failure the plant keeps its last good
  /// state but refuses to advance until restore().
  AdvanceResult advance(const PlantInputs& inputs, double dt_s);
  PlantSnapshot snapshot() const;
  /// Throws std::invalid_argument for a snapshot with another state layout.
  void restore(const PlantSnapshot& snapshot);

  const PlantOutputs& outputs() const { return outputs_; }
  double time_s() const;
  SolverStats solver_stats() const;
  const PlantParams& params() const;
  const PlantModes& modes() const;
  /// Mechanical energy stored in the driveline and vehicle (J), for conservation checks.
  double driveline_energy_J() const;

 private:
  std::unique_ptr<PlantModel> model_;
  PlantModes modes_{};    ///< switched at events (handle_roots) and by restore()
  PlantInputs inputs_{};  ///< held over each advance()
  std::unique_ptr<PlantOde> ode_;
  std::unique_ptr<SundialsIntegrator> integrator_;
  SeatFilterState seat_{};
  PlantOutputs outputs_{};
  bool needs_reinit_ = true;
  bool failed_ = false;
  PlantError last_error_{};
  double t_ = 0.0;

  AdvanceResult advance_unchecked(const PlantInputs& inputs, double dt_s);
  /// Switches the modes of the roots just found and re-initializes the integrator if any changed.
  void handle_roots();
  void update_outputs();
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_PLANT_HPP
