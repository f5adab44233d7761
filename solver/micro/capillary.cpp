#include "solver/micro/capillary.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mesosph::micro {
namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double filling_coefficient_deg = 68.0;  // Eq. 27
constexpr double filling_exponent = 0.293;        // Eq. 27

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
      fit_(parameters.capillary_fit) {}

CapillaryModel::Forces CapillaryModel::bridge_forces(double alpha_mean) const {
  const CapillarySplit split = split_capillary_water(water_volume_star_, alpha_mean, fit_);
  return {split.inclined_force_star * force_unit_, split.vertical_force_star * force_unit_,
          std::cbrt(split.inclined_volume_star), std::cbrt(split.vertical_volume_star)};
}

}  // namespace mesosph::micro
