// Clutch characteristics against the thesis's equations written out again here (eq. 2.13-2.18,
// Tables A.3/A.4, SPEC §3.9) and against the defining shapes of Fig. 2.24, 2.25, 2.27, 2.28.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "amtcal/plant/clutch_characteristics.hpp"
#include "amtcal/plant/constants.hpp"

using namespace amtcal::plant;

namespace {

// Table A.4 in mm and MPa (N/mm²), so the hand formulas below give N directly.
constexpr double E_disk = 2.0e5, hc = 4.05, mu = 0.3, Ld = 82.5, ld = 68.075, Rd = 82.7, rd = 66.0, t_disk = 2.01,
                 re = 55.65, rf = 20.35, delta1 = 3.95, delta2 = 7.6, nf = 18.0;

// eq. 2.17, s in mm -> N
double almen_laszlo_N(double s_mm) {
  const double k = (Rd - rd) / (Ld - ld);
  return kPi * E_disk * t_disk * s_mm * std::log(Rd / rd) / (6.0 * (1.0 - mu * mu) * (Ld - ld) * (Ld - ld)) *
         ((hc - k * s_mm) * (hc - 0.5 * k * s_mm) + t_disk * t_disk);
}

// eq. 2.18, F in N -> s2'' in mm
double finger_mm(double force_N) {
  const double c = rd / rf, d = re / rf;
  const double A1 = 0.5 * (d * d - 1.0) - 2.0 * (d - 1.0) + std::log(d);
  const double A2 = 0.5 * (c * c - d * d) - 2.0 * (c - d) + std::log(c / d);
  const double b1 = 1.0 - delta1 * nf / (kPi * (re + rf));
  const double b2 = 1.0 - delta2 * nf / (kPi * (re + rd));
  return 6.0 * force_N * rf * rf / (kPi * E_disk * t_disk * t_disk * t_disk) * (A1 / b1 + A2 / b2);
}
constexpr double k_disk = (ld - rf) / (Ld - ld);  // eq. 2.18

// Table A.3 coat spring, eq. 2.14 with K_i = 1: N/mm
double coat_stiffness_N_mm() {
  const double E = 2.1e5, b = 27.0, t = 0.8, Nw = 8.0, Dm = 169.0;
  return 16.0 * E * b * t * t * t * Nw * Nw * Nw * Nw / (kPi * kPi * kPi * Dm * Dm * Dm);
}

}  // namespace

TEST(DiskSpring, MatchesAlmenLaszloEq217WithTableA4) {
  const DiskSpringParams p;
  for (double s_mm : {0.25, 1.0, 2.0, 3.0, 4.0, 5.0, 6.5}) {
    EXPECT_NEAR(disk_spring_force_N(p, s_mm * 1e-3), almen_laszlo_N(s_mm), 1e-9 * almen_laszlo_N(s_mm)) << s_mm;
  }
  EXPECT_EQ(disk_spring_force_N(p, 0.0), 0.0);
}

TEST(DiskSpring, DegressiveCurveHasItsMaximumWhereTheSlopeVanishes) {
  // dF/ds = 0 for h² + t² − 3hks + 1.5k²s² = 0: the smaller root is the maximum (Fig. 2.25/2.27).
  const double k = (Rd - rd) / (Ld - ld);
  const double s_max_mm = (3.0 * hc - std::sqrt(9.0 * hc * hc - 6.0 * (hc * hc + t_disk * t_disk))) / (3.0 * k);
  const double s_min_mm = (3.0 * hc + std::sqrt(9.0 * hc * hc - 6.0 * (hc * hc + t_disk * t_disk))) / (3.0 * k);
  EXPECT_NEAR(s_max_mm, 2.06, 0.01);
  const DiskSpringParams p;
  const double f_max = disk_spring_force_N(p, s_max_mm * 1e-3);
  // Interior maximum: every other point of a fine grid over 0..s_min lies below it.
  for (int i = 0; i <= 500; ++i) {
    const double s_mm = s_min_mm * i / 500.0;
    EXPECT_LE(disk_spring_force_N(p, s_mm * 1e-3), f_max * (1.0 + 1e-12)) << s_mm;
  }
  EXPECT_LT(disk_spring_force_N(p, (s_max_mm - 0.1) * 1e-3), f_max);
  EXPECT_LT(disk_spring_force_N(p, (s_max_mm + 0.1) * 1e-3), f_max);
  // Falls to a minimum and rises again (the Belleville S-curve).
  EXPECT_LT(disk_spring_force_N(p, s_min_mm * 1e-3), disk_spring_force_N(p, (s_min_mm - 0.2) * 1e-3));
  EXPECT_LT(disk_spring_force_N(p, s_min_mm * 1e-3), disk_spring_force_N(p, (s_min_mm + 0.2) * 1e-3));
  // Fig. 2.25 shows the disk spring force within 0..5000 N.
  EXPECT_GT(f_max, 4000.0);
  EXPECT_LT(f_max, 5000.0);
  // The analytic stiffness vanishes there too.
  EXPECT_NEAR(disk_spring_stiffness_N_m(p, s_max_mm * 1e-3), 0.0, 1.0);
  const double ds = 1e-7;
  EXPECT_NEAR(disk_spring_stiffness_N_m(p, 3.0e-3),
              (disk_spring_force_N(p, 3.0e-3 + ds) - disk_spring_force_N(p, 3.0e-3 - ds)) / (2.0 * ds), 1.0);
}

TEST(DiskSpring, FingerDeflectionAndLeverRatioMatchEq218) {
  const DiskSpringParams p;
  EXPECT_NEAR(disk_spring_lever_ratio(p), k_disk, 1e-12);
  for (double force : {100.0, 800.0, 1400.0}) {
    EXPECT_NEAR(finger_deflection_m(p, force) * 1e3, finger_mm(force), 1e-9 * finger_mm(force)) << force;
  }
  EXPECT_EQ(finger_deflection_m(p, 0.0), 0.0);
  EXPECT_EQ(finger_deflection_m(p, -50.0), 0.0);
}

TEST(DiskSpring, AloneAtTheSmallEndSpansTheRangeOfFig227) {
  // Fig. 2.27: the disk spring alone, compressed at its small end, 0..25 mm and 0..2000 N. Small-end
  // travel = k_disk·s + s2''(F_d) with F_d = F_disk/k_disk (eq. 2.17/2.18, hand formulas here).
  // Up to s = 6.2 mm (≈22.6 mm at the small end), short of the figure's mechanical stop.
  double peak = 0.0, peak_travel = 0.0, valley = 1e9, valley_travel = 0.0, highest = 0.0, last_travel = 0.0;
  for (int i = 1; i <= 620; ++i) {
    const double s_mm = 6.2 * i / 620.0;
    const double fd = almen_laszlo_N(s_mm) / k_disk;
    const double travel_mm = k_disk * s_mm + finger_mm(fd);
    highest = std::max(highest, fd);
    last_travel = travel_mm;
    if (s_mm < 3.0 && fd > peak) {
      peak = fd;
      peak_travel = travel_mm;
    }
    if (s_mm > 3.0 && fd < valley) {
      valley = fd;
      valley_travel = travel_mm;
    }
  }
  EXPECT_NEAR(peak, 1373.6, 1.0);           // 4544.5 N / 3.3085
  EXPECT_NEAR(peak_travel, 8.26, 0.05);     // 3.3085 · 2.06 mm + 1.049 mm/kN · 1.374 kN
  EXPECT_NEAR(valley, 768.7, 1.0);          // 2543.1 N / 3.3085
  EXPECT_NEAR(valley_travel, 17.14, 0.05);  // inside the figure's 25 mm axis, beyond its 15 mm measuring range
  EXPECT_LT(highest, 2000.0);
  EXPECT_LT(last_travel, 25.0);
  // The library gives the same curve.
  const DiskSpringParams p;
  const double s = 2.0e-3;
  const double fd = disk_spring_force_N(p, s) / disk_spring_lever_ratio(p);
  EXPECT_NEAR((disk_spring_lever_ratio(p) * s + finger_deflection_m(p, fd)) * 1e3,
              k_disk * 2.0 + finger_mm(almen_laszlo_N(2.0) / k_disk), 1e-9);
}

TEST(ClutchPlate, CoatSpringStiffnessIsEq214WithTableA3) {
  const ClutchPlateParams p;
  EXPECT_NEAR(coat_spring_stiffness_N_m(p) * 1e-3, coat_stiffness_N_mm(), 1e-9 * coat_stiffness_N_mm());
}

TEST(ClutchPlate, SexticBlendWeightGoesSmoothlyFromZeroToOne) {
  EXPECT_EQ(clutch_plate_blend_weight(0.0), 0.0);
  EXPECT_DOUBLE_EQ(clutch_plate_blend_weight(1.0), 1.0);
  EXPECT_DOUBLE_EQ(clutch_plate_blend_weight(0.5), 15.0 / 16.0 - 24.0 / 32.0 + 10.0 / 64.0);
  EXPECT_EQ(clutch_plate_blend_weight(-1.0), 0.0);
  EXPECT_EQ(clutch_plate_blend_weight(2.0), 1.0);
  const double h = 1e-4;
  // Slope vanishes at both ends (the curve joins the coat and lining lines without a kink).
  EXPECT_NEAR((clutch_plate_blend_weight(h) - clutch_plate_blend_weight(0.0)) / h, 0.0, 1e-9);
  EXPECT_NEAR((clutch_plate_blend_weight(1.0) - clutch_plate_blend_weight(1.0 - h)) / h, 0.0, 1e-6);
  for (int i = 0; i < 100; ++i) {
    EXPECT_LE(clutch_plate_blend_weight(i / 100.0), clutch_plate_blend_weight((i + 1) / 100.0));
  }
}

TEST(ClutchPlate, ProgressiveCurveFromCoatSpringInSeriesToLiningAlone) {
  const ClutchPlateParams p;
  const double k_coat = coat_stiffness_N_mm() * 1e3;
  const double k_lining = p.lining_stiffness_N_m;
  const double k_series = 1.0 / (1.0 / k_coat + 1.0 / k_lining);
  // Before the blend: coat spring (eq. 2.14) and lining (eq. 2.15) in series, a straight line.
  EXPECT_NEAR(clutch_plate_force_N(p, 0.05e-3), k_series * 0.05e-3, 1e-9);
  // Beyond the blend: lining stiffness (eq. 2.15).
  EXPECT_NEAR(clutch_plate_force_N(p, 2.5e-3) - clutch_plate_force_N(p, 2.0e-3), k_lining * 0.5e-3, 1e-6);
  // Progressive: the stiffness never falls, and rises through the blend (Fig. 2.24).
  double previous_k = 0.0;
  for (int i = 1; i <= 300; ++i) {
    const double s = 3.0e-3 * i / 300.0;
    const double ds = 1e-8;
    const double k = (clutch_plate_force_N(p, s + ds) - clutch_plate_force_N(p, s - ds)) / (2.0 * ds);
    EXPECT_GE(k, previous_k - 1e-3 * k_lining) << s;
    EXPECT_NEAR(k, clutch_plate_stiffness_N_m(p, s), 1e-4 * k_lining) << s;
    previous_k = k;
  }
  EXPECT_GT(clutch_plate_stiffness_N_m(p, 1.5e-3), 3.0 * clutch_plate_stiffness_N_m(p, 0.05e-3));
  // Force = ∫ k ds with k = k_series + (k_lining − k_series)·w: integrate numerically (Simpson).
  const int n = 3000;
  const double s_end = 3.0e-3, h = s_end / n;
  auto k_of = [&](double s) {
    return k_series +
           (k_lining - k_series) * clutch_plate_blend_weight((s - p.blend_start_m) / (p.blend_end_m - p.blend_start_m));
  };
  double integral = k_of(0.0) + k_of(s_end);
  for (int i = 1; i < n; ++i) {
    integral += (i % 2 == 1 ? 4.0 : 2.0) * k_of(i * h);
  }
  integral *= h / 3.0;
  EXPECT_NEAR(clutch_plate_force_N(p, s_end), integral, 1e-6 * integral);
  // Fig. 2.22/2.24: about 12 kN at 3 mm compression.
  EXPECT_GT(clutch_plate_force_N(p, 3.0e-3), 10000.0);
  EXPECT_LT(clutch_plate_force_N(p, 3.0e-3), 13000.0);
  EXPECT_EQ(clutch_plate_force_N(p, -1e-3), 0.0);
  // The inverse.
  for (double f : {500.0, 4000.0, 11000.0}) {
    EXPECT_NEAR(clutch_plate_force_N(p, clutch_plate_compression_m(p, f)), f, 1e-6 * f);
  }
}

TEST(ClutchCapacity, Eq213ByHandWithSpecNumbers) {
  // SPEC §3.9: 4.0 kN clamp load, µ 0.27, r_o/r_i 100/67.5 mm, z_c = 2 -> about 181 N·m.
  const double ro = 0.100, ri = 0.0675;
  const double hand = 4000.0 * 0.27 * 2.0 * 2.0 * (ro * ro * ro - ri * ri * ri) / (3.0 * (ro * ro - ri * ri));
  EXPECT_NEAR(hand, 183.2, 0.1);  // effective radius 84.8 mm
  const ClutchParams p;
  EXPECT_NEAR(clutch_capacity_Nm(p, 4000.0), hand, 1e-9);
  EXPECT_EQ(clutch_capacity_Nm(p, 0.0), 0.0);
  EXPECT_EQ(clutch_capacity_Nm(p, -10.0), 0.0);
}

TEST(ClutchClampForce, ClosedClutchCarriesTheSpecClampLoadAndOpensPastTheKissPoint) {
  const ClutchParams p;
  const double closed = clutch_clamp_force_N(p, 0.0);
  // Closed: plate force balances the installed disk spring (Fig. 2.25's installation position).
  EXPECT_NEAR(closed, almen_laszlo_N(p.installed_disk_deflection_m * 1e3), 1e-6 * closed);
  EXPECT_NEAR(closed, 4000.0, 20.0);
  EXPECT_GT(clutch_capacity_Nm(p, closed), 175.0);
  EXPECT_LT(clutch_capacity_Nm(p, closed), 190.0);
  // Installed past the maximum: on the falling branch of the disk spring curve.
  EXPECT_LT(disk_spring_stiffness_N_m(p.disk, p.installed_disk_deflection_m), 0.0);
  // Monotone opening, zero beyond the kiss point.
  const double kiss = clutch_kiss_point_travel_m(p);
  EXPECT_GT(kiss, 3.5e-3);
  EXPECT_LT(kiss, 7.0e-3);
  double previous = closed;
  for (int i = 1; i <= 100; ++i) {
    const double x = 8.0e-3 * i / 100.0;
    const double f = clutch_clamp_force_N(p, x);
    EXPECT_LE(f, previous + 1e-9) << x;
    if (x > kiss + 1e-6) {
      EXPECT_EQ(f, 0.0) << x;
    }
    previous = f;
  }
  EXPECT_GT(clutch_clamp_force_N(p, kiss - 0.05e-3), 0.0);
  EXPECT_EQ(clutch_clamp_force_N(p, -1e-3), closed);
}

TEST(ClutchReleaseForce, FollowsTheDiskSpringLeverAndFingerKinematics) {
  // For a travel x the big end lifts by y with x = k_disk·y + s2''(F_d) (eq. 2.18) and the lever
  // balance F_d·k_disk = F_disk − F_plate (Fig. 2.26) — checked with the hand formulas.
  const ClutchParams p;
  const double plate_closed_mm = clutch_plate_compression_m(p.plate, clutch_clamp_force_N(p, 0.0)) * 1e3;
  const double s_inst_mm = p.installed_disk_deflection_m * 1e3;
  for (double x_mm : {0.5, 2.0, 4.0, 5.0, 6.0, 7.0, 8.0}) {
    const double fd = release_force_N(p, x_mm * 1e-3);
    const double y_mm = disk_spring_lift_m(p, x_mm * 1e-3) * 1e3;
    EXPECT_NEAR(k_disk * y_mm + finger_mm(fd), x_mm, 1e-8) << x_mm;
    const double plate_N = clutch_plate_force_N(p.plate, (plate_closed_mm - y_mm) * 1e-3);
    EXPECT_NEAR(fd * k_disk, almen_laszlo_N(s_inst_mm + y_mm) - plate_N, 1e-6 * almen_laszlo_N(s_inst_mm)) << x_mm;
  }
  EXPECT_EQ(release_force_N(p, 0.0), 0.0);
  EXPECT_EQ(release_force_N(p, -1e-3), 0.0);
}

TEST(ClutchReleaseForce, RisesToAPeakThenFallsAndHitsTheMechanicalStop) {
  // Fig. 2.28: release force over 0..12 mm bearing travel, peak below 1400 N, degressive after
  // the kiss point, then the mechanical stop.
  const ClutchParams p;
  double peak = 0.0, peak_x = 0.0;
  for (int i = 0; i <= 900; ++i) {
    const double x = p.release_stop_travel_m * i / 900.0;
    const double f = release_force_N(p, x);
    if (f > peak) {
      peak = f;
      peak_x = x;
    }
  }
  const double kiss = clutch_kiss_point_travel_m(p);
  EXPECT_GT(peak, 700.0);
  EXPECT_LT(peak, 1400.0);
  // The peak is at the lift-off of the pressure plate; beyond it the force dips (degressive
  // disk spring past its maximum) before the disk spring's own minimum is passed.
  EXPECT_GT(peak_x, kiss - 0.5e-3);
  EXPECT_LT(peak_x, kiss + 0.5e-3);
  double valley = peak;
  for (int i = 0; i <= 300; ++i) {
    valley = std::min(valley, release_force_N(p, peak_x + (p.release_stop_travel_m - peak_x) * i / 300.0));
  }
  EXPECT_LT(valley, peak - 30.0);
  // Rising from zero: the plate unloads over the first millimetres.
  EXPECT_LT(release_force_N(p, 1.0e-3), 0.5 * peak);
  // Mechanical stop: beyond it the force rises with the stop stiffness.
  const double x_stop = p.release_stop_travel_m;
  const double f_before = release_force_N(p, x_stop);
  const double f_after = release_force_N(p, x_stop + 0.5e-3);
  EXPECT_GT(f_after - f_before, 0.9 * p.release_stop_stiffness_N_m * 0.5e-3);
  EXPECT_GT(f_after, peak);
  // Far into the stop the disk spring part is negligible: almost all of it is the stop.
  const double slope = (release_force_N(p, x_stop + 2e-3) - release_force_N(p, x_stop + 1e-3)) / 1e-3;
  EXPECT_GT(slope, p.release_stop_stiffness_N_m);
  EXPECT_LT(slope, 1.05 * p.release_stop_stiffness_N_m);
}

TEST(ClutchCharacteristics, NaNInputsGiveNaNNotAPlausibleForce) {
  const ClutchParams p;
  const double nan = std::nan("");
  EXPECT_TRUE(std::isnan(disk_spring_force_N(p.disk, nan)));
  EXPECT_TRUE(std::isnan(finger_deflection_m(p.disk, nan)));
  EXPECT_TRUE(std::isnan(clutch_plate_force_N(p.plate, nan)));
  EXPECT_TRUE(std::isnan(clutch_plate_compression_m(p.plate, nan)));
  EXPECT_TRUE(std::isnan(clutch_clamp_force_N(p, nan)));
  EXPECT_TRUE(std::isnan(release_force_N(p, nan)));
  EXPECT_TRUE(std::isnan(clutch_capacity_Nm(p, nan)));
}
