// Shift strategy against engine speeds computed here from the gear ratios (thesis Table 2.1,
// final drive 3.33, tyre radius 0.279 m) rather than against the tables themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "amtcal/tcu/shift_strategy.hpp"

using namespace amtcal::tcu;

namespace {

constexpr double kRatio[6] = {0.0, 3.455, 1.955, 1.182, 0.813, 0.642};

/// Engine speed [1/min] in gear g at v [km/h], from first principles.
double rpm(int g, double v_kmh) {
  const double wheel_rpm = (v_kmh / 3.6) / 0.279 * 60.0 / (2.0 * M_PI);
  return wheel_rpm * 3.33 * kRatio[g];
}

/// Vehicle speed at which gear g turns the engine at n [1/min].
double kmh_at(int g, double n_rpm) { return n_rpm / rpm(g, 1.0); }

int num(Gear g) { return static_cast<int>(g); }

/// A vehicle test double whose engaged gear follows the target after one step.
struct Car {
  ShiftStrategyParams params = default_shift_strategy_params();
  ShiftStrategyState state{};
  ShiftStrategyInputs in{};
  ShiftStrategyOutput out{};
  std::vector<Gear> history;
  explicit Car(Gear start, DrivingMode mode = DrivingMode::Middle) {
    shift_strategy_init(state);
    in = ShiftStrategyInputs{0.0F, 0.0F, 0.0F, true, SelectorLever::Drive, mode, false, false, start, false, true};
    // Start with the dwell time elapsed.
    state.ms_since_gear_change = 0xFFFF;
    state.last_current_gear = start;
  }
  void step() {
    out = shift_strategy_step(state, params, in);
    if (out.target_gear != in.current_gear) {
      history.push_back(out.target_gear);
      in.current_gear = out.target_gear;
    }
  }
  void run(int ms) {
    for (int k = 0; k < ms; ++k) {
      step();
    }
  }
};

const double kUpRpm[3][6] = {
    {1600, 1700, 2000, 2500, 3200, 4000}, {1800, 2000, 2400, 3000, 3800, 4800}, {2200, 2500, 3000, 3800, 4800, 5800}};
const double kDownRpm[3][6] = {
    {1200, 1300, 1500, 1900, 2500, 3200}, {1400, 1500, 1800, 2300, 3000, 3800}, {1700, 1900, 2300, 2900, 3700, 4600}};
const float kPedals[6] = {0.0F, 20.0F, 40.0F, 60.0F, 80.0F, 100.0F};

}  // namespace

TEST(ShiftStrategy, UpshiftLinesPerModeAtTheirEngineSpeeds) {
  // Accelerating slowly at constant pedal, each upshift happens where the old gear turns the
  // engine at the mode's target speed (0.2 km/h tolerance: table rounding + the ramp).
  for (int mode = 0; mode < 3; ++mode) {
    for (int p = 0; p < 5; ++p) {  // 100 % is kick-down
      Car car(Gear::First, static_cast<DrivingMode>(mode));
      car.in.accelerator_pedal_pct = kPedals[p];
      std::vector<double> shift_speeds;
      for (double v = 5.0; v < 200.0; v += 0.004) {  // 4 km/h per s
        car.in.vehicle_speed_kmh = static_cast<float>(v);
        const Gear before = car.in.current_gear;
        car.step();
        if (car.in.current_gear != before) {
          EXPECT_EQ(num(car.in.current_gear), num(before) + 1);
          shift_speeds.push_back(v);
        }
      }
      SCOPED_TRACE(testing::Message() << "mode " << mode << " pedal " << kPedals[p]);
      for (size_t k = 0; k < shift_speeds.size(); ++k) {
        const int from = static_cast<int>(k) + 1;
        EXPECT_NEAR(shift_speeds[k], kmh_at(from, kUpRpm[mode][p]), 0.2) << from << "->" << from + 1;
      }
      // All four upshifts happen below 200 km/h except where the 5th-gear line is beyond it.
      EXPECT_EQ(shift_speeds.size(), kmh_at(4, kUpRpm[mode][p]) < 200.0 ? 4U : 3U);
    }
  }
}

TEST(ShiftStrategy, SportShiftsLaterThanMiddleLaterThanComfort) {
  const ShiftStrategyParams p = default_shift_strategy_params();
  for (uint32_t pair = 0; pair < kShiftLinePairs; ++pair) {
    for (uint32_t i = 0; i < kShiftLinePoints; ++i) {
      EXPECT_LT(p.upshift_kmh[0][pair][i], p.upshift_kmh[1][pair][i]);
      EXPECT_LT(p.upshift_kmh[1][pair][i], p.upshift_kmh[2][pair][i]);
      EXPECT_LT(p.downshift_kmh[0][pair][i], p.downshift_kmh[1][pair][i]);
      EXPECT_LT(p.downshift_kmh[1][pair][i], p.downshift_kmh[2][pair][i]);
      // Hysteresis: the downshift into gear pair+1 lies below the upshift out of it, by at
      // least 2 km/h, for every mode and pedal breakpoint.
      for (uint32_t m = 0; m < 3; ++m) {
        EXPECT_LT(p.downshift_kmh[m][pair][i] + 2.0F, p.upshift_kmh[m][pair][i]);
        // After the upshift at the line, the new gear's engine speed stays above the
        // under-speed limit (no upshift into lugging).
        EXPECT_GE(rpm(static_cast<int>(pair) + 2, p.upshift_kmh[m][pair][i]), p.min_engine_speed_rpm);
      }
    }
  }
}

TEST(ShiftStrategy, DownshiftLinesWhileCoastingDown) {
  for (int mode = 0; mode < 3; ++mode) {
    Car car(Gear::Fifth, static_cast<DrivingMode>(mode));
    car.in.accelerator_pedal_pct = 0.0F;
    car.in.engine_torque_Nm = -15.0F;
    std::vector<double> speeds;
    for (double v = 160.0; v > 2.0; v -= 0.004) {  // 4 km/h per s
      car.in.vehicle_speed_kmh = static_cast<float>(v);
      const Gear before = car.in.current_gear;
      car.step();
      if (car.in.current_gear != before) {
        EXPECT_EQ(num(car.in.current_gear), num(before) - 1);
        EXPECT_EQ(car.out.kind, ShiftKind::OverrunDownshift);
        speeds.push_back(v);
      }
    }
    ASSERT_EQ(speeds.size(), 4U) << "5->4->3->2->1";
    for (size_t k = 0; k < speeds.size(); ++k) {
      const int to = 4 - static_cast<int>(k);
      // Downshift where the new gear will turn the engine at the mode's downshift speed.
      EXPECT_NEAR(speeds[k], kmh_at(to, kDownRpm[mode][0]), 0.2) << "mode " << mode << " into " << to;
    }
  }
}

TEST(ShiftStrategy, NoHuntingAtConstantSpeedOnTheLine) {
  // Exactly on the middle-mode 2->3 line at 40 % pedal, with +-0.3 km/h speed noise, for 20 s:
  // one upshift, then no downshift (the downshift line is far below), never back and forth.
  Car car(Gear::Second);
  car.in.accelerator_pedal_pct = 40.0F;
  const double line = kmh_at(2, 2400.0);
  for (int ms = 0; ms < 20000; ++ms) {
    car.in.vehicle_speed_kmh = static_cast<float>(line + 0.3 * std::sin(ms * 0.01));
    car.step();
  }
  ASSERT_EQ(car.history.size(), 1U);
  EXPECT_EQ(car.history[0], Gear::Third);
}

TEST(ShiftStrategy, DwellTimeBlocksAnImmediateCounterShift) {
  // Tip-out right after an upshift would allow a downshift by the lines once the pedal
  // goes to 80 %; it must wait for min_dwell_ms.
  Car car(Gear::Second);
  car.in.accelerator_pedal_pct = 40.0F;
  car.in.vehicle_speed_kmh = static_cast<float>(kmh_at(2, 2400.0) + 1.0);
  car.step();
  ASSERT_EQ(car.in.current_gear, Gear::Third);
  car.in.accelerator_pedal_pct = 80.0F;  // 3->2 down line at 80 %: 48.5 km/h > present ~39.8
  int downshift_at = -1;
  for (int ms = 1; ms <= 2000 && downshift_at < 0; ++ms) {
    car.step();
    if (car.in.current_gear == Gear::Second) {
      downshift_at = ms;
    }
  }
  // The strategy sees the new gear from step 1 on; min_dwell_ms later it may shift again.
  EXPECT_EQ(downshift_at, static_cast<int>(car.params.min_dwell_ms) + 1);
}

TEST(ShiftStrategy, KickDownJumpsToTheLowestGearBelowItsSpeed) {
  for (double v : {40.0, 60.0, 80.0, 110.0}) {
    Car car(Gear::Fifth);
    car.in.vehicle_speed_kmh = static_cast<float>(v);
    car.in.accelerator_pedal_pct = 100.0F;  // from 5th straight to full pedal
    car.in.engine_torque_Nm = 120.0F;
    car.step();
    EXPECT_TRUE(car.out.kickdown_active);
    int expected = 5;
    for (int g = 1; g <= 4; ++g) {
      if (rpm(g, v) <= 5500.0) {
        expected = g;
        break;
      }
    }
    EXPECT_EQ(num(car.in.current_gear), expected) << v << " km/h";
    if (expected != 5) {
      EXPECT_EQ(car.out.kind, ShiftKind::PowerDownshift);
    }
    EXPECT_LE(rpm(num(car.in.current_gear), v), 6000.0);
  }
  // Held at full pedal the car upshifts at 5800 1/min.
  Car car(Gear::Third);
  car.in.vehicle_speed_kmh = 60.0F;
  car.in.accelerator_pedal_pct = 100.0F;
  car.step();
  ASSERT_EQ(car.in.current_gear, Gear::Second);  // 1st would be 6563 1/min; 2nd 3714
  car.run(1000);
  double upshift_v = 0.0;
  for (double v = 60.0; v < 120.0 && upshift_v == 0.0; v += 0.01) {
    car.in.vehicle_speed_kmh = static_cast<float>(v);
    car.step();
    if (car.in.current_gear == Gear::Third) {
      upshift_v = v;
    }
  }
  EXPECT_NEAR(upshift_v, kmh_at(2, 5800.0), 0.1);
}

TEST(ShiftStrategy, ManualDownshiftRefusedWhenItWouldOverRev) {
  Car car(Gear::Third);
  car.in.lever = SelectorLever::Manual;
  car.in.vehicle_speed_kmh = 100.0F;  // 2nd would be rpm(2,100) = 6190 > 6000
  ASSERT_GT(rpm(2, 100.0), 6000.0);
  car.in.tip_down = true;
  car.step();
  EXPECT_EQ(car.in.current_gear, Gear::Third);
  EXPECT_TRUE(car.out.manual_request_refused);
  car.in.tip_down = false;
  car.step();
  // At 90 km/h 2nd turns 5571 1/min: accepted.
  car.in.vehicle_speed_kmh = 90.0F;
  car.in.tip_down = true;
  car.step();
  EXPECT_EQ(car.in.current_gear, Gear::Second);
  EXPECT_FALSE(car.out.manual_request_refused);
  // Holding the tip is one request, not many.
  car.run(2000);
  EXPECT_EQ(car.in.current_gear, Gear::Second);
}

TEST(ShiftStrategy, ManualUpshiftRefusedWhenItWouldLug) {
  Car car(Gear::First);
  car.in.lever = SelectorLever::Manual;
  car.in.vehicle_speed_kmh = 12.0F;  // 2nd: 743 1/min < 850
  car.in.tip_up = true;
  car.step();
  EXPECT_EQ(car.in.current_gear, Gear::First);
  EXPECT_TRUE(car.out.manual_request_refused);
  car.in.tip_up = false;
  car.step();
  car.in.vehicle_speed_kmh = 20.0F;  // 2nd: 1238 1/min
  car.in.tip_up = true;
  car.step();
  EXPECT_EQ(car.in.current_gear, Gear::Second);
}

TEST(ShiftStrategy, AutomaticDownshiftNeverOverRevsAndOverSpeedForcesUpshift) {
  // Full-load tip-in at 110 km/h in 3rd: 2nd would be 6800 1/min, so no downshift.
  Car car(Gear::Third, DrivingMode::Sport);
  car.in.vehicle_speed_kmh = 110.0F;
  car.in.accelerator_pedal_pct = 100.0F;
  car.run(3000);
  for (const Gear g : car.history) {
    EXPECT_LE(rpm(num(g), 110.0), 6000.0);
  }
  // Over-speed in the current gear (e.g. downhill in manual): upshift even though shifting
  // is not permitted.
  Car inhibited(Gear::Second);
  inhibited.in.lever = SelectorLever::Manual;
  inhibited.in.shift_permitted = false;
  inhibited.in.vehicle_speed_kmh = 100.0F;  // 6190 1/min in 2nd
  inhibited.step();
  EXPECT_EQ(inhibited.in.current_gear, Gear::Third);
  EXPECT_TRUE(inhibited.out.overspeed_upshift);
}

TEST(ShiftStrategy, ShiftNotPermittedHoldsTheGear) {
  Car car(Gear::Second);
  car.in.shift_permitted = false;
  car.in.accelerator_pedal_pct = 20.0F;
  car.in.vehicle_speed_kmh = 60.0F;  // far beyond the 2->3 line, 3714 1/min in 2nd
  car.run(3000);
  EXPECT_TRUE(car.history.empty());
}

TEST(ShiftStrategy, ShiftKinds) {
  EXPECT_EQ(shift_kind_of(Gear::First, Gear::Second, true), ShiftKind::PowerUpshift);
  EXPECT_EQ(shift_kind_of(Gear::First, Gear::Second, false), ShiftKind::OverrunUpshift);
  EXPECT_EQ(shift_kind_of(Gear::Fourth, Gear::Second, true), ShiftKind::PowerDownshift);
  EXPECT_EQ(shift_kind_of(Gear::Fourth, Gear::Third, false), ShiftKind::OverrunDownshift);
  EXPECT_EQ(shift_kind_of(Gear::Neutral, Gear::First, true), ShiftKind::None);
  EXPECT_EQ(shift_kind_of(Gear::Third, Gear::Third, true), ShiftKind::None);
  EXPECT_EQ(shift_kind_of(Gear::First, Gear::Reverse, true), ShiftKind::None);
  // From the step: torque decides power/overrun; without a valid torque the pedal does.
  ShiftStrategyParams p = default_shift_strategy_params();
  ShiftStrategyState st{};
  shift_strategy_init(st);
  st.last_current_gear = Gear::First;
  st.ms_since_gear_change = 5000;
  ShiftStrategyInputs in{20.0F, 10.0F,       60.0F, true, SelectorLever::Drive, DrivingMode::Comfort, false,
                         false, Gear::First, false, true};
  EXPECT_EQ(shift_strategy_step(st, p, in).kind, ShiftKind::PowerUpshift);
  in.engine_torque_valid = false;
  in.accelerator_pedal_pct = 0.0F;
  st.target_gear = Gear::First;
  EXPECT_EQ(shift_strategy_step(st, p, in).kind, ShiftKind::OverrunUpshift);
}

TEST(ShiftStrategy, LeverNeutralReverseAndLaunch) {
  Car car(Gear::Neutral);
  car.in.lever = SelectorLever::Neutral;
  car.step();
  EXPECT_EQ(car.out.target_gear, Gear::Neutral);
  car.in.lever = SelectorLever::Drive;
  car.step();
  EXPECT_EQ(car.in.current_gear, Gear::First) << "launch in 1st";
  car.in.lever = SelectorLever::Reverse;
  car.in.vehicle_speed_kmh = 10.0F;  // rolling forward: no reverse
  car.step();
  EXPECT_EQ(car.out.target_gear, Gear::Neutral);
  car.in.vehicle_speed_kmh = 0.5F;
  car.step();
  EXPECT_EQ(car.out.target_gear, Gear::Reverse);
  // Rolling in neutral at 70 km/h, lever to D: engage the gear the lines give (middle, 0 %:
  // first gear whose up line is not reached: 1-2 16.5, 2-3 29.1, 3-4 48.1, 4-5 69.9 -> 5th).
  Car rolling(Gear::Neutral);
  rolling.in.vehicle_speed_kmh = 70.0F;
  rolling.step();
  EXPECT_EQ(rolling.in.current_gear, Gear::Fifth);
}

TEST(ShiftStrategy, TargetFrozenWhileShifting) {
  Car car(Gear::Second);
  car.in.vehicle_speed_kmh = 60.0F;
  car.in.shift_in_progress = true;
  car.state.target_gear = Gear::Third;
  car.step();
  EXPECT_EQ(car.out.target_gear, Gear::Third);
  car.in.vehicle_speed_kmh = 5.0F;  // would call for 1st
  car.in.current_gear = Gear::Second;
  car.step();
  EXPECT_EQ(car.out.target_gear, Gear::Third);
}

TEST(ShiftStrategy, NonFiniteInputsAreSafe) {
  Car car(Gear::Third);
  car.in.vehicle_speed_kmh = std::nanf("");
  car.in.accelerator_pedal_pct = std::nanf("");
  car.run(10);
  EXPECT_TRUE(num(car.out.target_gear) >= 0 && num(car.out.target_gear) <= 6);
}
