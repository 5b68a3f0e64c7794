// Internal: the plant's state layout, the assembly of all component equations into one
// right-hand side, and the event functions, evaluated in the modes and with the inputs they are
// given. Used by plant.cpp (the driver, which owns modes and inputs) only.
#ifndef AMTCAL_PLANT_SRC_PLANT_MODEL_HPP
#define AMTCAL_PLANT_SRC_PLANT_MODEL_HPP

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "amtcal/plant/plant_io.hpp"
#include "amtcal/plant/plant_modes.hpp"
#include "amtcal/plant/plant_params.hpp"

namespace amtcal::plant {

/// Index of every continuous state in the CVODE vector.
enum StateIndex : int {
  kSupplyPressure = 0,
  kPcv1Current,
  kPcv1Position,
  kPcv1Velocity,
  kPcv1Pressure,
  kPcv2Current,
  kPcv2Position,
  kPcv2Velocity,
  kPcv2Pressure,
  kSv1,
  kSv2,
  kGatePosition,
  kSleeveTravel,
  kSleeveVelocity,
  kClutchValveCurrent,
  kClutchPistonPosition,
  kClutchPistonVelocity,
  kClutchPressure,
  kEngineSpeed,
  kCrankTwist,
  kFlywheelSpeed,
  kDiscSpeed,
  kDamperTwist,
  kInputSpeed,
  kMainTwist,
  kOutputSpeed,
  kSecondaryTwist,
  kWheelSpeed,
  kTyreTwist,
  kVehicleSpeed,
  kStateCount
};

/// Index of every event function.
enum RootIndex : int {
  kRootPump = 0,
  kRootPcv1Lower,
  kRootPcv1Upper,
  kRootPcv2Lower,
  kRootPcv2Upper,
  kRootSleeve0,
  kRootSleeve1,
  kRootSleeve2,
  kRootPistonLower,
  kRootPistonUpper,
  kRootClutch,
  kRootGate0,
  kRootGate1,
  kRootGate2,
  kRootClutchOpen,  ///< slipping clutch whose capacity vanishes (plate lifted off)
  kRootCount
};

/// Everything the right-hand side computes at one (t, x): component states, their derivatives
/// and the algebraic coupling quantities (forces, flows, torques) the outputs report.
/// A slipping clutch counts as open once its release travel is this far beyond the kiss point
/// (Open again becomes Slipping at the kiss point itself: hysteresis against chattering).
constexpr double kClutchOpenHysteresis_m = 1e-6;
// The slipping clutch's speeds "meet" this far past equal: right after sticking broke loose they
// are still equal (no zero start), and the slip is the difference of two ~200 rad/s states whose
// integration error is ~1e-2 rad/s. At 1e-6 rad/s that error alone made the root fire again
// every 47 ns (> 200 mode changes in one ms on a vehicle 3->4 upshift, the clutch closing at
// just above its capacity); 1e-4 rad/s (0.001 1/min) is still nothing physically.
constexpr double kClutchSlipRootOffset_rad_s = 1e-4;

struct PlantEvaluation {
  double supply_pressure_Pa = 0.0;
  PcvState pcv1, pcv2, d_pcv1, d_pcv2;
  PcvInputs pcv1_in, pcv2_in;
  double pcv1_net_force_N = 0.0, pcv2_net_force_N = 0.0;
  PcvFlows pcv1_flows, pcv2_flows;
  GateSelectionState gate, d_gate;
  double sleeve_travel_m = 0.0, sleeve_velocity_m_s = 0.0, d_sleeve_travel = 0.0, d_sleeve_velocity = 0.0;
  SleeveContext sleeve_context;
  double shift_force_N = 0.0;            ///< F_S of eq. 2.6 (contact force; 0 in free motion)
  double sync_friction_torque_Nm = 0.0;  ///< T_R of eq. 2.8
  double side_gear_ratio = 1.0;
  ClutchActuatorState clutch_actuator, d_clutch_actuator;
  ClutchActuatorInputs clutch_actuator_in;
  double piston_net_force_N = 0.0;
  double release_travel_m = 0.0;
  double clutch_lift_off_m = 0.0;  ///< release travel beyond the kiss point (> 0: plate lifted off, no capacity)
  double clutch_capacity_Nm = 0.0;
  double clutch_stick_torque_Nm = 0.0;
  DrivelineState driveline, d_driveline;
  DrivelineInputs driveline_in;
  DrivelineModes driveline_modes;
  double engine_torque_Nm = 0.0;
  double valve_draw_m3_s = 0.0;
  double d_supply_pressure = 0.0;
};

/// The plant's equations for fixed parameters: pure functions of (modes, inputs, x). The model
/// holds no mode and no input; whoever drives it passes them in.
class PlantModel {
 public:
  explicit PlantModel(const PlantParams& p) : params(p), clutch(p.clutch) {}

  const PlantParams params;
  const ClutchCharacteristic clutch;  ///< cached clutch characteristics (eq. 2.13-2.18) of params.clutch

  /// What evaluate() must compute: everything (right-hand side, outputs, event handling) or
  /// only what the event functions read (no derivatives, flows or supply draw; the clutch
  /// characteristic and engine map only where a mode needs them). Fields not computed stay 0.
  enum class Need { Everything, EventFunctions };
  PlantEvaluation evaluate(const PlantModes& modes, const PlantInputs& inputs, const double* x,
                           Need need = Need::Everything) const;
  /// Writes x'. Returns −1 when every state and derivative is finite, else the index of the first
  /// non-finite state (then x' is not written) or, if all states are finite, derivative.
  int rhs(const PlantModes& modes, const PlantInputs& inputs, const double* x, double* xdot) const;
  /// Writes the event functions (RootIndex).
  void roots(const PlantModes& modes, const PlantInputs& inputs, const double* x, double* g) const;
  /// Which derivatives may depend on which states, in any mode (column-major, OdeSystem's format).
  static std::vector<unsigned char> jacobian_structure();

  /// Absolute tolerance of each state, in its unit.
  static Eigen::VectorXd absolute_tolerances();
  /// Name of the component a state belongs to (for error messages).
  static const char* component_of_state(int index);
  /// Gear on the sleeve's current side in the current gate.
  static int side_gear(const PlantModes& modes);

 private:
  /// clutch.forces(travel), recomputed only when the travel differs from the last call's (a pure
  /// function of the travel: the cache changes no result, bit for bit).
  const ClutchCharacteristic::Forces& clutch_forces_at(double contact_travel_m) const;
  mutable double clutch_cache_travel_m_ = std::numeric_limits<double>::quiet_NaN();
  mutable ClutchCharacteristic::Forces clutch_cache_forces_{};
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SRC_PLANT_MODEL_HPP
