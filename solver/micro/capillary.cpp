#include "solver/micro/capillary.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/micro/vector_math.hpp"

namespace mesosph::micro {
namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double filling_coefficient_deg = 68.0;  // Eq. 27
constexpr double filling_exponent = 0.293;        // Eq. 27
// Keeps the skip of Eq. 33's vertical limit clear of the rounding at its threshold.
constexpr double free_threshold_margin = 1e-9;

double force_fit_derivative(double v) {
  return ((4.0 * 0.701 * v - 3.0 * 3.167) * v + 2.0 * 5.150) * v - 4.290;
}
}  // namespace

double capillary_force_star(double v) {
  return (((0.701 * v - 3.167) * v + 5.150) * v - 4.290) * v + 5.380;
}

double half_filling_angle_deg(double v) {
  return filling_coefficient_deg * std::pow(std::max(v, 0.0), filling_exponent);
}

double bridge_volume_for_angle_deg(double beta_deg) {
  return std::pow(std::max(beta_deg, 0.0) / filling_coefficient_deg, 1.0 / filling_exponent);
}

double capillary_force_fit_limit() {
  static const double limit = [] {
    double low = 1.0, high = 3.0;  // derivative < 0 at 1, > 0 at 3
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (low + high);
      (force_fit_derivative(mid) < 0.0 ? low : high) = mid;
    }
    return 0.5 * (low + high);
  }();
  return limit;
}

double mesostructure_water_volume_star(double water_content) {
  const double solid_volume_star = 40.0 * pi / 3.0;  // 10 grains
  return water_content * solid_volume_star * solid_to_water_unit_weight;
}

CapillarySplit split_capillary_water(double water_volume_star, double alpha, CapillaryFit fit) {
  CapillarySplit split;
  if (!(water_volume_star > 0.0)) return split;
  // Eq. 32 (corrected) vanishes at V_i* = V_v* = V_w*/12: the unconstrained energy minimum.
  split.inclined_volume_star = water_volume_star / 12.0;
  split.vertical_volume_star = water_volume_star / 12.0;
  // Eq. 33, first condition: two inclined bridges on an apex grain stay apart.
  const double cos_alpha = std::cos(alpha);
  const double beta_inclined_limit_deg =
      std::acos(std::sqrt(0.5 * (1.0 + cos_alpha * cos_alpha))) / deg;
  if (half_filling_angle_deg(split.inclined_volume_star) > beta_inclined_limit_deg) {
    split.inclined_limited = true;
    split.inclined_volume_star = bridge_volume_for_angle_deg(beta_inclined_limit_deg);
    split.vertical_volume_star = (water_volume_star - 8.0 * split.inclined_volume_star) / 4.0;
  }
  split.beta_inclined_deg = half_filling_angle_deg(split.inclined_volume_star);
  // Eq. 33, second condition as the geometry requires: beta_v < pi - alpha - beta_i.
  const double beta_vertical_limit_deg = 180.0 - alpha / deg - split.beta_inclined_deg;
  if (half_filling_angle_deg(split.vertical_volume_star) > beta_vertical_limit_deg) {
    split.vertical_limited = true;
    const double v_limit = bridge_volume_for_angle_deg(beta_vertical_limit_deg);
    split.unbridged_volume_star = 4.0 * (split.vertical_volume_star - v_limit);
    split.vertical_volume_star = v_limit;
  }
  split.beta_vertical_deg = half_filling_angle_deg(split.vertical_volume_star);
  const auto force = [fit](double v) {
    return capillary_force_star(
        fit == CapillaryFit::clamp_at_minimum ? std::min(v, capillary_force_fit_limit()) : v);
  };
  split.inclined_force_star = force(split.inclined_volume_star);
  split.vertical_force_star = force(split.vertical_volume_star);
  return split;
}

CapillaryModel::CapillaryModel(const MicroParameters& parameters)
    : water_volume_star_(mesostructure_water_volume_star(parameters.water_content)),
      force_unit_(water_surface_tension / parameters.grain_radius_m),
      fit_(parameters.capillary_fit),
      even_volume_star_(water_volume_star_ / 12.0),
      even_angle_deg_(half_filling_angle_deg(even_volume_star_)),
      cos_even_angle_(std::cos(even_angle_deg_ * deg)),
      fit_limit_(capillary_force_fit_limit()) {
  // Thresholds on cos(alpha1 + alpha2) above which Eq. 33's vertical limit cannot bind, so that
  // bridge_forces skips it. With alpha1 + alpha2 in [0, pi], alpha = acos(cos_sum) / 2 and the
  // inclined limit beta_i = acos(sqrt((3 + cos_sum) / 4)) both fall as cos_sum grows.
  // Not limited: beta_i = beta_v = the energy minimum's angle, so alpha <= 180 - 2 beta.
  const double free_alpha_deg = 180.0 - 2.0 * even_angle_deg_;
  vertical_free_above_even_ = free_alpha_deg >= 90.0 ? -1.0
                              : free_alpha_deg <= 0.0
                                  ? 2.0
                                  : std::cos(2.0 * free_alpha_deg * deg) + free_threshold_margin;
  // Inclined bridges limited: beta_v is at most that of all the water in four bridges.
  const double beta_vertical_bound_deg = half_filling_angle_deg(water_volume_star_ / 4.0);
  const auto excess = [&](double cos_sum) {
    return 0.5 * std::acos(cos_sum) / deg + std::acos(std::sqrt(0.25 * (3.0 + cos_sum))) / deg +
           beta_vertical_bound_deg - 180.0;
  };
  if (excess(-1.0) <= 0.0) {
    vertical_free_above_limited_ = -1.0;
  } else if (excess(1.0) > 0.0) {
    vertical_free_above_limited_ = 2.0;
  } else {
    double low = -1.0, high = 1.0;  // excess(low) > 0 >= excess(high)
    for (int i = 0; i < 200 && high - low > 1e-15; ++i) {
      const double mid = 0.5 * (low + high);
      (excess(mid) > 0.0 ? low : high) = mid;
    }
    vertical_free_above_limited_ = high + free_threshold_margin;
  }
}

double CapillaryModel::force_star(double v) const {
  return capillary_force_star(fit_ == CapillaryFit::clamp_at_minimum ? std::min(v, fit_limit_) : v);
}

CapillaryModel::Forces CapillaryModel::bridge_forces(double alpha_mean) const {
  const CapillarySplit split = split_capillary_water(water_volume_star_, alpha_mean, fit_);
  return {split.inclined_force_star * force_unit_, split.vertical_force_star * force_unit_,
          split.inclined_volume_star, split.vertical_volume_star};
}

CapillaryModel::Forces CapillaryModel::bridge_forces(double sin_a, double cos_a, double sin_b,
                                                     double cos_b) const {
  double sa[simd_width_doubles], ca[simd_width_doubles], sb[simd_width_doubles],
      cb[simd_width_doubles];
  for (int i = 0; i < simd_width_doubles; ++i) {
    sa[i] = sin_a, ca[i] = cos_a, sb[i] = sin_b, cb[i] = cos_b;
  }
  ForceBlock block;
  bridge_forces(sa, ca, sb, cb, block);
  return {block.inclined[0], block.vertical[0], block.inclined_volume_star[0],
          block.vertical_volume_star[0]};
}

void CapillaryModel::bridge_forces(const double* sin_a, const double* cos_a, const double* sin_b,
                                   const double* cos_b, ForceBlock& out) const {
  constexpr int n = simd_width_doubles;
  if (!(water_volume_star_ > 0.0)) {
    for (int i = 0; i < n; ++i) {
      out.inclined[i] = out.vertical[i] = out.inclined_volume_star[i] =
          out.vertical_volume_star[i] = 0.0;
    }
    return;
  }
  alignas(simd_alignment) double cos_sum[n], sin_sum[n], cos_limit[n], limit[n], base[n],
      limited_volume[n];
  for (int i = 0; i < n; ++i) {
    // alpha1 + alpha2 as a rotation (the pairs are unit only to first order: normalise).
    const double norm = std::sqrt((sin_a[i] * sin_a[i] + cos_a[i] * cos_a[i]) *
                                  (sin_b[i] * sin_b[i] + cos_b[i] * cos_b[i]));
    cos_sum[i] = (cos_a[i] * cos_b[i] - sin_a[i] * sin_b[i]) / norm;
    sin_sum[i] = (sin_a[i] * cos_b[i] + cos_a[i] * sin_b[i]) / norm;
    // Eq. 33, first: the inclined bridges' angle stays below acos(sqrt((1 + cos^2 alpha) / 2)),
    // with cos^2 alpha = (1 + cos(alpha1 + alpha2)) / 2. acos decreases: compare cosines.
    cos_limit[i] = std::min(1.0, std::sqrt(0.25 * (3.0 + cos_sum[i])));
  }
  // The limit's angle and bridge volume (Eq. 27 inverted) for every lane, used where it binds.
  acos_block(cos_limit, limit);
  for (int i = 0; i < n; ++i) base[i] = limit[i] / deg / filling_coefficient_deg;
  pow_block(base, 1.0 / filling_exponent, limited_volume);
  // Selects only, so that the loop vectorises; the rare lanes where the vertical limit may bind
  // are finished after it.
  alignas(simd_alignment) double beta_inclined_deg[n], check_vertical[n];
  for (int i = 0; i < n; ++i) {
    const bool inclined_limited = cos_even_angle_ < cos_limit[i];
    const double inclined = inclined_limited ? limited_volume[i] : even_volume_star_;
    out.inclined_volume_star[i] = inclined;
    out.vertical_volume_star[i] =
        inclined_limited ? (water_volume_star_ - 8.0 * inclined) / 4.0 : even_volume_star_;
    beta_inclined_deg[i] = inclined_limited ? limit[i] / deg : even_angle_deg_;
    // Eq. 33, second as the geometry requires (beta_v < pi - alpha - beta_i), on the volume;
    // skipped where the constructor's bound shows it cannot bind.
    const double free_above =
        inclined_limited ? vertical_free_above_limited_ : vertical_free_above_even_;
    check_vertical[i] = sin_sum[i] >= 0.0 ? (cos_sum[i] > free_above ? 0.0 : 1.0) : 1.0;
  }
  for (int i = 0; i < n; ++i) {
    if (check_vertical[i] == 0.0) continue;
    const double alpha_mean = 0.5 * std::atan2(sin_sum[i], cos_sum[i]);  // Eq. 30
    out.vertical_volume_star[i] =
        std::min(out.vertical_volume_star[i],
                 bridge_volume_for_angle_deg(180.0 - alpha_mean / deg - beta_inclined_deg[i]));
  }
  for (int i = 0; i < n; ++i) {
    out.inclined[i] = force_star(out.inclined_volume_star[i]) * force_unit_;
    out.vertical[i] = force_star(out.vertical_volume_star[i]) * force_unit_;
  }
}

}  // namespace mesosph::micro
