// Numbers the plant's components share, defined once.
#ifndef AMTCAL_PLANT_CONSTANTS_HPP
#define AMTCAL_PLANT_CONSTANTS_HPP

namespace amtcal::plant {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kRadPerSecPerRpm = kPi / 30.0;
inline constexpr double kRpmPerRadS = 30.0 / kPi;

/// The step the plant is advanced with: the TCU's 1 ms, inputs held over it (zero-order hold).
/// Plant::advance() takes any step up to SolverParams::max_advance_s; this one is what the seat
/// filter starts settled for and what the SiL, the bus node and the benchmarks use.
inline constexpr double kStep_s = 1e-3;

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_CONSTANTS_HPP
