// The hot loop of the 3D-H model. Compiled with -fno-trapping-math (see CMakeLists.txt): under
// GCC 12's default trapping semantics the if-converter refuses to blend the elastic and plastic
// branches and the loop silently stays scalar (notes/meso-kernel-cost.md). The option does not
// change any result; it only lets the compiler evaluate both arms.

#include "solver/micro/mesostructure.hpp"
#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

// Pathological contacts (hmodel.md section 6): apex grains touching when l1 < 2r, and the
// lateral pairs of a hexagon when l2 (or l3) < 2r; linear springs with the contact stiffness.
inline __attribute__((always_inline)) double apex_virial(double l_axis, double kn) {
  const double gap = 2.0 - l_axis;
  return gap > 0.0 ? kn * gap * l_axis : 0.0;
}
inline __attribute__((always_inline)) double lateral_pair_virial(double l_lateral, double kn) {
  const double gap = 2.0 - l_lateral;
  return gap > 0.0 ? 2.0 * kn * gap * l_lateral : 0.0;
}

// The modelling options are template parameters: a run-time blend of both choices would cost
// arithmetic in every lane.
template <bool Assemble, bool PerMesoLabel, bool Polyhedron, bool Recreate>
void advance_all(const OrientationSet& orientations, double* __restrict fields, int stride,
                 const std::array<double, 6>& e, const MesoConstants& k, MesoSums* sums) {
  const auto column = [&](MesoField f) {
    return fields + static_cast<std::ptrdiff_t>(static_cast<int>(f) * stride);
  };
  double* __restrict l_n = column(MesoField::l_n);
  double* __restrict l_t = column(MesoField::l_t);
  double* __restrict l_w = column(MesoField::l_w);
  double* __restrict a_ov1 = column(MesoField::a_overlap_inclined);
  double* __restrict a_ov2 = column(MesoField::a_overlap_vertical);
  double* __restrict a_s = column(MesoField::a_sin_alpha);
  double* __restrict a_c = column(MesoField::a_cos_alpha);
  double* __restrict a_t = column(MesoField::a_tangential);
  double* __restrict b_ov1 = column(MesoField::b_overlap_inclined);
  double* __restrict b_ov2 = column(MesoField::b_overlap_vertical);
  double* __restrict b_s = column(MesoField::b_sin_alpha);
  double* __restrict b_c = column(MesoField::b_cos_alpha);
  double* __restrict b_t = column(MesoField::b_tangential);
  // Frame products as named pointers: an array of pointers would be reloaded from memory every
  // iteration and GCC then refuses to vectorise ("no vectype for stmt").
  const double* __restrict n0 = orientations.product(0, 0);
  const double* __restrict n1 = orientations.product(0, 1);
  const double* __restrict n2 = orientations.product(0, 2);
  const double* __restrict n3 = orientations.product(0, 3);
  const double* __restrict n4 = orientations.product(0, 4);
  const double* __restrict n5 = orientations.product(0, 5);
  const double* __restrict t0 = orientations.product(1, 0);
  const double* __restrict t1 = orientations.product(1, 1);
  const double* __restrict t2 = orientations.product(1, 2);
  const double* __restrict t3 = orientations.product(1, 3);
  const double* __restrict t4 = orientations.product(1, 4);
  const double* __restrict t5 = orientations.product(1, 5);
  const double* __restrict w0 = orientations.product(2, 0);
  const double* __restrict w1 = orientations.product(2, 1);
  const double* __restrict w2 = orientations.product(2, 2);
  const double* __restrict w3 = orientations.product(2, 3);
  const double* __restrict w4 = orientations.product(2, 4);
  const double* __restrict w5 = orientations.product(2, 5);
  const double* __restrict weight = orientations.weights();
  const double e0 = e[0], e1 = e[1], e2 = e[2], e3 = e[3], e4 = e[4], e5 = e[5];
  const HexagonConstants hk = k.hexagon;
  const double volume_scale = k.volume_scale;
  const double kn = hk.kn;

// The loop body, shared by the two loops below (a macro, not a function: GCC 12 only vectorises
// the loop when every array access is visible in it as base[m]).
#define MESOSPH_MESO_STEP_BODY                                                                 \
  /* Eq. 7: delta l_k = -l_k (e_k . delta eps . e_k), compression-positive strain. */          \
  const double strain_n =                                                                      \
      n0[m] * e0 + n1[m] * e1 + n2[m] * e2 + n3[m] * e3 + n4[m] * e4 + n5[m] * e5;             \
  const double strain_t =                                                                      \
      t0[m] * e0 + t1[m] * e1 + t2[m] * e2 + t3[m] * e3 + t4[m] * e4 + t5[m] * e5;             \
  const double strain_w =                                                                      \
      w0[m] * e0 + w1[m] * e1 + w2[m] * e2 + w3[m] * e3 + w4[m] * e4 + w5[m] * e5;             \
  const double ln = l_n[m] * (1.0 - strain_n);                                                 \
  const double lt = l_t[m] * (1.0 - strain_t);                                                 \
  const double lw = l_w[m] * (1.0 - strain_w);                                                 \
  l_n[m] = ln;                                                                                 \
  l_t[m] = lt;                                                                                 \
  l_w[m] = lw;                                                                                 \
  /* Both hexagons receive the same l1 and are otherwise independent (hmodel.md section 4). */ \
  const HexagonUpdate ua = advance_hexagon<Recreate>(                                          \
      ln, lt, HexagonState{a_ov1[m], a_ov2[m], a_s[m], a_c[m], a_t[m]}, hk);                   \
  const HexagonUpdate ub = advance_hexagon<Recreate>(                                          \
      ln, lw, HexagonState{b_ov1[m], b_ov2[m], b_s[m], b_c[m], b_t[m]}, hk);                   \
  a_ov1[m] = ua.state.overlap_inclined;                                                        \
  a_ov2[m] = ua.state.overlap_vertical;                                                        \
  a_s[m] = ua.state.sin_alpha;                                                                 \
  a_c[m] = ua.state.cos_alpha;                                                                 \
  a_t[m] = ua.state.tangential;                                                                \
  b_ov1[m] = ub.state.overlap_inclined;                                                        \
  b_ov2[m] = ub.state.overlap_vertical;                                                        \
  b_s[m] = ub.state.sin_alpha;                                                                 \
  b_c[m] = ub.state.cos_alpha;                                                                 \
  b_t[m] = ub.state.tangential;                                                                \
  const HexagonForces ha = ua.forces;                                                          \
  const HexagonForces hb = ub.forces;                                                          \
  /* Label per meso-structure: an open hexagon removes both; per hexagon: only itself. */      \
  const double fa = PerMesoLabel ? ha.contributing * hb.contributing : ha.contributing;        \
  const double fb = PerMesoLabel ? fa : hb.contributing;                                       \
  const double vnn = fa * ha.axial_virial + fb * hb.axial_virial + apex_virial(ln, kn);        \
  const double vtt = fa * ha.lateral_virial + lateral_pair_virial(lt, kn);                     \
  const double vww = fb * hb.lateral_virial + lateral_pair_virial(lw, kn);                     \
  const double polyhedron = lt * lw * (ln + ha.d_vertical + hb.d_vertical) * (1.0 / 6.0);      \
  const double box = ln * lt * lw;                                                             \
  const double volume = volume_scale * (Polyhedron ? polyhedron : box);                        \
  const double wm = weight[m];

  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0, s5 = 0.0, vol = 0.0, act = 0.0;
  if constexpr (Assemble) {
#pragma omp simd reduction(+ : s0, s1, s2, s3, s4, s5, vol, act)
    for (int m = 0; m < stride; ++m) {
      MESOSPH_MESO_STEP_BODY
      // Eq. 17 numerator: sum w P^T diag(V~ sigma~) P (off-diagonal products carry a factor 2).
      s0 += wm * (vnn * n0[m] + vtt * t0[m] + vww * w0[m]);
      s1 += wm * (vnn * n1[m] + vtt * t1[m] + vww * w1[m]);
      s2 += wm * (vnn * n2[m] + vtt * t2[m] + vww * w2[m]);
      s3 += wm * (vnn * n3[m] + vtt * t3[m] + vww * w3[m]);
      s4 += wm * (vnn * n4[m] + vtt * t4[m] + vww * w4[m]);
      s5 += wm * (vnn * n5[m] + vtt * t5[m] + vww * w5[m]);
      vol += wm * volume;
      act += wm * 0.5 * (fa + fb);
    }
  } else {
    // Intermediate sub-steps: no stress assembly (hmodel.md section 10 needs it after the last
    // one only); the contribution arithmetic is dead code here and removed by the compiler. No
    // reduction clause: unused private copies would leave memsets in the body and block it.
#pragma omp simd
    for (int m = 0; m < stride; ++m) {
      MESOSPH_MESO_STEP_BODY
      static_cast<void>(vnn), static_cast<void>(vtt), static_cast<void>(vww);
      static_cast<void>(volume), static_cast<void>(wm);
    }
  }
#undef MESOSPH_MESO_STEP_BODY
  if constexpr (Assemble) {
    sums->virial = {s0, s1, s2, 0.5 * s3, 0.5 * s4, 0.5 * s5};
    sums->volume = vol;
    sums->active = act;
  }
}

}  // namespace

void advance_mesostructures(const OrientationSet& orientations, double* fields, int stride,
                            const std::array<double, 6>& strain_compression,
                            const MesoConstants& constants, MesoSums* sums) {
  const bool per_meso = constants.label_per_mesostructure != 0.0;
  const bool polyhedron = constants.volume_polyhedron != 0.0;
  const auto run = [&]<bool PerMeso, bool Poly>() {
    if (constants.recreate_open_hexagons) {
      if (sums != nullptr) {
        advance_all<true, PerMeso, Poly, true>(orientations, fields, stride, strain_compression,
                                               constants, sums);
      } else {
        advance_all<false, PerMeso, Poly, true>(orientations, fields, stride, strain_compression,
                                                constants, nullptr);
      }
    } else if (sums != nullptr) {
      advance_all<true, PerMeso, Poly, false>(orientations, fields, stride, strain_compression,
                                              constants, sums);
    } else {
      advance_all<false, PerMeso, Poly, false>(orientations, fields, stride, strain_compression,
                                               constants, nullptr);
    }
  };
  if (per_meso && polyhedron) {
    run.template operator()<true, true>();
  } else if (per_meso) {
    run.template operator()<true, false>();
  } else if (polyhedron) {
    run.template operator()<false, true>();
  } else {
    run.template operator()<false, false>();
  }
}

}  // namespace mesosph::micro
