// Sensor model: turns the plant's physical truth into what the TCU's sensors report — band-limited
// noise per channel (gear position noise as measured in thesis Fig. 3.28: 0.0061 V RMS after a 20 Hz
// low-pass) and injectable faults (stuck, offset, extra noise, dropout) in a time window.
// Deterministic for a given seed: every random number comes from generators the model owns, seeded
// explicitly (std::mt19937_64 via std::seed_seq, both fully specified by the C++ standard, and a
// Box-Muller transform written here). Copyable: a copy is a snapshot, including the generators.
#ifndef AMTCAL_PLANT_SENSORS_HPP
#define AMTCAL_PLANT_SENSORS_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "amtcal/plant/plant_io.hpp"

namespace amtcal::plant {

/// The channels of SensorReadings, in its field order.
enum class SensorChannel : std::uint8_t {
  GearPosition = 0,
  GatePosition,
  ClutchPosition,
  EngineSpeed,
  InputShaftSpeed,
  OutputShaftSpeed,
  AccumulatorPressure,
  Pcv1Current,
  Pcv2Current,
  ClutchValveCurrent,
  BatteryVoltage,
  LongitudinalAccel,
};
constexpr std::size_t kSensorChannelCount = 12;

/// Position sensors (gear, gate, clutch): output voltage per mm. Assumed: a 0-5 V sensor over a 40 mm
/// span, i.e. 8 mm/V (the thesis converts Fig. 3.28's volts to mm without giving the gain).
constexpr double kPositionSensorGain_mm_per_V = 8.0;
/// Fig. 3.28: gear position noise measured in the vehicle after a 20 Hz anti-aliasing low-pass.
constexpr double kPositionNoise_V_rms = 0.0061;
constexpr double kPositionNoiseBandwidth_Hz = 20.0;

/// Noise of one channel: zero-mean Gaussian with this RMS (in the channel's unit), first-order
/// low-pass coloured with this bandwidth (an Ornstein-Uhlenbeck process, exact for any read
/// interval); bandwidth <= 0 means white (a new independent sample every read).
struct ChannelNoise {
  double rms = 0.0;
  double bandwidth_Hz = 0.0;
};

struct SensorNoiseParams {
  std::array<ChannelNoise, kSensorChannelCount> channel = defaults();

  /// Defaults: positions per Fig. 3.28 (0.0061 V · 8 mm/V = 0.0488 mm RMS, 20 Hz); the others are
  /// assumed typical values (docs/model/characteristics.md): speeds 2 1/min, pressure 0.05 bar,
  /// currents 5 mA, battery 0.02 V, acceleration 0.02 m/s², all white.
  static std::array<ChannelNoise, kSensorChannelCount> defaults();
  /// Every channel noise-free.
  static SensorNoiseParams noiseless();
};

struct SensorFault {
  enum class Kind : std::uint8_t {
    None = 0,  ///< no effect
    Stuck,     ///< reading frozen at the last value reported before the window (or the first one inside it)
    Offset,    ///< `value` added to the reading
    Noise,     ///< extra white Gaussian noise of RMS `value`
    Dropout,   ///< no signal: the reading is NaN (the TCU's input conditioning must catch it)
  };
  Kind kind = Kind::None;
  SensorChannel channel = SensorChannel::GearPosition;
  double start_time_s = 0.0;                                    ///< active from here (inclusive) ...
  double end_time_s = std::numeric_limits<double>::infinity();  ///< ... until here (exclusive)
  double value = 0.0;                                           ///< see Kind
};

class SensorModel {
 public:
  explicit SensorModel(std::uint64_t seed, const SensorNoiseParams& noise = SensorNoiseParams{});

  /// Adds a fault; throws std::invalid_argument for an empty or reversed window or a non-finite value.
  void add_fault(const SensorFault& fault);
  void clear_faults();
  const std::vector<SensorFault>& faults() const { return faults_; }
  const SensorNoiseParams& noise() const { return noise_; }

  /// Readings at time_s of the truth (battery voltage passed separately: it is not plant output).
  /// Call with non-decreasing times; coloured noise advances by the elapsed time, a repeated time
  /// keeps its coloured part.
  SensorReadings read(const PlantOutputs& truth, double battery_voltage_V, double time_s);

 private:
  double gaussian(std::mt19937_64& engine);

  SensorNoiseParams noise_;
  std::array<std::mt19937_64, kSensorChannelCount> noise_engine_;  ///< base noise, one per channel
  std::array<std::mt19937_64, kSensorChannelCount> fault_engine_;  ///< fault noise, one per channel
  std::array<double, kSensorChannelCount> coloured_{};             ///< OU state per channel
  std::array<double, kSensorChannelCount> last_reported_{};
  bool has_read_ = false;
  double last_time_s_ = 0.0;
  std::vector<SensorFault> faults_;
  std::vector<double> stuck_value_;  ///< per fault: held value once a Stuck fault has become active
  std::vector<bool> stuck_captured_;
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_SENSORS_HPP
