#pragma once
// One hexagon of the 3D-H meso-structure (hexagon A: Eqs. 8-13 and Appendix A; hexagon B by the
// index map of hmodel.md section 4). Written branch-free so that the orientation loop that calls
// it vectorises: the elastic trial and the plastic coefficients are computed for every lane and
// blended before a single solve; every condition is one comparison feeding selects, and
// mesostructure_kernel.cpp is compiled with -fno-trapping-math so that GCC may evaluate both arms.
// Lengths in grain radii (r = 1), forces in Pa r^2 (k_n is numerically k_n / r),
// compression-positive.

namespace mesosph::micro {

// Constants of the hexagon solve, shared by all meso-structures.
struct HexagonConstants {
  double kn = 0.0;             // k_n / r (Pa)
  double kt = 0.0;             // k_t / r (Pa)
  double tan_phi_g = 0.0;      // Coulomb coefficient of contacts 1 and 3
  double closure_g2 = 1.0;     // 1: N2 = N1 cos + T1 (1 + sin) (G2 = T1); 0: old closure
  double cos_alpha_min = 0.0;  // cos(90 deg): alpha above 90 deg fails the guard
  double cos_alpha_max = 0.0;  // cos(30 deg): alpha below 30 deg (lateral grains touch) fails
  double det_min = 0.0;        // |det| below this: singular hexagon, geometry frozen this step
};

// Mutable state of one hexagon: overlaps of the inclined (apex-lateral) and the vertical
// (lateral-lateral) contacts, delta = 2r - d, the opening angle as (sin, cos), and the tangential
// force of the inclined contact. A hexagon is open when either overlap is negative (strict, so
// that the virgin state with zero overlaps is closed: hmodel.md section 15).
// Passed and returned by value: a struct of references into the SoA arrays would hide the
// array accesses from GCC's vectoriser ("no vectype for stmt").
struct HexagonState {
  double overlap_inclined;
  double overlap_vertical;
  double sin_alpha;
  double cos_alpha;
  double tangential;
};

// What Love-Weber (Eq. 20) needs from a hexagon after the increment.
struct HexagonForces {
  double axial_virial;    // this hexagon's share of V~ sigma~_nn
  double lateral_virial;  // V~ sigma~_tt (hexagon A) or V~ sigma~_ww (hexagon B)
  double d_inclined, d_vertical;
  double contributing;  // 1.0 if closed and inside the alpha guard, else 0.0
};

// Love-Weber terms (Eq. 20) of a hexagon in a given state; also used by the scalar read-out so
// that the kernel's assembly and RveModel::refresh agree exactly.
inline __attribute__((always_inline)) HexagonForces hexagon_forces(double ov1, double ov2, double s,
                                                                   double c, double tangential,
                                                                   const HexagonConstants k) {
  // Conditions are single comparisons feeding selects: GCC 12 does not vectorise bool
  // arithmetic (a | b of two comparisons) in this loop.
  const double overlap_min = ov1 < ov2 ? ov1 : ov2;
  const double n1 = overlap_min < 0.0 ? 0.0 : k.kn * ov1;
  const double n2 = overlap_min < 0.0 ? 0.0 : k.kn * ov2;
  const double t1 = overlap_min < 0.0 ? 0.0 : tangential;
  const double d1 = 2.0 - ov1, d2 = 2.0 - ov2;
  const double four_d1 = 4.0 * d1;
  const double shear_part = four_d1 * t1 * c * s;
  HexagonForces out;
  out.axial_virial = four_d1 * n1 * c * c + shear_part + 2.0 * n2 * d2;
  out.lateral_virial = four_d1 * n1 * s * s - shear_part;
  out.d_inclined = d1;
  out.d_vertical = d2;
  // Closed (both overlaps >= 0) and 30 deg < alpha < 90 deg.
  const double guard_margin_low = k.cos_alpha_max - c, guard_margin_high = c - k.cos_alpha_min;
  const double guard_margin =
      guard_margin_low < guard_margin_high ? guard_margin_low : guard_margin_high;
  const double in_guard = guard_margin > 0.0 ? 1.0 : 0.0;
  out.contributing = overlap_min < 0.0 ? 0.0 : in_guard;
  return out;
}

// Advances one hexagon so that its geometric lengths reach the targets l_axis (= l1, along n) and
// l_lateral (= l2 or l3). Feeding the difference between target and current geometry, rather
// than the strain increment, removes forward-Euler drift (hmodel.md section 10 step 4).
struct HexagonUpdate {
  HexagonState state;
  HexagonForces forces;
};

// Everything by value: an addressable local in an `omp simd` body becomes a per-lane array and the
// loop is no longer vectorised.
template <bool RecreateOpen = false>
inline __attribute__((always_inline)) HexagonUpdate advance_hexagon(double l_axis, double l_lateral,
                                                                    const HexagonState h,
                                                                    const HexagonConstants k) {
  const double ov1 = h.overlap_inclined, ov2 = h.overlap_vertical;
  const double s = h.sin_alpha, c = h.cos_alpha;
  const double d1 = 2.0 - ov1, d2 = 2.0 - ov2;
  const double overlap_min = ov1 < ov2 ? ov1 : ov2;  // open if negative
  const double n1 = overlap_min < 0.0 ? 0.0 : k.kn * ov1;
  const double t1 = overlap_min < 0.0 ? 0.0 : h.tangential;

  // Drift-corrected length increments (Eq. 9 geometry).
  const double dl_axis = l_axis - (d2 + 2.0 * d1 * c);
  const double dl_lateral = l_lateral - 2.0 * d1 * s;

  // Rows (Eq. 13 with Appendix A): unknowns x = dd1, y = dd2, z = dalpha.
  //  row 1: 2c x + y - 2 d1 s z = dl_axis
  //  row 2: 2s x + 2 d1 c z = dl_lateral
  //  row 3: [c + A g / kn] x - y + (F2 - B g) / kn z = g C / kn, with g = G2 + sin(alpha)
  // y is eliminated with rows 1 + 3, leaving a 2x2 solved by Cramer's rule.
  const double g = k.closure_g2 + s;
  const double f2 = n1 * s - t1 * c;  // external force on a lateral grain (Eq. 10b)
  const double inv_kn = 1.0 / k.kn;
  const double a21 = 2.0 * s, a22 = 2.0 * d1 * c;

  // Elastic predictor: A = 0, B = kt d1, C = 0. Only its trial forces are used: they decide
  // elastic or plastic, then one solve with the blended coefficients gives the increment. The
  // trial is tested multiplied by |det_e|, so that the hexagon needs a single division (the
  // divisions dominate the latency chain of the loop).
  const double a11_e = 3.0 * c;
  const double a12_e = -2.0 * d1 * s + (f2 - k.kt * d1 * g) * inv_kn;
  const double det_e = a11_e * a22 - a12_e * a21;
  const double x_e_times_det = dl_axis * a22 - a12_e * dl_lateral;
  const double z_e_times_det = a11_e * dl_lateral - a21 * dl_axis;
  const double det_e_sign = det_e < 0.0 ? -1.0 : 1.0;

  // Coulomb test on the trial forces (Appendix A, Eq. 40), both sides times |det_e|:
  // T_trial = T1 + kt d1 z_e, N_trial = N1 - kn x_e.
  const double t_trial = (t1 * det_e + k.kt * d1 * z_e_times_det) * det_e_sign;
  const double n_trial = (n1 * det_e - k.kn * x_e_times_det) * det_e_sign;
  const double abs_t_trial = t_trial < 0.0 ? -t_trial : t_trial;
  // Plastic if closed and |T_trial| >= tan(phi_g) N_trial; one comparison on a blended margin.
  const double coulomb_margin = overlap_min < 0.0 ? -1.0 : abs_t_trial - k.tan_phi_g * n_trial;
  const bool plastic = coulomb_margin >= 0.0;
  const double xi = t_trial < 0.0 ? -1.0 : 1.0;  // sign of T_trial (PAPER, Appendix A)

  // Plastic corrector: A = kn xi tan(phi_g), B = 0, C = xi tan(phi_g) N1 - T1 (Eq. 41).
  const double c_term = xi * k.tan_phi_g * n1 - t1;
  const double a11_p = 3.0 * c + xi * k.tan_phi_g * g;
  const double a12_p = -2.0 * d1 * s + f2 * inv_kn;
  const double b1_p = dl_axis + g * c_term * inv_kn;

  const double a11 = plastic ? a11_p : a11_e;
  const double a12 = plastic ? a12_p : a12_e;
  const double b1 = plastic ? b1_p : dl_axis;
  const double det = a11 * a22 - a12 * a21;
  const double abs_det = det < 0.0 ? -det : det;
  const bool regular = abs_det > k.det_min;
  const double inv_det = 1.0 / det;
  const double x_raw = (b1 * a22 - a12 * dl_lateral) * inv_det;
  const double z_raw = (a11 * dl_lateral - a21 * b1) * inv_det;
  const double x = regular ? x_raw : 0.0;
  const double z = regular ? z_raw : 0.0;
  const double y = regular ? dl_axis - 2.0 * c * x + 2.0 * d1 * s * z : 0.0;

  // Contact law, total form for N (delta N = -kn delta d), incremental for T.
  const double ov1_new = ov1 - x;
  const double ov2_new = ov2 - y;
  const double t_elastic = t1 + k.kt * d1 * z;
  const double t_plastic = xi * k.tan_phi_g * (n1 - k.kn * x);
  const double t_new_closed = plastic ? t_plastic : t_elastic;
  const double overlap_min_new = ov1_new < ov2_new ? ov1_new : ov2_new;
  const double t_new = overlap_min_new < 0.0 ? 0.0 : t_new_closed;

  // Rotate (sin, cos) by z: Taylor to z^5 plus a first-order renormalisation, no libm call.
  const double z2 = z * z;
  const double sin_z = z * (1.0 - z2 * (1.0 / 6.0) * (1.0 - z2 * (1.0 / 20.0)));
  const double cos_z = 1.0 - 0.5 * z2 * (1.0 - z2 * (1.0 / 12.0));
  const double s_rot = s * cos_z + c * sin_z;
  const double c_rot = c * cos_z - s * sin_z;
  const double renorm = 1.5 - 0.5 * (s_rot * s_rot + c_rot * c_rot);
  const double s_new = s_rot * renorm, c_new = c_rot * renorm;

  if constexpr (RecreateOpen) {
    // Reactivation::recreate_from_lengths: an open hexagon only follows its imposed lengths; it
    // comes back when a configuration with T1 = 0 and N2 = N1 cos(alpha) (overlap2 = overlap1
    // cos(alpha)) and non-negative overlaps fits them. With o = overlap1:
    //   l2 = 2 (2 - o) sin(alpha),  l1 = 2 - o cos + 2 (2 - o) cos
    //   => g(alpha) = 2 sin - 2 sin cos + 1.5 l2 cos - l1 sin = 0, o = 2 - l2 / (2 sin).
    double sr = s, cr = c;
    for (int iteration = 0; iteration < 3; ++iteration) {
      const double value = 2.0 * sr - 2.0 * sr * cr + 1.5 * l_lateral * cr - l_axis * sr;
      const double slope =
          2.0 * cr - 2.0 * (cr * cr - sr * sr) - 1.5 * l_lateral * sr - l_axis * cr;
      const double dz = -value / slope;
      const double dz2 = dz * dz;
      const double sin_dz = dz * (1.0 - dz2 * (1.0 / 6.0) * (1.0 - dz2 * (1.0 / 20.0)));
      const double cos_dz = 1.0 - 0.5 * dz2 * (1.0 - dz2 * (1.0 / 12.0));
      const double s_next = sr * cos_dz + cr * sin_dz;
      const double c_next = cr * cos_dz - sr * sin_dz;
      const double norm = 1.5 - 0.5 * (s_next * s_next + c_next * c_next);
      sr = s_next * norm;
      cr = c_next * norm;
    }
    const double o = 2.0 - l_lateral / (2.0 * sr);
    // Lanes that were open take the re-created (or still open) configuration, with T = 0.
    const double ov1_r = overlap_min < 0.0 ? o : ov1_new;
    const double ov2_r = overlap_min < 0.0 ? o * cr : ov2_new;
    const double s_r = overlap_min < 0.0 ? sr : s_new;
    const double c_r = overlap_min < 0.0 ? cr : c_new;
    const double t_r = overlap_min < 0.0 ? 0.0 : t_new;
    return {{ov1_r, ov2_r, s_r, c_r, t_r}, hexagon_forces(ov1_r, ov2_r, s_r, c_r, t_r, k)};
  } else {
    return {{ov1_new, ov2_new, s_new, c_new, t_new},
            hexagon_forces(ov1_new, ov2_new, s_new, c_new, t_new, k)};
  }
}

}  // namespace mesosph::micro
