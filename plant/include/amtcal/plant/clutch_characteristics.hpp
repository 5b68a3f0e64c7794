// Static characteristics of the dry single-plate push-type clutch (thesis §2.2.2, Fig. 2.22-2.28):
// disk (diaphragm) spring by Almen-László (eq. 2.17) with elastic finger deformation (eq. 2.18),
// clutch plate cushion = coat spring (eq. 2.14) and friction lining (eq. 2.15) blended by a
// sextic polynomial, the clamp and release forces that follow from them as functions of the
// release-bearing travel, and the capacity (eq. 2.13). Pure functions, SI units (m, N, N·m, Pa).
// Equations, parameter sources and verification: docs/model/characteristics.md.
#ifndef AMTCAL_PLANT_CLUTCH_CHARACTERISTICS_HPP
#define AMTCAL_PLANT_CLUTCH_CHARACTERISTICS_HPP

namespace amtcal::plant {

/// Disk spring geometry and material, thesis Table A.4 (converted to SI).
struct DiskSpringParams {
  double elasticity_modulus_Pa = 2.0e11;      ///< E_disk, Table A.4 (2e5 MPa)
  double cone_height_m = 4.05e-3;             ///< h_c, height of the truncated cone, Table A.4
  double poisson_ratio = 0.3;                 ///< µ, Table A.4
  double pressure_plate_radius_m = 82.5e-3;   ///< L_d, Table A.4
  double support_ring_radius_m = 68.075e-3;   ///< l_d, loading point of the supporting ring, Table A.4
  double outer_radius_m = 82.7e-3;            ///< R_d, Table A.4
  double inner_radius_m = 66.0e-3;            ///< r_d, Table A.4
  double thickness_m = 2.01e-3;               ///< t_disk, Table A.4
  double finger_inner_radius_m = 55.65e-3;    ///< r_e, inner radius on the small end, Table A.4
  double finger_load_radius_m = 20.35e-3;     ///< r_f, loading point at the small end, Table A.4
  double groove_width_small_end_m = 3.95e-3;  ///< δ1, Table A.4
  double groove_width_middle_m = 7.6e-3;      ///< δ2, Table A.4
  double finger_count = 18.0;                 ///< n_f, Table A.4
};

/// Almen-László force of the disk spring at its big end (pressure plate radius L_d) for a cone
/// deflection measured there from the free (unloaded) cone, eq. 2.17. Degressive: rises to a
/// maximum (≈4.54 kN at 2.06 mm with Table A.4), falls to a minimum (≈2.54 kN at 4.94 mm), rises again.
double disk_spring_force_N(const DiskSpringParams& p, double deflection_m);

/// d F_disk / d s of eq. 2.17 (N/m), analytic.
double disk_spring_stiffness_N_m(const DiskSpringParams& p, double deflection_m);

/// Rigid lever ratio k_disk = (l_d − r_f)/(L_d − l_d) between small-end and big-end travel, eq. 2.18.
double disk_spring_lever_ratio(const DiskSpringParams& p);

/// Elastic deformation s2'' of the separation fingers under the release-bearing force F_d, eq. 2.18.
/// Linear in the force: ≈1.05 mm per kN with Table A.4. Zero for F_d <= 0.
double finger_deflection_m(const DiskSpringParams& p, double release_force_N);

/// Clutch plate cushion: coat (cushion) spring in series with the friction lining.
struct ClutchPlateParams {
  // Coat spring, eq. 2.14, Table A.3.
  double coat_correction_factor = 1.0;         ///< K_i; assumed 1 (the thesis gives no value)
  double coat_elasticity_modulus_Pa = 2.1e11;  ///< E_coat, Table A.3 (2.1e5 MPa)
  double coat_width_m = 27.0e-3;               ///< b_coat, Table A.3
  double coat_thickness_m = 0.8e-3;            ///< t_coat, Table A.3
  double coat_wave_count = 8.0;                ///< N_w, Table A.3
  double coat_mean_diameter_m = 169.0e-3;      ///< D_m, Table A.3
  // Lining, eq. 2.15.
  double lining_stiffness_N_m =
      5.0e6;  ///< k_lining; assumed: puts the plate curve at ≈12 kN at 3 mm (Fig. 2.22/2.24 range)
  // Sextic blend: the stiffness goes from coat-in-series-with-lining to lining alone between
  // these compressions (the coat spring flattening). Assumed: thesis names the polynomial only.
  double blend_start_m = 0.1e-3;
  double blend_end_m = 1.1e-3;
};

/// Coat spring stiffness of eq. 2.14: F_coat = 16 K_i E b t³ N_w⁴ s / (π³ D_m³), in N/m.
double coat_spring_stiffness_N_m(const ClutchPlateParams& p);

/// Sextic blend weight w(ξ) = 15ξ⁴ − 24ξ⁵ + 10ξ⁶ on ξ ∈ [0, 1] (clamped outside): w(0) = 0, w(1) = 1,
/// w', w'' vanish at both ends (w''' also at 0), w' = 60ξ³(1 − ξ)² >= 0.
double clutch_plate_blend_weight(double xi);

/// Axial force of the clutch plate for a compression (m), eq. 2.14/2.15 blended: its stiffness is
/// k(s) = k_series + (k_lining − k_series)·w(ξ(s)), k_series = (1/k_coat + 1/k_lining)⁻¹, and
/// F = ∫k ds in closed form. Progressive (dk/ds >= 0); zero for compression <= 0.
double clutch_plate_force_N(const ClutchPlateParams& p, double compression_m);

/// d F_plate / d s (N/m), zero for compression <= 0.
double clutch_plate_stiffness_N_m(const ClutchPlateParams& p, double compression_m);

/// Compression at which the plate carries force_N (inverse of clutch_plate_force_N; 0 for force <= 0).
double clutch_plate_compression_m(const ClutchPlateParams& p, double force_N);

struct ClutchParams {
  DiskSpringParams disk;
  ClutchPlateParams plate;
  double friction_outer_radius_m = 0.100;   ///< r_o; SPEC §3.9 (assumed, not in the thesis)
  double friction_inner_radius_m = 0.0675;  ///< r_i; SPEC §3.9
  double friction_coefficient = 0.27;       ///< µ_c; SPEC §3.9 (0.22-0.35)
  double friction_surface_count = 2.0;      ///< z_c = 2, eq. 2.13
  /// Disk spring deflection at the big end with the clutch closed (release travel 0). Assumed:
  /// 3.046 mm, on the falling branch past the force maximum (the usual design, so lining wear
  /// does not lower the clamp load), gives the 4.0 kN clamp load of SPEC §3.9.
  double installed_disk_deflection_m = 3.0462e-3;
  /// Release-bearing travel at which the mechanical stop of the release system is reached (assumed:
  /// beyond SPEC's 8 mm working travel) and its contact stiffness (assumed, stiff penalty).
  double release_stop_travel_m = 8.5e-3;
  double release_stop_stiffness_N_m = 5.0e6;
};

/// Disk spring big-end lift (m, from the closed position) for a release-bearing travel (m):
/// the solution y of x = k_disk·y + s2''(F_d(y)) (eq. 2.18), unique since x(y) is increasing.
double disk_spring_lift_m(const ClutchParams& p, double release_travel_m);

/// Axial clamp force on the plate for a release-bearing travel (0 = closed; negative treated as 0).
/// Falls from the closed clamp load to 0 at the kiss point and stays 0 beyond.
double clutch_clamp_force_N(const ClutchParams& p, double release_travel_m);

/// Force the release bearing must apply on the finger tips (F_counter of eq. 2.11, before the fork
/// ratio): (F_disk − F_plate)/k_disk by the lever of Fig. 2.26, plus the mechanical stop beyond
/// release_stop_travel_m. 0 at travel <= 0 (the bearing cannot pull).
double release_force_N(const ClutchParams& p, double release_travel_m);

/// Release-bearing travel at which the plate is just unloaded (kiss point): ≈5.3 mm with the defaults.
double clutch_kiss_point_travel_m(const ClutchParams& p);

/// Transmissible torque for an axial clamp force, eq. 2.13:
/// T_c = F_ax µ_c z_c · 2(r_o³ − r_i³)/(3(r_o² − r_i²)). Zero for force <= 0.
double clutch_capacity_Nm(const ClutchParams& p, double clamp_force_N);

/// The same characteristic with everything that does not depend on the travel computed once (the
/// logarithms of eq. 2.17/2.18, the closed-clutch balance): for the ODE right-hand side, where the
/// free functions above would redo that work on every call. The free functions use this class, so
/// both give identical numbers.
class ClutchCharacteristic {
 public:
  explicit ClutchCharacteristic(const ClutchParams& p);

  struct Forces {
    double clamp_N = 0.0;      ///< axial force on the plate (clutch_clamp_force_N)
    double release_N = 0.0;    ///< release-bearing force (release_force_N)
    double disk_lift_m = 0.0;  ///< big-end lift from the closed position (disk_spring_lift_m)
  };
  /// Clamp and release force for one travel with a single solve of eq. 2.18.
  Forces forces(double release_travel_m) const;
  double clamp_force_N(double release_travel_m) const { return forces(release_travel_m).clamp_N; }
  double release_force_N(double release_travel_m) const { return forces(release_travel_m).release_N; }
  double closed_clamp_force_N() const { return closed_clamp_N_; }
  double kiss_point_travel_m() const { return kiss_travel_m_; }
  double capacity_Nm(double clamp_force_N) const;
  const ClutchParams& params() const { return p_; }

 private:
  double lift_m(double release_travel_m) const;
  double tip_force_N(double lift_m) const;

  ClutchParams p_;
  double lever_ratio_ = 0.0;            ///< k_disk
  double finger_compliance_m_N_ = 0.0;  ///< s2''/F_d of eq. 2.18
  double closed_plate_compression_m_ = 0.0;
  double closed_clamp_N_ = 0.0;
  double kiss_travel_m_ = 0.0;
  double effective_radius_m_ = 0.0;          ///< 2(r_o³ − r_i³)/(3(r_o² − r_i²)) of eq. 2.13
  double disk_prefactor_N_m3_ = 0.0;         ///< π E t ln(R/r)/(6(1 − µ²)(L − l)²) of eq. 2.17
  double plate_series_stiffness_N_m_ = 0.0;  ///< coat spring in series with the lining
};

}  // namespace amtcal::plant

#endif  // AMTCAL_PLANT_CLUTCH_CHARACTERISTICS_HPP
