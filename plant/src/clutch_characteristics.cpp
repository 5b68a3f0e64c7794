// Clutch static characteristics, thesis §2.2.2 (eq. 2.13-2.18). See the header and
// docs/model/characteristics.md for the model and its parameters.
#include "amtcal/plant/clutch_characteristics.hpp"

#include <algorithm>
#include <cmath>

namespace amtcal::plant {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Root of an increasing function f on [lo, hi] with f(lo) <= 0 <= f(hi): Newton steps,
/// falling back to bisection whenever a step leaves the bracket. Bounded: 100 iterations
/// (bisection alone reaches 1e-30 of the bracket well before that).
template <typename F, typename DF>
double solve_increasing(const F& f, const DF& df, double lo, double hi) {
  double x = 0.5 * (lo + hi);
  for (int i = 0; i < 100; ++i) {
    const double fx = f(x);
    if (fx == 0.0) {
      return x;
    }
    if (fx < 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    const double slope = df(x);
    double next = (slope > 0.0) ? x - fx / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    }
    if (std::abs(next - x) <= 1e-15 || (hi - lo) <= 1e-15) {
      return next;
    }
    x = next;
  }
  return x;
}

/// Almen-László prefactor π E t ln(R/r) / (6(1 − µ²)(L − l)²) of eq. 2.17, N/m³.
double almen_laszlo_prefactor(const DiskSpringParams& p) {
  const double lever = p.pressure_plate_radius_m - p.support_ring_radius_m;
  return kPi * p.elasticity_modulus_Pa * p.thickness_m * std::log(p.outer_radius_m / p.inner_radius_m) /
         (6.0 * (1.0 - p.poisson_ratio * p.poisson_ratio) * lever * lever);
}

/// k = (R_d − r_d)/(L_d − l_d) of eq. 2.17.
double almen_laszlo_ratio(const DiskSpringParams& p) {
  return (p.outer_radius_m - p.inner_radius_m) / (p.pressure_plate_radius_m - p.support_ring_radius_m);
}

/// Closed-clutch state: plate compression that balances the disk spring at its installed deflection.
double closed_plate_compression_m(const ClutchParams& p) {
  return clutch_plate_compression_m(p.plate, disk_spring_force_N(p.disk, p.installed_disk_deflection_m));
}

/// Finger-tip force for a big-end lift y: lever balance of Fig. 2.26, (F_disk − F_plate)/k_disk.
double finger_tip_force_N(const ClutchParams& p, double plate_closed_m, double lift_m) {
  const double resultant = disk_spring_force_N(p.disk, p.installed_disk_deflection_m + lift_m) -
                           clutch_plate_force_N(p.plate, plate_closed_m - lift_m);
  return std::max(0.0, resultant) / disk_spring_lever_ratio(p.disk);
}

}  // namespace

double disk_spring_force_N(const DiskSpringParams& p, double deflection_m) {
  // eq. 2.17
  const double k = almen_laszlo_ratio(p);
  const double h = p.cone_height_m;
  const double s = deflection_m;
  return almen_laszlo_prefactor(p) * s * ((h - k * s) * (h - 0.5 * k * s) + p.thickness_m * p.thickness_m);
}

double disk_spring_stiffness_N_m(const DiskSpringParams& p, double deflection_m) {
  // d/ds of s[(h − ks)(h − ks/2) + t²] = h² + t² − 3hks + 1.5k²s²
  const double k = almen_laszlo_ratio(p);
  const double h = p.cone_height_m;
  const double s = deflection_m;
  return almen_laszlo_prefactor(p) *
         (h * h + p.thickness_m * p.thickness_m - 3.0 * h * k * s + 1.5 * k * k * s * s);
}

double disk_spring_lever_ratio(const DiskSpringParams& p) {
  // eq. 2.18: k_disk = (l_d − r_f)/(L_d − l_d)
  return (p.support_ring_radius_m - p.finger_load_radius_m) / (p.pressure_plate_radius_m - p.support_ring_radius_m);
}

double finger_deflection_m(const DiskSpringParams& p, double release_force_N) {
  if (!(release_force_N > 0.0)) {
    return 0.0;
  }
  // eq. 2.18: s2'' = 6 F_d r_f² / (π E t³) · (A1/β1 + A2/β2)
  const double rf = p.finger_load_radius_m;
  const double c = p.inner_radius_m / rf;
  const double d = p.finger_inner_radius_m / rf;
  const double a1 = 0.5 * (d * d - 1.0) - 2.0 * (d - 1.0) + std::log(d);
  const double a2 = 0.5 * (c * c - d * d) - 2.0 * (c - d) + std::log(c / d);
  const double beta1 =
      1.0 - p.groove_width_small_end_m * p.finger_count / (kPi * (p.finger_inner_radius_m + rf));
  const double beta2 =
      1.0 - p.groove_width_middle_m * p.finger_count / (kPi * (p.finger_inner_radius_m + p.inner_radius_m));
  const double t = p.thickness_m;
  return 6.0 * release_force_N * rf * rf / (kPi * p.elasticity_modulus_Pa * t * t * t) * (a1 / beta1 + a2 / beta2);
}

double coat_spring_stiffness_N_m(const ClutchPlateParams& p) {
  // eq. 2.14: F_coat = 16 K_i E b t³ N_w⁴ s / (π³ D_m³)
  const double t = p.coat_thickness_m;
  const double n = p.coat_wave_count;
  const double dm = p.coat_mean_diameter_m;
  return 16.0 * p.coat_correction_factor * p.coat_elasticity_modulus_Pa * p.coat_width_m * t * t * t * n * n * n * n /
         (kPi * kPi * kPi * dm * dm * dm);
}

double clutch_plate_blend_weight(double xi) {
  const double x = std::clamp(xi, 0.0, 1.0);
  const double x4 = x * x * x * x;
  return x4 * (15.0 - 24.0 * x + 10.0 * x * x);
}

namespace {
/// ∫₀^ξ w = 3ξ⁵ − 4ξ⁶ + (10/7)ξ⁷ for ξ in [0, 1]; W(1) = 3/7.
double blend_weight_integral(double xi) {
  const double x = std::clamp(xi, 0.0, 1.0);
  const double x5 = x * x * x * x * x;
  return x5 * (3.0 - 4.0 * x + (10.0 / 7.0) * x * x);
}

double series_stiffness_N_m(const ClutchPlateParams& p) {
  // Coat spring and lining carry the same force: compliances add (eq. 2.14 + 2.15 in series).
  return 1.0 / (1.0 / coat_spring_stiffness_N_m(p) + 1.0 / p.lining_stiffness_N_m);
}
}  // namespace

double clutch_plate_stiffness_N_m(const ClutchPlateParams& p, double compression_m) {
  if (!(compression_m > 0.0)) {
    return 0.0;
  }
  const double ks = series_stiffness_N_m(p);
  const double width = p.blend_end_m - p.blend_start_m;
  const double xi = (compression_m - p.blend_start_m) / width;
  return ks + (p.lining_stiffness_N_m - ks) * clutch_plate_blend_weight(xi);
}

double clutch_plate_force_N(const ClutchPlateParams& p, double compression_m) {
  if (!(compression_m > 0.0)) {
    return 0.0;
  }
  const double ks = series_stiffness_N_m(p);
  const double width = p.blend_end_m - p.blend_start_m;
  const double s = compression_m;
  // ∫ k ds: k_series·s + (k_lining − k_series)·∫ w, where ∫ w = width·W(ξ) inside the blend and
  // width·W(1) + (s − s_end) beyond it.
  const double blended = (s < p.blend_end_m) ? width * blend_weight_integral((s - p.blend_start_m) / width)
                                              : width * (3.0 / 7.0) + (s - p.blend_end_m);
  return ks * s + (p.lining_stiffness_N_m - ks) * blended;
}

double clutch_plate_compression_m(const ClutchPlateParams& p, double force_N) {
  if (!(force_N > 0.0)) {
    return 0.0;
  }
  // F(s) >= k_series·s, so the root lies in [0, F/k_series].
  const double hi = force_N / series_stiffness_N_m(p);
  return solve_increasing([&](double s) { return clutch_plate_force_N(p, s) - force_N; },
                          [&](double s) { return clutch_plate_stiffness_N_m(p, s); }, 0.0, hi);
}

double disk_spring_lift_m(const ClutchParams& p, double release_travel_m) {
  if (!(release_travel_m > 0.0)) {
    return 0.0;
  }
  const double plate_closed = closed_plate_compression_m(p);
  const double kd = disk_spring_lever_ratio(p.disk);
  const double compliance_m_N = finger_deflection_m(p.disk, 1.0);  // eq. 2.18 is linear in F_d
  // x(y) = k_disk·y + s2''(F_d(y)); x(0) = 0 and x(y) >= k_disk·y, so y is in [0, x/k_disk].
  const auto residual = [&](double y) {
    return kd * y + compliance_m_N * finger_tip_force_N(p, plate_closed, y) - release_travel_m;
  };
  const auto slope = [&](double y) {
    if (finger_tip_force_N(p, plate_closed, y) <= 0.0) {
      return kd;
    }
    const double dresultant = disk_spring_stiffness_N_m(p.disk, p.installed_disk_deflection_m + y) +
                              clutch_plate_stiffness_N_m(p.plate, plate_closed - y);
    return kd + compliance_m_N * dresultant / kd;
  };
  return solve_increasing(residual, slope, 0.0, release_travel_m / kd);
}

double clutch_clamp_force_N(const ClutchParams& p, double release_travel_m) {
  const double plate_closed = closed_plate_compression_m(p);
  return clutch_plate_force_N(p.plate, plate_closed - disk_spring_lift_m(p, release_travel_m));
}

double release_force_N(const ClutchParams& p, double release_travel_m) {
  if (!(release_travel_m > 0.0)) {
    return 0.0;
  }
  const double fingers = finger_tip_force_N(p, closed_plate_compression_m(p), disk_spring_lift_m(p, release_travel_m));
  const double stop = p.release_stop_stiffness_N_m * std::max(0.0, release_travel_m - p.release_stop_travel_m);
  return fingers + stop;
}

double clutch_kiss_point_travel_m(const ClutchParams& p) {
  const double plate_closed = closed_plate_compression_m(p);
  const double tip_force = disk_spring_force_N(p.disk, p.installed_disk_deflection_m + plate_closed) /
                           disk_spring_lever_ratio(p.disk);
  return disk_spring_lever_ratio(p.disk) * plate_closed + finger_deflection_m(p.disk, tip_force);
}

double clutch_capacity_Nm(const ClutchParams& p, double clamp_force_N) {
  if (!(clamp_force_N > 0.0)) {
    return 0.0;
  }
  // eq. 2.13: effective friction radius 2(r_o³ − r_i³)/(3(r_o² − r_i²))
  const double ro = p.friction_outer_radius_m;
  const double ri = p.friction_inner_radius_m;
  const double radius = 2.0 * (ro * ro * ro - ri * ri * ri) / (3.0 * (ro * ro - ri * ri));
  return clamp_force_N * p.friction_coefficient * p.friction_surface_count * radius;
}

}  // namespace amtcal::plant
