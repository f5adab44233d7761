#pragma once
// The 10-grain meso-structure: two hexagons sharing the apex grains (hmodel.md section 2),
// strain localisation (Eq. 7), Love-Weber (Eq. 20), volume (hmodel.md section 7) and the
// vectorised loop over all meso-structures of one RVE.

#include <array>

#include "solver/micro/hexagon.hpp"
#include "solver/micro/orientations.hpp"

namespace mesosph::micro {

// A newborn meso-structure (d = 2r, alpha1 = alpha2 = alpha, no force): its imposed lengths (Eq. 9)
// and opening angle. The virgin one (alpha0 from e0) in the model's constants; under
// Reactivation::renew_at_void_ratio, RveModel sets alpha from the RVE's void ratio at each update.
struct VirginMesostructure {
  double l_axis = 0.0;     // l1 = 2 (1 + 2 cos(alpha0))
  double l_lateral = 0.0;  // l2 = l3 = 4 sin(alpha0)
  double sin_alpha = 0.0, cos_alpha = 1.0;
};

struct MesoConstants {
  HexagonConstants hexagon;
  double label_per_mesostructure = 1.0;  // 1: per meso-structure, 0: per hexagon (FailureLabel)
  double volume_polyhedron = 1.0;        // 1: polyhedron, 0: box (MesoVolume); exactly 0 or 1
  bool recreate_open_hexagons = false;   // Reactivation::recreate_from_lengths
  bool renew_failed = false;             // replace failed meso-structures by `virgin`
  VirginMesostructure virgin;
  double volume_scale = 1.0;  // multiplies V~ (a check: 2 V~ must halve the stress)
};

// Weighted sums over the orientations (Eqs. 17-18 numerator and denominator), compression-positive:
// sum_m w_m P_m^T (V~ sigma~)_m P_m as (xx, yy, zz, xy, xz, yz), sum_m w_m V~_m, and the weighted
// share of contributing meso-structures.
struct MesoSums {
  std::array<double, 6> virial{};
  double volume = 0.0;
  double active = 0.0;
};

// The share of one block of meso_block orientations in MesoSums::volume and ::active, for the
// wait of open blocks (RveState::blocks).
struct BlockSums {
  double volume = 0.0;
  double active = 0.0;
};

// Blocks [first, first + count) of an RVE's state (count < 0: to the end).
struct BlockRange {
  int first = 0;
  int count = -1;
};

// How far (r) a meso-structure is from carrying stress: the opening its open hexagons must close
// before it contributes to Eq. 17 (per meso-structure: both hexagons; per hexagon: either), and
// the gaps of its pathological contacts (l < 2r). 0 or less where it contributes or may.
inline __attribute__((always_inline)) double closure_gap(double a_ov1, double a_ov2, double b_ov1,
                                                         double b_ov2, double ln, double lt,
                                                         double lw, bool per_mesostructure) {
  const double a_min = a_ov1 < a_ov2 ? a_ov1 : a_ov2;
  const double b_min = b_ov1 < b_ov2 ? b_ov1 : b_ov2;
  const double a_gap = a_min < 0.0 ? -a_min : 0.0;
  const double b_gap = b_min < 0.0 ? -b_min : 0.0;
  const double label_gap =
      per_mesostructure ? (a_gap > b_gap ? a_gap : b_gap) : (a_gap < b_gap ? a_gap : b_gap);
  const double shortest = ln < lt ? (ln < lw ? ln : lw) : (lt < lw ? lt : lw);
  const double pathological_gap = shortest - 2.0;
  return label_gap < pathological_gap ? label_gap : pathological_gap;
}
inline __attribute__((always_inline)) double longest_length(double ln, double lt, double lw) {
  return ln > lt ? (ln > lw ? ln : lw) : (lt > lw ? lt : lw);
}

// The least closure gap of an RVE's meso-structures and their longest imposed length (r), both
// over orientations of non-zero weight: what the lazy rule of stress-free RVEs needs
// (RveState::free_strain). A pass of its own over the fields, not a reduction in the update:
// only an RVE left with no contributing meso-structure can have a positive gap, and the update
// would otherwise pay for it in every RVE (mesostructure_kernel.cpp).
struct ClosureReach {
  double gap = 0.0;
  double longest_length = 0.0;
};
ClosureReach closure_reach(const OrientationSet& orientations, const double* fields, int stride,
                           bool per_mesostructure, BlockRange range = {});

// Volume of the virgin meso-structure (d = 2r, alpha1 = alpha2 = alpha0), r^3:
// (16/3) sin^2(alpha0) (3 + 2 cos(alpha0)) for the polyhedron.
double virgin_volume(double alpha0, double volume_polyhedron);

// One sub-step for every meso-structure of an RVE (fields: see RveState, blocked by meso_index,
// `stride` orientations), or of the blocks in `range`.
// strain_compression: compression-positive strain increment (xx, yy, zz, xy, xz, yz), tensor
// components. If `sums` is not null, the stress sums (over the range) after the step are written
// there, and if `block_sums` is not null as well, each block's share in them at block_sums[b],
// b the block's index in the state.
// This is the hot loop; it lives in mesostructure_kernel.cpp (compiled for vectorisation).
void advance_mesostructures(const OrientationSet& orientations, double* fields, int stride,
                            const std::array<double, 6>& strain_compression,
                            const MesoConstants& constants, MesoSums* sums, BlockRange range = {},
                            BlockSums* block_sums = nullptr);

// Love-Weber read-out of one meso-structure from its fields (scalar; same arithmetic as the
// kernel's assembly). Outputs are compression-positive, local frame.
struct MesoVirial {
  double nn = 0.0, tt = 0.0, ww = 0.0;    // V~ sigma~ (Pa r^3)
  double volume = 0.0;                    // V~ (r^3)
  double weight_a = 0.0, weight_b = 0.0;  // 0/1 factors of each hexagon's terms in Eq. 17
  HexagonForces a{}, b{};
};
MesoVirial mesostructure_virial(const double* fields, int m, const MesoConstants& constants);

}  // namespace mesosph::micro
