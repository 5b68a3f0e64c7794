// Sensor noise and fault injection. See sensors.hpp and docs/model/characteristics.md.
#include "amtcal/plant/sensors.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "amtcal/plant/constants.hpp"

namespace amtcal::plant {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

constexpr std::array<double SensorReadings::*, kSensorChannelCount> kReadingField = {
    &SensorReadings::gear_position_mm,         &SensorReadings::gate_position_mm,
    &SensorReadings::clutch_position_mm,       &SensorReadings::engine_speed_rpm,
    &SensorReadings::input_shaft_speed_rpm,    &SensorReadings::output_shaft_speed_rpm,
    &SensorReadings::accumulator_pressure_bar, &SensorReadings::pcv1_current_A,
    &SensorReadings::pcv2_current_A,           &SensorReadings::clutch_valve_current_A,
    &SensorReadings::battery_voltage_V,        &SensorReadings::longitudinal_accel_m_s2,
};

double truth_of(const PlantOutputs& t, double battery_voltage_V, std::size_t channel) {
  switch (static_cast<SensorChannel>(channel)) {
    case SensorChannel::GearPosition:
      return t.gear_position_mm;
    case SensorChannel::GatePosition:
      return t.gate_position_mm;
    case SensorChannel::ClutchPosition:
      return t.clutch_position_mm;
    case SensorChannel::EngineSpeed:
      return t.engine_speed_rpm;
    case SensorChannel::InputShaftSpeed:
      return t.input_shaft_speed_rpm;
    case SensorChannel::OutputShaftSpeed:
      return t.output_shaft_speed_rpm;
    case SensorChannel::AccumulatorPressure:
      return t.accumulator_pressure_bar;
    case SensorChannel::Pcv1Current:
      return t.pcv1_current_A;
    case SensorChannel::Pcv2Current:
      return t.pcv2_current_A;
    case SensorChannel::ClutchValveCurrent:
      return t.clutch_valve_current_A;
    case SensorChannel::BatteryVoltage:
      return battery_voltage_V;
    case SensorChannel::LongitudinalAccel:
      return t.vehicle_accel_m_s2;
  }
  return 0.0;
}

bool active(const SensorFault& f, double time_s) { return time_s >= f.start_time_s && time_s < f.end_time_s; }

}  // namespace

std::array<ChannelNoise, kSensorChannelCount> SensorNoiseParams::defaults() {
  const ChannelNoise position{kPositionNoise_V_rms * kPositionSensorGain_mm_per_V, kPositionNoiseBandwidth_Hz};
  const ChannelNoise speed{2.0, 0.0};
  return {position,
          position,
          position,
          speed,
          speed,
          speed,
          ChannelNoise{0.05, 0.0},
          ChannelNoise{0.005, 0.0},
          ChannelNoise{0.005, 0.0},
          ChannelNoise{0.005, 0.0},
          ChannelNoise{0.02, 0.0},
          ChannelNoise{0.02, 0.0}};
}

SensorNoiseParams SensorNoiseParams::noiseless() {
  SensorNoiseParams p;
  p.channel.fill(ChannelNoise{});
  return p;
}

SensorModel::SensorModel(std::uint64_t seed, const SensorNoiseParams& noise) : noise_(noise) {
  const auto lo = static_cast<std::uint32_t>(seed & 0xFFFFFFFFU);
  const auto hi = static_cast<std::uint32_t>(seed >> 32U);
  for (std::size_t c = 0; c < kSensorChannelCount; ++c) {
    // Independent streams per channel and purpose, all derived from the one seed.
    std::seed_seq base{lo, hi, static_cast<std::uint32_t>(c), 0U};
    std::seed_seq fault{lo, hi, static_cast<std::uint32_t>(c), 1U};
    noise_engine_[c].seed(base);
    fault_engine_[c].seed(fault);
  }
}

void SensorModel::add_fault(const SensorFault& fault) {
  if (!(fault.end_time_s > fault.start_time_s) || std::isnan(fault.start_time_s)) {
    throw std::invalid_argument("sensor fault: end_time_s (" + std::to_string(fault.end_time_s) +
                                ") must be after start_time_s (" + std::to_string(fault.start_time_s) + ")");
  }
  if (!std::isfinite(fault.value)) {
    throw std::invalid_argument("sensor fault: value must be finite");
  }
  if (static_cast<std::size_t>(fault.channel) >= kSensorChannelCount) {
    throw std::invalid_argument("sensor fault: unknown channel");
  }
  faults_.push_back(fault);
  stuck_value_.push_back(0.0);
  stuck_captured_.push_back(false);
}

void SensorModel::clear_faults() {
  faults_.clear();
  stuck_value_.clear();
  stuck_captured_.clear();
}

double SensorModel::gaussian(std::mt19937_64& engine) {
  // Box-Muller with 53-bit uniforms; u1 in (0, 1] so the logarithm is finite.
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(engine() >> 11U) + 1.0) * kScale;
  const double u2 = static_cast<double>(engine() >> 11U) * kScale;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

SensorReadings SensorModel::read(const PlantOutputs& truth, double battery_voltage_V, double time_s) {
  const double dt = has_read_ ? time_s - last_time_s_ : 0.0;
  SensorReadings out;
  for (std::size_t c = 0; c < kSensorChannelCount; ++c) {
    const ChannelNoise& n = noise_.channel[c];
    double noise = 0.0;
    if (n.rms > 0.0) {
      if (n.bandwidth_Hz > 0.0) {
        // Ornstein-Uhlenbeck: first-order low-pass of white noise, stationary RMS n.rms, exact update.
        if (!has_read_) {
          coloured_[c] = n.rms * gaussian(noise_engine_[c]);
        } else if (dt > 0.0) {
          const double a = std::exp(-kTwoPi * n.bandwidth_Hz * dt);
          coloured_[c] = a * coloured_[c] + n.rms * std::sqrt(1.0 - a * a) * gaussian(noise_engine_[c]);
        }
        noise = coloured_[c];
      } else {
        noise = n.rms * gaussian(noise_engine_[c]);
      }
    }
    out.*kReadingField[c] = truth_of(truth, battery_voltage_V, c) + noise;
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const SensorFault& f = faults_[i];
    if (!active(f, time_s)) {
      continue;
    }
    const auto c = static_cast<std::size_t>(f.channel);
    double& value = out.*kReadingField[c];
    switch (f.kind) {
      case SensorFault::Kind::None:
        break;
      case SensorFault::Kind::Offset:
        value += f.value;
        break;
      case SensorFault::Kind::Noise:
        value += f.value * gaussian(fault_engine_[c]);
        break;
      case SensorFault::Kind::Stuck:
        if (!stuck_captured_[i]) {
          stuck_value_[i] = has_read_ ? last_reported_[c] : value;
          stuck_captured_[i] = true;
        }
        value = stuck_value_[i];
        break;
      case SensorFault::Kind::Dropout:
        value = std::numeric_limits<double>::quiet_NaN();
        break;
    }
  }
  for (std::size_t c = 0; c < kSensorChannelCount; ++c) {
    last_reported_[c] = out.*kReadingField[c];
  }
  has_read_ = true;
  last_time_s_ = time_s;
  return out;
}

}  // namespace amtcal::plant
