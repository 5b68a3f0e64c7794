// Sensor model: truth without noise, noise statistics as set (Fig. 3.28 for positions),
// seeded determinism, and each fault kind inside and outside its window.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "amtcal/plant/sensors.hpp"

using namespace amtcal::plant;

namespace {

PlantOutputs some_truth() {
  PlantOutputs t;
  t.gear_position_mm = 20.5;
  t.gate_position_mm = 11.25;
  t.clutch_position_mm = 3.75;
  t.engine_speed_rpm = 1650.0;
  t.input_shaft_speed_rpm = 1640.0;
  t.output_shaft_speed_rpm = 452.0;
  t.accumulator_pressure_bar = 41.5;
  t.pcv1_current_A = 0.9;
  t.pcv2_current_A = 0.1;
  t.clutch_valve_current_A = 1.2;
  t.vehicle_accel_m_s2 = 1.75;
  return t;
}

struct Stats {
  double mean, rms, lag1;
};

Stats stats(const std::vector<double>& e) {
  double sum = 0, sq = 0, lag = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    sum += e[i];
    sq += e[i] * e[i];
    if (i > 0) {
      lag += e[i] * e[i - 1];
    }
  }
  const double n = static_cast<double>(e.size());
  return Stats{sum / n, std::sqrt(sq / n), lag / (n - 1.0) / (sq / n)};
}

constexpr double kDt = 1e-3;

}  // namespace

TEST(Sensors, ZeroNoiseReadingEqualsTheTruth) {
  SensorModel m(7, SensorNoiseParams::noiseless());
  const PlantOutputs t = some_truth();
  for (int i = 0; i < 3; ++i) {
    const SensorReadings r = m.read(t, 13.8, i * kDt);
    EXPECT_EQ(r.gear_position_mm, t.gear_position_mm);
    EXPECT_EQ(r.gate_position_mm, t.gate_position_mm);
    EXPECT_EQ(r.clutch_position_mm, t.clutch_position_mm);
    EXPECT_EQ(r.engine_speed_rpm, t.engine_speed_rpm);
    EXPECT_EQ(r.input_shaft_speed_rpm, t.input_shaft_speed_rpm);
    EXPECT_EQ(r.output_shaft_speed_rpm, t.output_shaft_speed_rpm);
    EXPECT_EQ(r.accumulator_pressure_bar, t.accumulator_pressure_bar);
    EXPECT_EQ(r.pcv1_current_A, t.pcv1_current_A);
    EXPECT_EQ(r.pcv2_current_A, t.pcv2_current_A);
    EXPECT_EQ(r.clutch_valve_current_A, t.clutch_valve_current_A);
    EXPECT_EQ(r.battery_voltage_V, 13.8);
    EXPECT_EQ(r.longitudinal_accel_m_s2, t.vehicle_accel_m_s2);
  }
}

TEST(Sensors, PositionNoiseIsFig328InVoltsAfterA20HzLowPass) {
  SensorModel m(2024);
  const PlantOutputs t = some_truth();
  std::vector<double> volts, speed;
  for (int i = 0; i < 20000; ++i) {
    const SensorReadings r = m.read(t, 13.8, i * kDt);
    volts.push_back((r.gear_position_mm - t.gear_position_mm) / kPositionSensorGain_mm_per_V);
    speed.push_back(r.engine_speed_rpm - t.engine_speed_rpm);
  }
  const Stats v = stats(volts);
  // 20 s of a process with an 8 ms correlation time: ~1250 independent samples, RMS within ±8 % (4σ).
  EXPECT_NEAR(v.rms, 0.0061, 0.08 * 0.0061);
  EXPECT_NEAR(v.mean, 0.0, 0.15 * 0.0061);
  // First-order 20 Hz colouring: correlation over one 1 ms read = exp(−2π·20 Hz·1 ms) = 0.882.
  EXPECT_NEAR(v.lag1, std::exp(-2.0 * 3.14159265358979323846 * 20.0 * kDt), 0.03);
  // A white channel: speed, 2 1/min RMS, uncorrelated from read to read.
  const Stats s = stats(speed);
  EXPECT_NEAR(s.rms, 2.0, 0.05 * 2.0);
  EXPECT_NEAR(s.lag1, 0.0, 0.05);
}

TEST(Sensors, NoiseRmsFollowsTheSetting) {
  SensorNoiseParams p = SensorNoiseParams::noiseless();
  p.channel[static_cast<std::size_t>(SensorChannel::AccumulatorPressure)] = ChannelNoise{0.4, 0.0};
  p.channel[static_cast<std::size_t>(SensorChannel::ClutchPosition)] = ChannelNoise{0.25, 50.0};
  SensorModel m(99, p);
  const PlantOutputs t = some_truth();
  std::vector<double> pressure, clutch;
  for (int i = 0; i < 20000; ++i) {
    const SensorReadings r = m.read(t, 13.8, i * kDt);
    pressure.push_back(r.accumulator_pressure_bar - t.accumulator_pressure_bar);
    clutch.push_back(r.clutch_position_mm - t.clutch_position_mm);
    EXPECT_EQ(r.gear_position_mm, t.gear_position_mm);  // other channels stay clean
  }
  EXPECT_NEAR(stats(pressure).rms, 0.4, 0.05 * 0.4);
  EXPECT_NEAR(stats(clutch).rms, 0.25, 0.08 * 0.25);
}

TEST(Sensors, SameSeedGivesIdenticalReadingsDifferentSeedsDiffer) {
  SensorModel a(42), b(42), c(43);
  const PlantOutputs t = some_truth();
  int differ = 0;
  for (int i = 0; i < 200; ++i) {
    const SensorReadings ra = a.read(t, 13.8, i * kDt);
    const SensorReadings rb = b.read(t, 13.8, i * kDt);
    const SensorReadings rc = c.read(t, 13.8, i * kDt);
    EXPECT_EQ(ra.gear_position_mm, rb.gear_position_mm);
    EXPECT_EQ(ra.engine_speed_rpm, rb.engine_speed_rpm);
    EXPECT_EQ(ra.longitudinal_accel_m_s2, rb.longitudinal_accel_m_s2);
    differ += (ra.gear_position_mm != rc.gear_position_mm) ? 1 : 0;
  }
  EXPECT_EQ(differ, 200);
  // A copy is a snapshot: it continues exactly like the original.
  SensorModel snapshot = a;
  for (int i = 200; i < 210; ++i) {
    EXPECT_EQ(a.read(t, 13.8, i * kDt).gear_position_mm, snapshot.read(t, 13.8, i * kDt).gear_position_mm);
  }
}

TEST(Sensors, FaultOnOneChannelLeavesTheOthersNoiseUntouched) {
  SensorModel clean(5), faulty(5);
  faulty.add_fault(SensorFault{SensorFault::Kind::Noise, SensorChannel::EngineSpeed, 0.0, 1.0, 50.0});
  const PlantOutputs t = some_truth();
  for (int i = 0; i < 100; ++i) {
    const SensorReadings a = clean.read(t, 13.8, i * kDt);
    const SensorReadings b = faulty.read(t, 13.8, i * kDt);
    EXPECT_EQ(a.gear_position_mm, b.gear_position_mm);
    EXPECT_EQ(a.input_shaft_speed_rpm, b.input_shaft_speed_rpm);
    EXPECT_NE(a.engine_speed_rpm, b.engine_speed_rpm);
  }
}

TEST(Sensors, EachFaultActsOnlyInItsWindow) {
  SensorModel m(1, SensorNoiseParams::noiseless());
  m.add_fault(SensorFault{SensorFault::Kind::Offset, SensorChannel::GearPosition, 0.10, 0.20, 1.5});
  m.add_fault(SensorFault{SensorFault::Kind::Stuck, SensorChannel::ClutchPosition, 0.10, 0.20, 0.0});
  m.add_fault(SensorFault{SensorFault::Kind::Noise, SensorChannel::AccumulatorPressure, 0.10, 0.30, 2.0});
  m.add_fault(SensorFault{SensorFault::Kind::Dropout, SensorChannel::OutputShaftSpeed, 0.15, 0.25, 0.0});
  m.add_fault(SensorFault{SensorFault::Kind::None, SensorChannel::EngineSpeed, 0.0, 1.0, 99.0});
  PlantOutputs t = some_truth();
  double clutch_before_window = 0.0;
  std::vector<double> pressure_error;
  for (int i = 0; i < 400; ++i) {
    const double time = i * kDt;
    t.clutch_position_mm = 1.0 + 10.0 * time;  // a moving truth, so "stuck" is visible
    const SensorReadings r = m.read(t, 13.8, time);
    const bool offset_on = time >= 0.10 && time < 0.20;
    EXPECT_DOUBLE_EQ(r.gear_position_mm, t.gear_position_mm + (offset_on ? 1.5 : 0.0)) << time;
    if (time < 0.10) {
      clutch_before_window = r.clutch_position_mm;
      EXPECT_EQ(r.clutch_position_mm, t.clutch_position_mm);
    } else if (time < 0.20) {
      EXPECT_EQ(r.clutch_position_mm, clutch_before_window) << time;
    } else {
      EXPECT_EQ(r.clutch_position_mm, t.clutch_position_mm) << time;
    }
    if (time >= 0.10 && time < 0.30) {
      pressure_error.push_back(r.accumulator_pressure_bar - t.accumulator_pressure_bar);
    } else {
      EXPECT_EQ(r.accumulator_pressure_bar, t.accumulator_pressure_bar) << time;
    }
    if (time >= 0.15 && time < 0.25) {
      EXPECT_TRUE(std::isnan(r.output_shaft_speed_rpm)) << time;
    } else {
      EXPECT_EQ(r.output_shaft_speed_rpm, t.output_shaft_speed_rpm) << time;
    }
    EXPECT_EQ(r.engine_speed_rpm, t.engine_speed_rpm);
  }
  EXPECT_NEAR(clutch_before_window, 1.0 + 10.0 * 0.099, 1e-12);
  ASSERT_EQ(pressure_error.size(), 200U);
  // 200 white samples: RMS within ±20 % (about 4σ).
  EXPECT_NEAR(stats(pressure_error).rms, 2.0, 0.4);
}

TEST(Sensors, RejectsMalformedFaults) {
  SensorModel m(1);
  EXPECT_THROW(m.add_fault(SensorFault{SensorFault::Kind::Offset, SensorChannel::GearPosition, 0.2, 0.1, 1.0}),
               std::invalid_argument);
  EXPECT_THROW(m.add_fault(SensorFault{SensorFault::Kind::Offset, SensorChannel::GearPosition, 0.1, 0.1, 1.0}),
               std::invalid_argument);
  EXPECT_THROW(m.add_fault(SensorFault{SensorFault::Kind::Offset, SensorChannel::GearPosition, 0.0, 1.0, std::nan("")}),
               std::invalid_argument);
  EXPECT_TRUE(m.faults().empty());
}
