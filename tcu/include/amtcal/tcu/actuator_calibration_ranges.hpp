// Allowed range, unit and resolution of every float of ActuatorCalibration, as one constexpr
// table the GA, the map generator and the calibration-file reader use (docs/TCU_CONTROL.md).
// The fuzzy rule base is coded separately (fuzzy_rules_encode, 294 bits); the flags
// (fuzzy/SMPC/SMSC enable, bounded form, PI baseline, PCV1 direction) are booleans.
// Keep the enum, the table and actuator_param_slot in the same order (tests/tcu checks it).
#ifndef AMTCAL_TCU_ACTUATOR_CALIBRATION_RANGES_HPP
#define AMTCAL_TCU_ACTUATOR_CALIBRATION_RANGES_HPP

#include <cstdint>

#include "amtcal/tcu/actuator_calibration.hpp"

namespace amtcal {
namespace tcu {

enum class ActuatorParamId : uint8_t {
  TrajectoryNeutral = 0U,
  TrajectorySyncOffset = 1U,
  TrajectoryEndOffset = 2U,
  TrajectoryT1 = 3U,
  TrajectoryT2 = 4U,
  TrajectoryT3 = 5U,
  FsmpcC1 = 6U,
  FsmpcC2 = 7U,
  FsmpcLambda = 8U,
  FsmpcW = 9U,
  FsmpcRho = 10U,
  FsmpcBoundaryLayer = 11U,
  FsmpcCurrentSpan = 12U,
  SmpcC1 = 13U,
  SmpcC2 = 14U,
  SmpcLambda = 15U,
  SmpcW = 16U,
  SmpcRho = 17U,
  SmpcBoundaryLayer = 18U,
  SmpcCurrentSpan = 19U,
  SmpcTrigger = 20U,
  LockingMinCurrent = 21U,
  SmscC1 = 22U,
  SmscC2 = 23U,
  SmscLambda = 24U,
  SmscW = 25U,
  SmscRho = 26U,
  SmscBoundaryLayer = 27U,
  SmscCurrentSpan = 28U,
  PositionDiffPsi = 29U,
  PositionDiffTheta = 30U,
  SurfaceDiffPsi = 31U,
  SurfaceDiffTheta = 32U,
  SpeedDiffPsi = 33U,
  SpeedDiffTheta = 34U,
  FuzzyKs = 35U,
  FuzzyKsDot = 36U,
  FuzzyKdW = 37U,
  FuzzyKdLambda = 38U,
  FuzzyOutputHalfWidth = 39U,
  FuzzyCentreNB = 40U,
  FuzzyCentreNM = 41U,
  FuzzyCentreNS = 42U,
  FuzzyCentreNZ = 43U,
  FuzzyCentrePZ = 44U,
  FuzzyCentrePS = 45U,
  FuzzyCentrePM = 46U,
  FuzzyCentrePB = 47U,
  AsmcWMax = 48U,
  AsmcLambdaMax = 49U,
  ValveOpeningCurrent = 50U,
  ValveMaxCurrent = 51U,
  SyncPiKp = 52U,
  SyncPiKi = 53U,
  SyncPiCurrentSpan = 54U,
  ClutchC1 = 55U,
  ClutchC2 = 56U,
  ClutchLambda = 57U,
  ClutchW = 58U,
  ClutchRho = 59U,
  ClutchBoundaryLayer = 60U,
  ClutchCurrentSpan = 61U,
  ClutchDiffPsi = 62U,
  ClutchDiffTheta = 63U,
  ClutchHoldCurrent = 64U,
  ClutchMinCurrent = 65U,
  ClutchMaxCurrent = 66U,
  ClutchSlipKp = 67U,
  ClutchSlipKi = 68U,
  ClutchSlipCorrectionLimit = 69U,
  ClutchMaxTravel = 70U,
  PcvCurrentKp = 71U,
  PcvCurrentKi = 72U,
  PcvCurrentResistanceFf = 73U,
  PcvCurrentInductanceFf = 74U,
  PcvDitherAmplitude = 75U,
  PcvDitherFrequency = 76U,
  PcvCurrentLimit = 77U,
  PcvBatteryMin = 78U,
  ClutchValveCurrentKp = 79U,
  ClutchValveCurrentKi = 80U,
  ClutchValveCurrentResistanceFf = 81U,
  ClutchValveCurrentInductanceFf = 82U,
  ClutchValveDitherAmplitude = 83U,
  ClutchValveDitherFrequency = 84U,
  ClutchValveCurrentLimit = 85U,
  ClutchValveBatteryMin = 86U,
};

constexpr uint32_t kActuatorParamCount = 87U;

struct ActuatorParamRange {
  const char* name;  ///< path in ActuatorCalibration
  const char* unit;
  float min;
  float max;
  float precision;  ///< GA / map resolution (eq. 3.18 epsilon)
  ActuatorParamId id;
};

constexpr ActuatorParamRange kActuatorParamRanges[kActuatorParamCount] = {
    {"trajectory.neutral_mm", "mm", 10.0F, 30.0F, 0.1F, ActuatorParamId::TrajectoryNeutral},
    {"trajectory.sync_offset_mm", "mm", 1.0F, 8.0F, 0.1F, ActuatorParamId::TrajectorySyncOffset},
    {"trajectory.end_offset_mm", "mm", 4.0F, 15.0F, 0.1F, ActuatorParamId::TrajectoryEndOffset},
    {"trajectory.t1_ms", "ms", 1.0F, 2000.0F, 1.0F, ActuatorParamId::TrajectoryT1},
    {"trajectory.t2_ms", "ms", 1.0F, 2000.0F, 1.0F, ActuatorParamId::TrajectoryT2},
    {"trajectory.t3_ms", "ms", 1.0F, 2000.0F, 1.0F, ActuatorParamId::TrajectoryT3},
    {"asmc.fsmpc.c1_per_s", "1/s", 0.0F, 400.0F, 0.1F, ActuatorParamId::FsmpcC1},
    {"asmc.fsmpc.c2", "1/(mm^2 s)", 0.0F, 200.0F, 0.1F, ActuatorParamId::FsmpcC2},
    {"asmc.fsmpc.law.lambda_pm", "permille/(mm/s)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::FsmpcLambda},
    {"asmc.fsmpc.law.w_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::FsmpcW},
    {"asmc.fsmpc.law.rho", "-", 0.05F, 0.5F, 0.01F, ActuatorParamId::FsmpcRho},
    {"asmc.fsmpc.law.boundary_layer", "mm/s", 0.1F, 1000.0F, 0.1F, ActuatorParamId::FsmpcBoundaryLayer},
    {"asmc.fsmpc.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::FsmpcCurrentSpan},
    {"asmc.smpc.c1_per_s", "1/s", 0.0F, 400.0F, 0.1F, ActuatorParamId::SmpcC1},
    {"asmc.smpc.c2", "1/(mm^2 s)", 0.0F, 200.0F, 0.1F, ActuatorParamId::SmpcC2},
    {"asmc.smpc.law.lambda_pm", "permille/(mm/s)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::SmpcLambda},
    {"asmc.smpc.law.w_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::SmpcW},
    {"asmc.smpc.law.rho", "-", 0.05F, 0.5F, 0.01F, ActuatorParamId::SmpcRho},
    {"asmc.smpc.law.boundary_layer", "mm/s", 0.1F, 1000.0F, 0.1F, ActuatorParamId::SmpcBoundaryLayer},
    {"asmc.smpc.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::SmpcCurrentSpan},
    {"asmc.smpc_trigger_mm", "mm", 0.01F, 5.0F, 0.01F, ActuatorParamId::SmpcTrigger},
    {"asmc.locking_min_current_A", "A", 0.0F, 1.0F, 0.01F, ActuatorParamId::LockingMinCurrent},
    {"asmc.smsc.c1_per_s", "1/s", 0.0F, 400.0F, 0.1F, ActuatorParamId::SmscC1},
    {"asmc.smsc.c2", "1/((rad/s)^2 s)", 0.0F, 200.0F, 0.1F, ActuatorParamId::SmscC2},
    {"asmc.smsc.law.lambda_pm", "permille/(rad/s^2)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::SmscLambda},
    {"asmc.smsc.law.w_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::SmscW},
    {"asmc.smsc.law.rho", "-", 0.05F, 0.5F, 0.01F, ActuatorParamId::SmscRho},
    {"asmc.smsc.law.boundary_layer", "rad/s^2", 0.1F, 10000.0F, 0.1F, ActuatorParamId::SmscBoundaryLayer},
    {"asmc.smsc.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::SmscCurrentSpan},
    {"asmc.position_diff.psi", "mm/s^2", 1.0F, 100000.0F, 1.0F, ActuatorParamId::PositionDiffPsi},
    {"asmc.position_diff.theta", "mm^0.5/s", 1.0F, 2000.0F, 0.1F, ActuatorParamId::PositionDiffTheta},
    {"asmc.surface_diff.psi", "mm/s^3", 1.0F, 1000000.0F, 1.0F, ActuatorParamId::SurfaceDiffPsi},
    {"asmc.surface_diff.theta", "(mm/s)^0.5/s", 1.0F, 5000.0F, 0.1F, ActuatorParamId::SurfaceDiffTheta},
    {"asmc.speed_diff.psi", "rad/s^3", 1.0F, 1000000.0F, 1.0F, ActuatorParamId::SpeedDiffPsi},
    {"asmc.speed_diff.theta", "(rad/s)^0.5/s", 1.0F, 5000.0F, 0.1F, ActuatorParamId::SpeedDiffTheta},
    {"asmc.fuzzy.k_s", "s/mm", 0.0001F, 10.0F, 0.0001F, ActuatorParamId::FuzzyKs},
    {"asmc.fuzzy.k_s_dot", "s^2/mm", 0.000001F, 1.0F, 0.000001F, ActuatorParamId::FuzzyKsDot},
    {"asmc.fuzzy.k_dw_pm_s", "permille/s", 0.0F, 2000.0F, 0.1F, ActuatorParamId::FuzzyKdW},
    {"asmc.fuzzy.k_dlambda_pm", "permille/(mm/s)^rho", 0.0F, 50.0F, 0.01F, ActuatorParamId::FuzzyKdLambda},
    {"asmc.fuzzy.output_half_width", "-", 0.1F, 3.0F, 0.01F, ActuatorParamId::FuzzyOutputHalfWidth},
    {"asmc.fuzzy.output_centre[0]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentreNB},
    {"asmc.fuzzy.output_centre[1]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentreNM},
    {"asmc.fuzzy.output_centre[2]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentreNS},
    {"asmc.fuzzy.output_centre[3]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentreNZ},
    {"asmc.fuzzy.output_centre[4]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentrePZ},
    {"asmc.fuzzy.output_centre[5]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentrePS},
    {"asmc.fuzzy.output_centre[6]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentrePM},
    {"asmc.fuzzy.output_centre[7]", "-", -3.0F, 3.0F, 0.01F, ActuatorParamId::FuzzyCentrePB},
    {"asmc.w_max_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::AsmcWMax},
    {"asmc.lambda_max_pm", "permille/(mm/s)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::AsmcLambdaMax},
    {"asmc.valves.opening_current_A", "A", 0.0F, 1.5F, 0.01F, ActuatorParamId::ValveOpeningCurrent},
    {"asmc.valves.max_current_A", "A", 0.5F, 7.0F, 0.01F, ActuatorParamId::ValveMaxCurrent},
    {"sync_pi.kp_per_mm", "1/mm", 0.0F, 10.0F, 0.001F, ActuatorParamId::SyncPiKp},
    {"sync_pi.ki_per_mm_s", "1/(mm s)", 0.0F, 100.0F, 0.01F, ActuatorParamId::SyncPiKi},
    {"sync_pi.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::SyncPiCurrentSpan},
    {"clutch.smc.c1_per_s", "1/s", 0.0F, 400.0F, 0.1F, ActuatorParamId::ClutchC1},
    {"clutch.smc.c2", "1/(mm^2 s)", 0.0F, 200.0F, 0.1F, ActuatorParamId::ClutchC2},
    {"clutch.smc.law.lambda_pm", "permille/(mm/s)^rho", 0.0F, 100.0F, 0.1F, ActuatorParamId::ClutchLambda},
    {"clutch.smc.law.w_pm_s", "permille/s", 0.0F, 5000.0F, 0.1F, ActuatorParamId::ClutchW},
    {"clutch.smc.law.rho", "-", 0.05F, 0.5F, 0.01F, ActuatorParamId::ClutchRho},
    {"clutch.smc.law.boundary_layer", "mm/s", 0.1F, 1000.0F, 0.1F, ActuatorParamId::ClutchBoundaryLayer},
    {"clutch.smc.current_span_A", "A", 0.05F, 2.5F, 0.01F, ActuatorParamId::ClutchCurrentSpan},
    {"clutch.diff.psi", "mm/s^2", 1.0F, 100000.0F, 1.0F, ActuatorParamId::ClutchDiffPsi},
    {"clutch.diff.theta", "mm^0.5/s", 1.0F, 2000.0F, 0.1F, ActuatorParamId::ClutchDiffTheta},
    {"clutch.hold_current_A", "A", 0.0F, 2.5F, 0.01F, ActuatorParamId::ClutchHoldCurrent},
    {"clutch.min_current_A", "A", 0.0F, 2.5F, 0.01F, ActuatorParamId::ClutchMinCurrent},
    {"clutch.max_current_A", "A", 0.5F, 7.0F, 0.01F, ActuatorParamId::ClutchMaxCurrent},
    {"clutch.slip_kp_mm_rpm", "mm/(1/min)", 0.0F, 0.1F, 0.0001F, ActuatorParamId::ClutchSlipKp},
    {"clutch.slip_ki_mm_rpm_s", "mm/(1/min s)", 0.0F, 1.0F, 0.0001F, ActuatorParamId::ClutchSlipKi},
    {"clutch.slip_correction_limit_mm", "mm", 0.0F, 8.0F, 0.01F, ActuatorParamId::ClutchSlipCorrectionLimit},
    {"clutch.max_travel_mm", "mm", 1.0F, 12.0F, 0.1F, ActuatorParamId::ClutchMaxTravel},
    {"pcv_current.kp_V_A", "V/A", 0.0F, 50.0F, 0.01F, ActuatorParamId::PcvCurrentKp},
    {"pcv_current.ki_V_As", "V/(A s)", 0.0F, 20000.0F, 1.0F, ActuatorParamId::PcvCurrentKi},
    {"pcv_current.resistance_ff_ohm", "ohm", 0.0F, 20.0F, 0.01F, ActuatorParamId::PcvCurrentResistanceFf},
    {"pcv_current.inductance_ff_H", "H", 0.0F, 0.05F, 0.0001F, ActuatorParamId::PcvCurrentInductanceFf},
    {"pcv_current.dither_amplitude_A", "A", 0.0F, 0.3F, 0.001F, ActuatorParamId::PcvDitherAmplitude},
    {"pcv_current.dither_frequency_Hz", "Hz", 0.0F, 400.0F, 1.0F, ActuatorParamId::PcvDitherFrequency},
    {"pcv_current.current_limit_A", "A", 0.1F, 7.0F, 0.01F, ActuatorParamId::PcvCurrentLimit},
    {"pcv_current.battery_min_V", "V", 1.0F, 16.0F, 0.1F, ActuatorParamId::PcvBatteryMin},
    {"clutch_current.kp_V_A", "V/A", 0.0F, 50.0F, 0.01F, ActuatorParamId::ClutchValveCurrentKp},
    {"clutch_current.ki_V_As", "V/(A s)", 0.0F, 20000.0F, 1.0F, ActuatorParamId::ClutchValveCurrentKi},
    {"clutch_current.resistance_ff_ohm", "ohm", 0.0F, 20.0F, 0.01F, ActuatorParamId::ClutchValveCurrentResistanceFf},
    {"clutch_current.inductance_ff_H", "H", 0.0F, 0.05F, 0.0001F, ActuatorParamId::ClutchValveCurrentInductanceFf},
    {"clutch_current.dither_amplitude_A", "A", 0.0F, 0.3F, 0.001F, ActuatorParamId::ClutchValveDitherAmplitude},
    {"clutch_current.dither_frequency_Hz", "Hz", 0.0F, 400.0F, 1.0F, ActuatorParamId::ClutchValveDitherFrequency},
    {"clutch_current.current_limit_A", "A", 0.1F, 7.0F, 0.01F, ActuatorParamId::ClutchValveCurrentLimit},
    {"clutch_current.battery_min_V", "V", 1.0F, 16.0F, 0.1F, ActuatorParamId::ClutchValveBatteryMin},
};

/// The float of cal that id names; works on const and mutable calibrations (host tools write,
/// the TCU only reads).
template <typename Calibration>
constexpr auto actuator_param_slot(Calibration& cal, ActuatorParamId id) -> decltype(&cal.trajectory.neutral_mm) {
  switch (id) {
    case ActuatorParamId::TrajectoryNeutral:
      return &cal.trajectory.neutral_mm;
    case ActuatorParamId::TrajectorySyncOffset:
      return &cal.trajectory.sync_offset_mm;
    case ActuatorParamId::TrajectoryEndOffset:
      return &cal.trajectory.end_offset_mm;
    case ActuatorParamId::TrajectoryT1:
      return &cal.trajectory.t1_ms;
    case ActuatorParamId::TrajectoryT2:
      return &cal.trajectory.t2_ms;
    case ActuatorParamId::TrajectoryT3:
      return &cal.trajectory.t3_ms;
    case ActuatorParamId::FsmpcC1:
      return &cal.asmc.fsmpc.c1_per_s;
    case ActuatorParamId::FsmpcC2:
      return &cal.asmc.fsmpc.c2;
    case ActuatorParamId::FsmpcLambda:
      return &cal.asmc.fsmpc.law.lambda_pm;
    case ActuatorParamId::FsmpcW:
      return &cal.asmc.fsmpc.law.w_pm_s;
    case ActuatorParamId::FsmpcRho:
      return &cal.asmc.fsmpc.law.rho;
    case ActuatorParamId::FsmpcBoundaryLayer:
      return &cal.asmc.fsmpc.law.boundary_layer;
    case ActuatorParamId::FsmpcCurrentSpan:
      return &cal.asmc.fsmpc.current_span_A;
    case ActuatorParamId::SmpcC1:
      return &cal.asmc.smpc.c1_per_s;
    case ActuatorParamId::SmpcC2:
      return &cal.asmc.smpc.c2;
    case ActuatorParamId::SmpcLambda:
      return &cal.asmc.smpc.law.lambda_pm;
    case ActuatorParamId::SmpcW:
      return &cal.asmc.smpc.law.w_pm_s;
    case ActuatorParamId::SmpcRho:
      return &cal.asmc.smpc.law.rho;
    case ActuatorParamId::SmpcBoundaryLayer:
      return &cal.asmc.smpc.law.boundary_layer;
    case ActuatorParamId::SmpcCurrentSpan:
      return &cal.asmc.smpc.current_span_A;
    case ActuatorParamId::SmpcTrigger:
      return &cal.asmc.smpc_trigger_mm;
    case ActuatorParamId::LockingMinCurrent:
      return &cal.asmc.locking_min_current_A;
    case ActuatorParamId::SmscC1:
      return &cal.asmc.smsc.c1_per_s;
    case ActuatorParamId::SmscC2:
      return &cal.asmc.smsc.c2;
    case ActuatorParamId::SmscLambda:
      return &cal.asmc.smsc.law.lambda_pm;
    case ActuatorParamId::SmscW:
      return &cal.asmc.smsc.law.w_pm_s;
    case ActuatorParamId::SmscRho:
      return &cal.asmc.smsc.law.rho;
    case ActuatorParamId::SmscBoundaryLayer:
      return &cal.asmc.smsc.law.boundary_layer;
    case ActuatorParamId::SmscCurrentSpan:
      return &cal.asmc.smsc.current_span_A;
    case ActuatorParamId::PositionDiffPsi:
      return &cal.asmc.position_diff.psi;
    case ActuatorParamId::PositionDiffTheta:
      return &cal.asmc.position_diff.theta;
    case ActuatorParamId::SurfaceDiffPsi:
      return &cal.asmc.surface_diff.psi;
    case ActuatorParamId::SurfaceDiffTheta:
      return &cal.asmc.surface_diff.theta;
    case ActuatorParamId::SpeedDiffPsi:
      return &cal.asmc.speed_diff.psi;
    case ActuatorParamId::SpeedDiffTheta:
      return &cal.asmc.speed_diff.theta;
    case ActuatorParamId::FuzzyKs:
      return &cal.asmc.fuzzy.k_s;
    case ActuatorParamId::FuzzyKsDot:
      return &cal.asmc.fuzzy.k_s_dot;
    case ActuatorParamId::FuzzyKdW:
      return &cal.asmc.fuzzy.k_dw_pm_s;
    case ActuatorParamId::FuzzyKdLambda:
      return &cal.asmc.fuzzy.k_dlambda_pm;
    case ActuatorParamId::FuzzyOutputHalfWidth:
      return &cal.asmc.fuzzy.output_half_width;
    case ActuatorParamId::FuzzyCentreNB:
      return &cal.asmc.fuzzy.output_centre[0];
    case ActuatorParamId::FuzzyCentreNM:
      return &cal.asmc.fuzzy.output_centre[1];
    case ActuatorParamId::FuzzyCentreNS:
      return &cal.asmc.fuzzy.output_centre[2];
    case ActuatorParamId::FuzzyCentreNZ:
      return &cal.asmc.fuzzy.output_centre[3];
    case ActuatorParamId::FuzzyCentrePZ:
      return &cal.asmc.fuzzy.output_centre[4];
    case ActuatorParamId::FuzzyCentrePS:
      return &cal.asmc.fuzzy.output_centre[5];
    case ActuatorParamId::FuzzyCentrePM:
      return &cal.asmc.fuzzy.output_centre[6];
    case ActuatorParamId::FuzzyCentrePB:
      return &cal.asmc.fuzzy.output_centre[7];
    case ActuatorParamId::AsmcWMax:
      return &cal.asmc.w_max_pm_s;
    case ActuatorParamId::AsmcLambdaMax:
      return &cal.asmc.lambda_max_pm;
    case ActuatorParamId::ValveOpeningCurrent:
      return &cal.asmc.valves.opening_current_A;
    case ActuatorParamId::ValveMaxCurrent:
      return &cal.asmc.valves.max_current_A;
    case ActuatorParamId::SyncPiKp:
      return &cal.sync_pi.kp_per_mm;
    case ActuatorParamId::SyncPiKi:
      return &cal.sync_pi.ki_per_mm_s;
    case ActuatorParamId::SyncPiCurrentSpan:
      return &cal.sync_pi.current_span_A;
    case ActuatorParamId::ClutchC1:
      return &cal.clutch.smc.c1_per_s;
    case ActuatorParamId::ClutchC2:
      return &cal.clutch.smc.c2;
    case ActuatorParamId::ClutchLambda:
      return &cal.clutch.smc.law.lambda_pm;
    case ActuatorParamId::ClutchW:
      return &cal.clutch.smc.law.w_pm_s;
    case ActuatorParamId::ClutchRho:
      return &cal.clutch.smc.law.rho;
    case ActuatorParamId::ClutchBoundaryLayer:
      return &cal.clutch.smc.law.boundary_layer;
    case ActuatorParamId::ClutchCurrentSpan:
      return &cal.clutch.smc.current_span_A;
    case ActuatorParamId::ClutchDiffPsi:
      return &cal.clutch.diff.psi;
    case ActuatorParamId::ClutchDiffTheta:
      return &cal.clutch.diff.theta;
    case ActuatorParamId::ClutchHoldCurrent:
      return &cal.clutch.hold_current_A;
    case ActuatorParamId::ClutchMinCurrent:
      return &cal.clutch.min_current_A;
    case ActuatorParamId::ClutchMaxCurrent:
      return &cal.clutch.max_current_A;
    case ActuatorParamId::ClutchSlipKp:
      return &cal.clutch.slip_kp_mm_rpm;
    case ActuatorParamId::ClutchSlipKi:
      return &cal.clutch.slip_ki_mm_rpm_s;
    case ActuatorParamId::ClutchSlipCorrectionLimit:
      return &cal.clutch.slip_correction_limit_mm;
    case ActuatorParamId::ClutchMaxTravel:
      return &cal.clutch.max_travel_mm;
    case ActuatorParamId::PcvCurrentKp:
      return &cal.pcv_current.kp_V_A;
    case ActuatorParamId::PcvCurrentKi:
      return &cal.pcv_current.ki_V_As;
    case ActuatorParamId::PcvCurrentResistanceFf:
      return &cal.pcv_current.resistance_ff_ohm;
    case ActuatorParamId::PcvCurrentInductanceFf:
      return &cal.pcv_current.inductance_ff_H;
    case ActuatorParamId::PcvDitherAmplitude:
      return &cal.pcv_current.dither_amplitude_A;
    case ActuatorParamId::PcvDitherFrequency:
      return &cal.pcv_current.dither_frequency_Hz;
    case ActuatorParamId::PcvCurrentLimit:
      return &cal.pcv_current.current_limit_A;
    case ActuatorParamId::PcvBatteryMin:
      return &cal.pcv_current.battery_min_V;
    case ActuatorParamId::ClutchValveCurrentKp:
      return &cal.clutch_current.kp_V_A;
    case ActuatorParamId::ClutchValveCurrentKi:
      return &cal.clutch_current.ki_V_As;
    case ActuatorParamId::ClutchValveCurrentResistanceFf:
      return &cal.clutch_current.resistance_ff_ohm;
    case ActuatorParamId::ClutchValveCurrentInductanceFf:
      return &cal.clutch_current.inductance_ff_H;
    case ActuatorParamId::ClutchValveDitherAmplitude:
      return &cal.clutch_current.dither_amplitude_A;
    case ActuatorParamId::ClutchValveDitherFrequency:
      return &cal.clutch_current.dither_frequency_Hz;
    case ActuatorParamId::ClutchValveCurrentLimit:
      return &cal.clutch_current.current_limit_A;
    case ActuatorParamId::ClutchValveBatteryMin:
      return &cal.clutch_current.battery_min_V;
  }
  return &cal.trajectory.neutral_mm;  // unreachable for a valid id
}

/// Bits of one parameter in the GA chromosome, eq. 3.18: ceil(log2((max - min)/eps + 1)).
constexpr uint32_t ga_bit_length(float min, float max, float precision) {
  const float levels = ((max - min) / precision) + 1.0F;
  uint32_t bits = 0U;
  float capacity = 1.0F;
  while ((bits < 32U) && (capacity < (levels - 0.001F))) {  // bounded: at most 32 iterations
    capacity *= 2.0F;
    ++bits;
  }
  return bits;
}

constexpr uint32_t ga_bit_length(const ActuatorParamRange& r) { return ga_bit_length(r.min, r.max, r.precision); }

/// The SMC chromosomes of Table 3.2: (c1, c2, lambda, W) of FSMPC, SMPC and SMSC, 49 bits each.
constexpr ActuatorParamId kFsmpcChromosome[4] = {ActuatorParamId::FsmpcC1, ActuatorParamId::FsmpcC2,
                                                 ActuatorParamId::FsmpcLambda, ActuatorParamId::FsmpcW};
constexpr ActuatorParamId kSmpcChromosome[4] = {ActuatorParamId::SmpcC1, ActuatorParamId::SmpcC2,
                                                ActuatorParamId::SmpcLambda, ActuatorParamId::SmpcW};
constexpr ActuatorParamId kSmscChromosome[4] = {ActuatorParamId::SmscC1, ActuatorParamId::SmscC2,
                                                ActuatorParamId::SmscLambda, ActuatorParamId::SmscW};

/// Every float within its range, every rule code 0..7, output centres increasing.
bool actuator_calibration_valid(const ActuatorCalibration& cal);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_ACTUATOR_CALIBRATION_RANGES_HPP
