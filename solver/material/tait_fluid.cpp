#include "solver/material/tait_fluid.hpp"

#include <algorithm>
#include <cmath>

namespace mesosph::material {

TaitFluid::TaitFluid(const TaitFluidParameters& p)
    : p_(p), bulk_constant_(p.density * p.sound_speed * p.sound_speed / p.gamma) {}

double TaitFluid::pressure(double density) const {
  return bulk_constant_ * (std::pow(density / p_.density, p_.gamma) - 1.0);
}

double TaitFluid::density_at_pressure(double pressure) const {
  // Below -B the equation of state has no solution: clamp to a near-vacuum state.
  const double ratio = std::max(pressure / bulk_constant_ + 1.0, 1e-6);
  return p_.density * std::pow(ratio, 1.0 / p_.gamma);
}

void TaitFluid::update_stress(const StressUpdateInput& in, std::span<Mat3> stress) {
  for (std::size_t i = 0; i < stress.size(); ++i) stress[i] = stress_from_density(in.density[i]);
}

double TaitFluid::wave_speed(double density) const {
  // c = sqrt(dp/drho) = c0 (rho/rho0)^((gamma-1)/2)
  return p_.sound_speed * std::pow(density / p_.density, 0.5 * (p_.gamma - 1.0));
}

double TaitFluid::wall_density(const Mat3& stress) const {
  return density_at_pressure(-stress.trace() / 3.0);
}

Mat3 TaitFluid::stress_from_density(double density) const {
  return -pressure(density) * Mat3::Identity();
}

}  // namespace mesosph::material
