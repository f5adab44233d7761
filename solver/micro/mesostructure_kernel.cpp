// The hot loop of the 3D-H model. Compiled with -fno-trapping-math (see CMakeLists.txt): under
// GCC 12's default trapping semantics the if-converter refuses to blend the elastic and plastic
// branches and the loop silently stays scalar (notes/meso-kernel-cost.md). The option does not
// change any result; it only lets the compiler evaluate both arms. It is also compiled with
// -fschedule-insns -fsched-pressure, which interleaves the two hexagons' dependency chains.

#include "solver/micro/mesostructure.hpp"

#include <algorithm>
#include <limits>

#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

// Software prefetch distance in blocks of the state (832 B each). Measured on 2 Zen 5 cores with
// 500 orientations per particle, state out of cache: 4 blocks is the fastest, 2 and 8 are about
// 7 % slower, 16 slower still.
constexpr int prefetch_blocks = 4;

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

// Reactivation::renew_at_void_ratio: the hexagon of a renewed meso-structure takes the newborn
// geometry (d = 2r, the birth angle, no force): in contact, so counted as contributing, and
// carrying nothing until compressed. Field by field, so that the selects stay in vector registers.
inline __attribute__((always_inline)) HexagonUpdate renewed(const HexagonUpdate u, bool renew,
                                                            const VirginMesostructure v) {
  HexagonUpdate out = u;
  out.state.overlap_inclined = renew ? 0.0 : u.state.overlap_inclined;
  out.state.overlap_vertical = renew ? 0.0 : u.state.overlap_vertical;
  out.state.sin_alpha = renew ? v.sin_alpha : u.state.sin_alpha;
  out.state.cos_alpha = renew ? v.cos_alpha : u.state.cos_alpha;
  out.state.tangential = renew ? 0.0 : u.state.tangential;
  out.forces.axial_virial = renew ? 0.0 : u.forces.axial_virial;
  out.forces.lateral_virial = renew ? 0.0 : u.forces.lateral_virial;
  out.forces.d_inclined = renew ? 2.0 : u.forces.d_inclined;
  out.forces.d_vertical = renew ? 2.0 : u.forces.d_vertical;
  out.forces.contributing = renew ? 1.0 : u.forces.contributing;
  return out;
}

// The modelling options are template parameters: a run-time blend of both choices would cost
// arithmetic in every lane.
template <bool Assemble, bool PerMesoLabel, bool Polyhedron, bool Recreate, bool Renew,
          bool BlockShares = false>
void advance_all(const OrientationSet& orientations, double* __restrict fields, int stride,
                 const std::array<double, 6>& e, const MesoConstants& k, MesoSums* sums,
                 BlockRange range, BlockSums* block_sums) {
  // Offsets of the fields inside one block of the state (see meso_index).
  constexpr auto offset = [](MesoField f) { return static_cast<int>(f) * meso_block; };
  // Frame products as named pointers: an array of pointers would be reloaded from memory every
  // iteration and GCC then refuses to vectorise ("no vectype for stmt").
  const double* const n0_all = orientations.product(0, 0);
  const double* const n1_all = orientations.product(0, 1);
  const double* const n2_all = orientations.product(0, 2);
  const double* const n3_all = orientations.product(0, 3);
  const double* const n4_all = orientations.product(0, 4);
  const double* const n5_all = orientations.product(0, 5);
  const double* const t0_all = orientations.product(1, 0);
  const double* const t1_all = orientations.product(1, 1);
  const double* const t2_all = orientations.product(1, 2);
  const double* const t3_all = orientations.product(1, 3);
  const double* const t4_all = orientations.product(1, 4);
  const double* const t5_all = orientations.product(1, 5);
  const double* const w0_all = orientations.product(2, 0);
  const double* const w1_all = orientations.product(2, 1);
  const double* const w2_all = orientations.product(2, 2);
  const double* const w3_all = orientations.product(2, 3);
  const double* const w4_all = orientations.product(2, 4);
  const double* const w5_all = orientations.product(2, 5);
  const double* const weight_all = orientations.weights();
  const double e0 = e[0], e1 = e[1], e2 = e[2], e3 = e[3], e4 = e[4], e5 = e[5];
  const HexagonConstants hk = k.hexagon;
  const double volume_scale = k.volume_scale;
  const double kn = hk.kn;
  const VirginMesostructure virgin = k.virgin;

// The loop body, shared by the two loops below (a macro, not a function: GCC 12 only vectorises
// the loop when every array access is visible in it as base[m]).
#define MESOSPH_MESO_STEP_BODY                                                                   \
  /* Eq. 7: delta l_k = -l_k (e_k . delta eps . e_k), compression-positive strain. */            \
  const double strain_n =                                                                        \
      n0[m] * e0 + n1[m] * e1 + n2[m] * e2 + n3[m] * e3 + n4[m] * e4 + n5[m] * e5;               \
  const double strain_t =                                                                        \
      t0[m] * e0 + t1[m] * e1 + t2[m] * e2 + t3[m] * e3 + t4[m] * e4 + t5[m] * e5;               \
  const double strain_w =                                                                        \
      w0[m] * e0 + w1[m] * e1 + w2[m] * e2 + w3[m] * e3 + w4[m] * e4 + w5[m] * e5;               \
  const double ln_imposed = l_n[m] * (1.0 - strain_n);                                           \
  const double lt_imposed = l_t[m] * (1.0 - strain_t);                                           \
  const double lw_imposed = l_w[m] * (1.0 - strain_w);                                           \
  /* Both hexagons receive the same l1 and are otherwise independent (hmodel.md section 4). */   \
  const HexagonUpdate ua_step = advance_hexagon<Recreate>(                                       \
      ln_imposed, lt_imposed, HexagonState{a_ov1[m], a_ov2[m], a_s[m], a_c[m], a_t[m]}, hk);     \
  const HexagonUpdate ub_step = advance_hexagon<Recreate>(                                       \
      ln_imposed, lw_imposed, HexagonState{b_ov1[m], b_ov2[m], b_s[m], b_c[m], b_t[m]}, hk);     \
  /* Reactivation::renew_at_void_ratio: a failed meso-structure is replaced by a newborn one. */ \
  const bool renew = Renew && ua_step.forces.contributing * ub_step.forces.contributing < 0.5;   \
  const double ln = renew ? virgin.l_axis : ln_imposed;                                          \
  const double lt = renew ? virgin.l_lateral : lt_imposed;                                       \
  const double lw = renew ? virgin.l_lateral : lw_imposed;                                       \
  const HexagonUpdate ua = renewed(ua_step, renew, virgin);                                      \
  const HexagonUpdate ub = renewed(ub_step, renew, virgin);                                      \
  l_n[m] = ln;                                                                                   \
  l_t[m] = lt;                                                                                   \
  l_w[m] = lw;                                                                                   \
  a_ov1[m] = ua.state.overlap_inclined;                                                          \
  a_ov2[m] = ua.state.overlap_vertical;                                                          \
  a_s[m] = ua.state.sin_alpha;                                                                   \
  a_c[m] = ua.state.cos_alpha;                                                                   \
  a_t[m] = ua.state.tangential;                                                                  \
  b_ov1[m] = ub.state.overlap_inclined;                                                          \
  b_ov2[m] = ub.state.overlap_vertical;                                                          \
  b_s[m] = ub.state.sin_alpha;                                                                   \
  b_c[m] = ub.state.cos_alpha;                                                                   \
  b_t[m] = ub.state.tangential;                                                                  \
  const HexagonForces ha = ua.forces;                                                            \
  const HexagonForces hb = ub.forces;                                                            \
  /* Label per meso-structure: an open hexagon removes both; per hexagon: only itself. */        \
  const double fa = PerMesoLabel ? ha.contributing * hb.contributing : ha.contributing;          \
  const double fb = PerMesoLabel ? fa : hb.contributing;                                         \
  const double vnn = fa * ha.axial_virial + fb * hb.axial_virial + apex_virial(ln, kn);          \
  const double vtt = fa * ha.lateral_virial + lateral_pair_virial(lt, kn);                       \
  const double vww = fb * hb.lateral_virial + lateral_pair_virial(lw, kn);                       \
  const double polyhedron = lt * lw * (ln + ha.d_vertical + hb.d_vertical) * (1.0 / 6.0);        \
  const double box = ln * lt * lw;                                                               \
  const double volume = volume_scale * (Polyhedron ? polyhedron : box);                          \
  const double wm = weight[m];

  // Pointers of one block, for the body above: the state of the block, and the shared frame
  // products and weights of its orientations (these stay structure-of-arrays: they are read only
  // and shared by all particles, so they live in L2).
#define MESOSPH_MESO_BLOCK_POINTERS                                                             \
  double* __restrict const base = fields + static_cast<std::ptrdiff_t>(b) * meso_block_doubles; \
  const std::ptrdiff_t first = static_cast<std::ptrdiff_t>(b) * meso_block;                     \
  double* __restrict const l_n = base + offset(MesoField::l_n);                                 \
  double* __restrict const l_t = base + offset(MesoField::l_t);                                 \
  double* __restrict const l_w = base + offset(MesoField::l_w);                                 \
  double* __restrict const a_ov1 = base + offset(MesoField::a_overlap_inclined);                \
  double* __restrict const a_ov2 = base + offset(MesoField::a_overlap_vertical);                \
  double* __restrict const a_s = base + offset(MesoField::a_sin_alpha);                         \
  double* __restrict const a_c = base + offset(MesoField::a_cos_alpha);                         \
  double* __restrict const a_t = base + offset(MesoField::a_tangential);                        \
  double* __restrict const b_ov1 = base + offset(MesoField::b_overlap_inclined);                \
  double* __restrict const b_ov2 = base + offset(MesoField::b_overlap_vertical);                \
  double* __restrict const b_s = base + offset(MesoField::b_sin_alpha);                         \
  double* __restrict const b_c = base + offset(MesoField::b_cos_alpha);                         \
  double* __restrict const b_t = base + offset(MesoField::b_tangential);                        \
  const double* __restrict const n0 = n0_all + first;                                           \
  const double* __restrict const n1 = n1_all + first;                                           \
  const double* __restrict const n2 = n2_all + first;                                           \
  const double* __restrict const n3 = n3_all + first;                                           \
  const double* __restrict const n4 = n4_all + first;                                           \
  const double* __restrict const n5 = n5_all + first;                                           \
  const double* __restrict const t0 = t0_all + first;                                           \
  const double* __restrict const t1 = t1_all + first;                                           \
  const double* __restrict const t2 = t2_all + first;                                           \
  const double* __restrict const t3 = t3_all + first;                                           \
  const double* __restrict const t4 = t4_all + first;                                           \
  const double* __restrict const t5 = t5_all + first;                                           \
  const double* __restrict const w0 = w0_all + first;                                           \
  const double* __restrict const w1 = w1_all + first;                                           \
  const double* __restrict const w2 = w2_all + first;                                           \
  const double* __restrict const w3 = w3_all + first;                                           \
  const double* __restrict const w4 = w4_all + first;                                           \
  const double* __restrict const w5 = w5_all + first;                                           \
  const double* __restrict const weight = weight_all + first;

  const int first_block = range.first;
  const int end_block = range.count < 0 ? stride / meso_block : range.first + range.count;
  // The state is one sequential stream, but the hardware prefetcher stops at every 4 KB page
  // (five blocks) and has to retrain, so on its own a single stream keeps few misses in flight:
  // without the software prefetch the blocked layout is 1.8 times slower out of cache than the
  // field-major one. Write intent, as every line is written back. The last block is asked for
  // again near the end rather than reading past the particle's state.
  const auto prefetch_ahead = [&](int b) {
    const int ahead = b + prefetch_blocks < end_block ? b + prefetch_blocks : end_block - 1;
    const double* const block = fields + static_cast<std::ptrdiff_t>(ahead) * meso_block_doubles;
    for (int line = 0; line < meso_block_doubles; line += meso_block) {
      __builtin_prefetch(block + line, 1);
    }
  };
  if constexpr (Assemble) {
    // One partial sum per lane, carried across the blocks in memory (L1): a reduction clause on
    // the 8-lane loop would reduce horizontally in every block. Lane j sums orientations j, j + 8,
    // ... in order and the lanes are then added in order, which is how GCC evaluates an `omp simd`
    // reduction over all orientations: the sums do not depend on the layout.
    alignas(simd_alignment) double s0[meso_block] = {}, s1[meso_block] = {}, s2[meso_block] = {},
                                   s3[meso_block] = {}, s4[meso_block] = {}, s5[meso_block] = {},
                                   vol[meso_block] = {}, act[meso_block] = {};
    // The block's own shares, for BlockSums: stored, not summed, so that the totals' arithmetic
    // is the same with and without them.
    alignas(simd_alignment) double block_vol[meso_block], block_act[meso_block];
    const auto lanes = [](const double* lane) {
      double total = 0.0;
      for (int m = 0; m < meso_block; ++m) total += lane[m];
      return total;
    };
    for (int b = first_block; b < end_block; ++b) {
      prefetch_ahead(b);
      MESOSPH_MESO_BLOCK_POINTERS
#pragma omp simd simdlen(8)
      for (int m = 0; m < meso_block; ++m) {
        MESOSPH_MESO_STEP_BODY
        // Eq. 17 numerator: sum w P^T diag(V~ sigma~) P (off-diagonal products carry a factor 2).
        s0[m] += wm * (vnn * n0[m] + vtt * t0[m] + vww * w0[m]);
        s1[m] += wm * (vnn * n1[m] + vtt * t1[m] + vww * w1[m]);
        s2[m] += wm * (vnn * n2[m] + vtt * t2[m] + vww * w2[m]);
        s3[m] += wm * (vnn * n3[m] + vtt * t3[m] + vww * w3[m]);
        s4[m] += wm * (vnn * n4[m] + vtt * t4[m] + vww * w4[m]);
        s5[m] += wm * (vnn * n5[m] + vtt * t5[m] + vww * w5[m]);
        const double volume_share = wm * volume;
        const double active_share = wm * 0.5 * (fa + fb);
        vol[m] += volume_share;
        act[m] += active_share;
        if constexpr (BlockShares) {
          block_vol[m] = volume_share;
          block_act[m] = active_share;
        }
      }
      if constexpr (BlockShares) block_sums[b] = {lanes(block_vol), lanes(block_act)};
    }
    sums->virial = {lanes(s0),       lanes(s1),       lanes(s2),
                    0.5 * lanes(s3), 0.5 * lanes(s4), 0.5 * lanes(s5)};
    sums->volume = lanes(vol);
    sums->active = lanes(act);
  } else {
    // Intermediate sub-steps: no stress assembly (hmodel.md section 10 needs it after the last
    // one only); the contribution arithmetic is dead code here and removed by the compiler.
    for (int b = first_block; b < end_block; ++b) {
      prefetch_ahead(b);
      MESOSPH_MESO_BLOCK_POINTERS
#pragma omp simd simdlen(8)
      for (int m = 0; m < meso_block; ++m) {
        MESOSPH_MESO_STEP_BODY
        static_cast<void>(vnn), static_cast<void>(vtt), static_cast<void>(vww);
        static_cast<void>(volume), static_cast<void>(wm);
      }
    }
  }
#undef MESOSPH_MESO_BLOCK_POINTERS
#undef MESOSPH_MESO_STEP_BODY
}

}  // namespace

ClosureReach closure_reach(const OrientationSet& orientations, const double* fields, int stride,
                           bool per_mesostructure, BlockRange range) {
  constexpr auto offset = [](MesoField f) { return static_cast<int>(f) * meso_block; };
  const double* const weight_all = orientations.weights();
  alignas(simd_alignment) double gap[meso_block], longest[meso_block] = {};
  for (int m = 0; m < meso_block; ++m) gap[m] = std::numeric_limits<double>::infinity();
  const int end_block = range.count < 0 ? stride / meso_block : range.first + range.count;
  for (int b = range.first; b < end_block; ++b) {
    const double* __restrict const base =
        fields + static_cast<std::ptrdiff_t>(b) * meso_block_doubles;
    const double* __restrict const l_n = base + offset(MesoField::l_n);
    const double* __restrict const l_t = base + offset(MesoField::l_t);
    const double* __restrict const l_w = base + offset(MesoField::l_w);
    const double* __restrict const a_ov1 = base + offset(MesoField::a_overlap_inclined);
    const double* __restrict const a_ov2 = base + offset(MesoField::a_overlap_vertical);
    const double* __restrict const b_ov1 = base + offset(MesoField::b_overlap_inclined);
    const double* __restrict const b_ov2 = base + offset(MesoField::b_overlap_vertical);
    const double* __restrict const weight =
        weight_all + static_cast<std::ptrdiff_t>(b) * meso_block;
#pragma omp simd simdlen(8)
    for (int m = 0; m < meso_block; ++m) {
      // Padding orientations (zero weight) stay virgin, in contact: they must not count.
      const double gap_m = closure_gap(a_ov1[m], a_ov2[m], b_ov1[m], b_ov2[m], l_n[m], l_t[m],
                                       l_w[m], per_mesostructure);
      const double gap_counted = weight[m] > 0.0 ? gap_m : gap[m];
      gap[m] = gap_counted < gap[m] ? gap_counted : gap[m];
      const double length_m = weight[m] > 0.0 ? longest_length(l_n[m], l_t[m], l_w[m]) : 0.0;
      longest[m] = length_m > longest[m] ? length_m : longest[m];
    }
  }
  return {*std::min_element(gap, gap + meso_block),
          *std::max_element(longest, longest + meso_block)};
}

void advance_mesostructures(const OrientationSet& orientations, double* fields, int stride,
                            const std::array<double, 6>& strain_compression,
                            const MesoConstants& constants, MesoSums* sums, BlockRange range,
                            BlockSums* block_sums) {
  const bool per_meso = constants.label_per_mesostructure != 0.0;
  const bool polyhedron = constants.volume_polyhedron != 0.0;
  const auto run = [&]<bool PerMeso, bool Poly>() {
    const auto with = [&]<bool Recreate, bool Renew>() {
      if constexpr (!Recreate && !Renew) {
        // Only where blocks can wait (RveModel::has_free_strain_bound): the block shares cost a
        // store and two horizontal sums per block, paid only when asked for.
        if (sums != nullptr && block_sums != nullptr) {
          advance_all<true, PerMeso, Poly, false, false, true>(
              orientations, fields, stride, strain_compression, constants, sums, range, block_sums);
          return;
        }
      }
      if (sums != nullptr) {
        advance_all<true, PerMeso, Poly, Recreate, Renew>(
            orientations, fields, stride, strain_compression, constants, sums, range, nullptr);
      } else {
        advance_all<false, PerMeso, Poly, Recreate, Renew>(
            orientations, fields, stride, strain_compression, constants, nullptr, range, nullptr);
      }
    };
    if (constants.recreate_open_hexagons) {
      with.template operator()<true, false>();
    } else if (constants.renew_failed) {
      with.template operator()<false, true>();
    } else {
      with.template operator()<false, false>();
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
