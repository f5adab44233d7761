#pragma once
// Capillary bridges at low water content (Eqs. 27-35), with the corrections of hmodel.md
// section 12: Eq. 32's argument is (V_w* - 4 V_v*) / 8, and the no-contact condition between
// vertical and inclined bridges is beta_v < pi - alpha - beta_i.
// Capillary forces enter Love-Weber only (Eq. 34), never the hexagon equations.

#include "solver/micro/aligned.hpp"
#include "solver/micro/parameters.hpp"

namespace mesosph::micro {

inline constexpr double water_surface_tension = 0.073;     // N/m, air-water at 20 C (Eq. 22)
inline constexpr double solid_to_water_unit_weight = 2.4;  // gamma_s / gamma_w (Eq. 28)

// Eq. 27: dimensionless capillary force F* = F_c / (gamma r) between two touching grains of
// radius r for a bridge of dimensionless volume V* = V / r^3.
double capillary_force_star(double bridge_volume_star);
// Eq. 27: half-filling angle beta (degrees) of that bridge.
double half_filling_angle_deg(double bridge_volume_star);
// Inverse of half_filling_angle_deg.
double bridge_volume_for_angle_deg(double beta_deg);
// V* where the quartic of Eq. 27 has its minimum (about 1.85): the end of its decreasing branch.
double capillary_force_fit_limit();
// Eq. 28: water volume per meso-structure, V_w* = w_c V_s* gamma_s / gamma_w, V_s* = 40 pi / 3.
double mesostructure_water_volume_star(double water_content);

struct CapillarySplit {
  double inclined_volume_star = 0.0;   // V_i*, each of the 8 inclined bridges
  double vertical_volume_star = 0.0;   // V_v*, each of the 4 vertical bridges
  double unbridged_volume_star = 0.0;  // water that fits in no bridge (both limits reached)
  double beta_inclined_deg = 0.0, beta_vertical_deg = 0.0;
  bool inclined_limited = false;  // inclined bridges at their coalescence limit (Eq. 33, first)
  bool vertical_limited = false;  // vertical bridges at theirs (Eq. 33, second, corrected)
  double inclined_force_star = 0.0, vertical_force_star = 0.0;  // F* per bridge
};

// Eqs. 29-33: the energy minimum V_i* = V_v* = V_w*/12 unless inclined bridges would touch; then
// V_i* is reduced to its limit and the rest goes to the vertical bridges (up to their own limit).
// alpha = (alpha1 + alpha2) / 2 and d = 2r (Eq. 30).
CapillarySplit split_capillary_water(double water_volume_star, double alpha, CapillaryFit fit);

// Attractive bridge forces of a meso-structure in the model's units (Pa r^2, r = 1), i.e.
// F* gamma / r with r the physical grain radius. Positive magnitudes.
class CapillaryModel {
 public:
  explicit CapillaryModel(const MicroParameters& parameters);
  struct Forces {
    double inclined = 0.0, vertical = 0.0;                          // Pa r^2
    double inclined_volume_star = 0.0, vertical_volume_star = 0.0;  // V* of each bridge
  };
  // From the mean opening angle alpha = (alpha1 + alpha2) / 2 (Eq. 30), through
  // split_capillary_water: the reference.
  Forces bridge_forces(double alpha_mean) const;
  // The same forces from the two hexagons' opening angles as (sin, cos): the block form below
  // for a single meso-structure.
  Forces bridge_forces(double sin_a, double cos_a, double sin_b, double cos_b) const;
  // The same for a block of simd_width_doubles meso-structures, each argument pointing at that
  // many consecutive values, as the stress update needs them. Equal to the reference up to
  // rounding: the coalescence tests of Eq. 33 compare cosines and volumes instead of angles,
  // the vertical limit is evaluated only where a bound shows it may bind, and the inclined
  // limit's acos and pow go through the vector math of vector_math.hpp (within 4 ulp). Of the
  // reference's two atan2, cos, acos and five pow per meso-structure, one vector acos and one
  // vector pow per block remain, and an atan2 and a pow where the vertical limit may bind.
  struct ForceBlock {
    alignas(simd_alignment) double inclined[simd_width_doubles];
    alignas(simd_alignment) double vertical[simd_width_doubles];
    alignas(simd_alignment) double inclined_volume_star[simd_width_doubles];
    alignas(simd_alignment) double vertical_volume_star[simd_width_doubles];
  };
  void bridge_forces(const double* sin_a, const double* cos_a, const double* sin_b,
                     const double* cos_b, ForceBlock& out) const;
  // A bridge holds while the gap d - 2r of its contact stays below the rupture distance
  // V*^(1/3) (Lian et al. 1993, zero contact angle), tested as gap^3 <= V* without a cbrt
  // (one comparison of a select, which vectorises).
  static bool holds(double gap, double volume_star) {
    return (gap > 0.0 ? gap * gap * gap : 0.0) <= volume_star;
  }
  double water_volume_star() const { return water_volume_star_; }

 private:
  double force_star(double volume_star) const;

  double water_volume_star_ = 0.0;
  double force_unit_ = 0.0;  // gamma / r (Pa)
  CapillaryFit fit_ = CapillaryFit::clamp_at_minimum;
  // The energy minimum V_i* = V_v* = V_w*/12 and its half-filling angle (Eqs. 27, 32).
  double even_volume_star_ = 0.0, even_angle_deg_ = 0.0, cos_even_angle_ = 1.0;
  // cos(alpha1 + alpha2) above which the vertical bridges cannot reach Eq. 33's limit, with the
  // inclined bridges at the energy minimum and at their own limit (-1: always, 2: never).
  double vertical_free_above_even_ = 2.0, vertical_free_above_limited_ = 2.0;
  double fit_limit_ = 0.0;  // capillary_force_fit_limit()
};

}  // namespace mesosph::micro
