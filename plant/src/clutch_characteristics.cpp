// Clutch static characteristics, thesis §2.2.2 (eq. 2.13-2.18). See the header and
// docs/model/characteristics.md for the model and its parameters.
#include "amtcal/plant/clutch_characteristics.hpp"

#include <algorithm>
#include <cmath>

#include "amtcal/plant/constants.hpp"

namespace amtcal::plant {
namespace {

/// Root of an increasing function f on [lo, hi] with f(lo) <= 0 <= f(hi), starting at `guess`:
/// Newton steps, falling back to bisection whenever a step leaves the bracket. Bounded: 100
/// iterations (bisection alone narrows the bracket below 1e-15 m well before that).
template <typename F, typename DF>
double solve_increasing(const F& f, const DF& df, double lo, double hi, double guess) {
  double x = (guess > lo && guess < hi) ? guess : 0.5 * (lo + hi);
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

// --- eq. 2.17 with its travel-independent constants --------------------------------------------

struct AlmenLaszlo {
  double prefactor;  ///< π E t ln(R/r) / (6(1 − µ²)(L − l)²), N/m³
  double k;          ///< (R_d − r_d)/(L_d − l_d)
  double h;          ///< h_c
  double t;          ///< t_disk
};

/// Everything but the prefactor (no logarithm): cheap enough to rebuild on every call.
AlmenLaszlo almen_laszlo_without_prefactor(const DiskSpringParams& p) {
  const double lever = p.pressure_plate_radius_m - p.support_ring_radius_m;
  return AlmenLaszlo{0.0, (p.outer_radius_m - p.inner_radius_m) / lever, p.cone_height_m, p.thickness_m};
}

AlmenLaszlo almen_laszlo(const DiskSpringParams& p) {
  const double lever = p.pressure_plate_radius_m - p.support_ring_radius_m;
  AlmenLaszlo c = almen_laszlo_without_prefactor(p);
  c.prefactor = kPi * p.elasticity_modulus_Pa * p.thickness_m * std::log(p.outer_radius_m / p.inner_radius_m) /
                (6.0 * (1.0 - p.poisson_ratio * p.poisson_ratio) * lever * lever);
  return c;
}

double force_of(const AlmenLaszlo& c, double s) {
  // eq. 2.17: F = C s [(h − ks)(h − ks/2) + t²]
  return c.prefactor * s * ((c.h - c.k * s) * (c.h - 0.5 * c.k * s) + c.t * c.t);
}

double stiffness_of(const AlmenLaszlo& c, double s) {
  // d/ds of s[(h − ks)(h − ks/2) + t²] = h² + t² − 3hks + 1.5k²s²
  return c.prefactor * (c.h * c.h + c.t * c.t - 3.0 * c.h * c.k * s + 1.5 * c.k * c.k * s * s);
}

// --- eq. 2.14/2.15 and the sextic blend ---------------------------------------------------------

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

double plate_force_of(const ClutchPlateParams& p, double k_series, double s) {
  if (!(s > 0.0)) {
    return std::isnan(s) ? s : 0.0;  // NaN in, NaN out
  }
  const double width = p.blend_end_m - p.blend_start_m;
  // ∫ k ds: k_series·s + (k_lining − k_series)·∫ w, where ∫ w = width·W(ξ) inside the blend and
  // width·W(1) + (s − s_end) beyond it.
  const double blended = (s < p.blend_end_m) ? width * blend_weight_integral((s - p.blend_start_m) / width)
                                             : width * (3.0 / 7.0) + (s - p.blend_end_m);
  return k_series * s + (p.lining_stiffness_N_m - k_series) * blended;
}

double plate_stiffness_of(const ClutchPlateParams& p, double k_series, double s) {
  if (!(s > 0.0)) {
    return std::isnan(s) ? s : 0.0;  // NaN in, NaN out
  }
  const double xi = (s - p.blend_start_m) / (p.blend_end_m - p.blend_start_m);
  return k_series + (p.lining_stiffness_N_m - k_series) * clutch_plate_blend_weight(xi);
}

}  // namespace

// --- free functions ------------------------------------------------------------------------------

double disk_spring_force_N(const DiskSpringParams& p, double deflection_m) {
  return force_of(almen_laszlo(p), deflection_m);
}

double disk_spring_stiffness_N_m(const DiskSpringParams& p, double deflection_m) {
  return stiffness_of(almen_laszlo(p), deflection_m);
}

double disk_spring_lever_ratio(const DiskSpringParams& p) {
  // eq. 2.18: k_disk = (l_d − r_f)/(L_d − l_d)
  return (p.support_ring_radius_m - p.finger_load_radius_m) / (p.pressure_plate_radius_m - p.support_ring_radius_m);
}

double finger_deflection_m(const DiskSpringParams& p, double release_force_N) {
  if (!(release_force_N > 0.0)) {
    return std::isnan(release_force_N) ? release_force_N : 0.0;  // NaN in, NaN out
  }
  // eq. 2.18: s2'' = 6 F_d r_f² / (π E t³) · (A1/β1 + A2/β2)
  const double rf = p.finger_load_radius_m;
  const double c = p.inner_radius_m / rf;
  const double d = p.finger_inner_radius_m / rf;
  const double a1 = 0.5 * (d * d - 1.0) - 2.0 * (d - 1.0) + std::log(d);
  const double a2 = 0.5 * (c * c - d * d) - 2.0 * (c - d) + std::log(c / d);
  const double beta1 = 1.0 - p.groove_width_small_end_m * p.finger_count / (kPi * (p.finger_inner_radius_m + rf));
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

double clutch_plate_stiffness_N_m(const ClutchPlateParams& p, double compression_m) {
  return plate_stiffness_of(p, series_stiffness_N_m(p), compression_m);
}

double clutch_plate_force_N(const ClutchPlateParams& p, double compression_m) {
  return plate_force_of(p, series_stiffness_N_m(p), compression_m);
}

double clutch_plate_compression_m(const ClutchPlateParams& p, double force_N) {
  if (!(force_N > 0.0)) {
    return std::isnan(force_N) ? force_N : 0.0;  // NaN in, NaN out
  }
  const double ks = series_stiffness_N_m(p);
  // F(s) >= k_series·s, so the root lies in [0, F/k_series].
  const double hi = force_N / ks;
  return solve_increasing([&](double s) { return plate_force_of(p, ks, s) - force_N; },
                          [&](double s) { return plate_stiffness_of(p, ks, s); }, 0.0, hi, 0.5 * hi);
}

double disk_spring_lift_m(const ClutchParams& p, double release_travel_m) {
  return ClutchCharacteristic(p).forces(release_travel_m).disk_lift_m;
}

double clutch_clamp_force_N(const ClutchParams& p, double release_travel_m) {
  return ClutchCharacteristic(p).clamp_force_N(release_travel_m);
}

double release_force_N(const ClutchParams& p, double release_travel_m) {
  return ClutchCharacteristic(p).release_force_N(release_travel_m);
}

double clutch_kiss_point_travel_m(const ClutchParams& p) { return ClutchCharacteristic(p).kiss_point_travel_m(); }

double clutch_capacity_Nm(const ClutchParams& p, double clamp_force_N) {
  return ClutchCharacteristic(p).capacity_Nm(clamp_force_N);
}

// --- ClutchCharacteristic -------------------------------------------------------------------------

ClutchCharacteristic::ClutchCharacteristic(const ClutchParams& p)
    : p_(p),
      lever_ratio_(disk_spring_lever_ratio(p.disk)),
      finger_compliance_m_N_(finger_deflection_m(p.disk, 1.0)),  // eq. 2.18 is linear in F_d
      closed_clamp_N_(disk_spring_force_N(p.disk, p.installed_disk_deflection_m)),
      disk_prefactor_N_m3_(almen_laszlo(p.disk).prefactor),
      plate_series_stiffness_N_m_(series_stiffness_N_m(p.plate)) {
  // Closed clutch: the plate is compressed until it balances the installed disk spring (Fig. 2.25).
  closed_plate_compression_m_ = clutch_plate_compression_m(p.plate, closed_clamp_N_);
  // Kiss point: lift = closed plate compression, the fingers carry the whole disk spring force.
  kiss_travel_m_ =
      lever_ratio_ * closed_plate_compression_m_ + finger_compliance_m_N_ * tip_force_N(closed_plate_compression_m_);
  const double ro = p.friction_outer_radius_m;
  const double ri = p.friction_inner_radius_m;
  effective_radius_m_ = 2.0 * (ro * ro * ro - ri * ri * ri) / (3.0 * (ro * ro - ri * ri));  // eq. 2.13
}

namespace {
AlmenLaszlo cached_disk(const ClutchParams& p, double prefactor) {
  AlmenLaszlo c = almen_laszlo_without_prefactor(p.disk);
  c.prefactor = prefactor;
  return c;
}
}  // namespace

double ClutchCharacteristic::tip_force_N(double lift_m) const {
  // Lever balance of Fig. 2.26: F_d·k_disk = F_disk − F_plate (plate unloads as the big end lifts).
  const double resultant = force_of(cached_disk(p_, disk_prefactor_N_m3_), p_.installed_disk_deflection_m + lift_m) -
                           plate_force_of(p_.plate, plate_series_stiffness_N_m_, closed_plate_compression_m_ - lift_m);
  return std::max(0.0, resultant) / lever_ratio_;
}

double ClutchCharacteristic::lift_m(double release_travel_m) const {
  if (!(release_travel_m > 0.0)) {
    return std::isnan(release_travel_m) ? release_travel_m : 0.0;  // NaN in, NaN out
  }
  const AlmenLaszlo disk = cached_disk(p_, disk_prefactor_N_m3_);
  const double ks = plate_series_stiffness_N_m_;
  const double kd = lever_ratio_;
  const double cf = finger_compliance_m_N_;
  const double s0 = p_.installed_disk_deflection_m;
  const double c0 = closed_plate_compression_m_;
  const auto resultant = [&](double y) { return force_of(disk, s0 + y) - plate_force_of(p_.plate, ks, c0 - y); };
  // x(y) = k_disk·y + s2''(F_d(y)) (eq. 2.18); x(0) = 0 and x(y) >= k_disk·y, so y is in [0, x/k_disk].
  const auto residual = [&](double y) { return kd * y + cf * std::max(0.0, resultant(y)) / kd - release_travel_m; };
  const auto slope = [&](double y) {
    if (resultant(y) <= 0.0) {
      return kd;
    }
    return kd + cf * (stiffness_of(disk, s0 + y) + plate_stiffness_of(p_.plate, ks, c0 - y)) / kd;
  };
  const double hi = release_travel_m / kd;
  return solve_increasing(residual, slope, 0.0, hi, release_travel_m / kiss_travel_m_ * c0);
}

ClutchCharacteristic::Forces ClutchCharacteristic::forces(double release_travel_m) const {
  Forces f;
  if (std::isnan(release_travel_m)) {
    // NaN in, NaN out: the caller's finite checks must see it, not a plausible closed clutch.
    f.clamp_N = f.release_N = f.disk_lift_m = release_travel_m;
    return f;
  }
  f.disk_lift_m = lift_m(release_travel_m);
  f.clamp_N = plate_force_of(p_.plate, plate_series_stiffness_N_m_, closed_plate_compression_m_ - f.disk_lift_m);
  if (release_travel_m > 0.0) {
    const double stop_N = p_.release_stop_stiffness_N_m * std::max(0.0, release_travel_m - p_.release_stop_travel_m);
    f.release_N = tip_force_N(f.disk_lift_m) + stop_N;
  }
  return f;
}

double ClutchCharacteristic::capacity_Nm(double clamp_force_N) const {
  if (!(clamp_force_N > 0.0)) {
    return std::isnan(clamp_force_N) ? clamp_force_N : 0.0;  // NaN in, NaN out
  }
  // eq. 2.13: T_c = F_ax µ_c z_c · r_eff
  return clamp_force_N * p_.friction_coefficient * p_.friction_surface_count * effective_radius_m_;
}

}  // namespace amtcal::plant
