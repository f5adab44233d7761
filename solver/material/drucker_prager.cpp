#include "solver/material/drucker_prager.hpp"

#include <cmath>
#include <numbers>

namespace mesosph::material {
namespace {
double plane_strain_factor(double angle_deg) {
  const double t = std::tan(angle_deg * std::numbers::pi / 180.0);
  return 1.0 / std::sqrt(9.0 + 12.0 * t * t);
}
}  // namespace

double DruckerPragerParameters::alpha_phi() const {
  return std::tan(friction_angle_deg * std::numbers::pi / 180.0) *
         plane_strain_factor(friction_angle_deg);
}
double DruckerPragerParameters::alpha_psi() const {
  return std::tan(dilatancy_angle_deg * std::numbers::pi / 180.0) *
         plane_strain_factor(dilatancy_angle_deg);
}
double DruckerPragerParameters::k_c() const {
  return 3.0 * cohesion * plane_strain_factor(friction_angle_deg);
}

DruckerPrager::DruckerPrager(const DruckerPragerParameters& p)
    : p_(p), alpha_phi_(p.alpha_phi()), alpha_psi_(p.alpha_psi()), k_c_(p.k_c()) {}

double DruckerPrager::yield_function(const Mat3& stress) const {
  const double i1 = stress.trace();
  const Mat3 s = stress - (i1 / 3.0) * Mat3::Identity();
  return alpha_phi_ * i1 + std::sqrt(0.5 * s.squaredNorm()) - k_c_;
}

Mat3 DruckerPrager::return_to_yield_surface(const Mat3& trial) const {
  const Mat3 identity = Mat3::Identity();
  double i1 = trial.trace();
  Mat3 s = trial - (i1 / 3.0) * identity;
  // Tension cut-off: beyond the apex the hydrostatic part is brought back to it (Bui 2008).
  if (alpha_phi_ > 0.0 && alpha_phi_ * i1 > k_c_) i1 = k_c_ / alpha_phi_;
  const double sqrt_j2 = std::sqrt(0.5 * s.squaredNorm());
  const double f = alpha_phi_ * i1 + sqrt_j2 - k_c_;
  if (f <= 0.0) return s + (i1 / 3.0) * identity;
  // Closed-form return with the plastic potential g: d sqrt(J2) = -G dl, d I1 = -9 K alpha_psi dl.
  const double g = p_.elastic.shear_modulus();
  const double k = p_.elastic.bulk_modulus();
  const double dl = f / (g + 9.0 * k * alpha_phi_ * alpha_psi_);
  const double new_sqrt_j2 = sqrt_j2 - g * dl;
  const double new_i1 = i1 - 9.0 * k * alpha_psi_ * dl;
  if (new_sqrt_j2 <= 0.0 || sqrt_j2 <= 0.0) {
    // The return passes the apex: the only admissible state left is the apex itself.
    return (alpha_phi_ > 0.0 ? k_c_ / alpha_phi_ / 3.0 : 0.0) * identity;
  }
  return s * (new_sqrt_j2 / sqrt_j2) + (new_i1 / 3.0) * identity;
}

void DruckerPrager::update_stress(const StressUpdateInput& in, std::span<Mat3> stress) {
  for (std::size_t i = 0; i < stress.size(); ++i) {
    const Mat3 trial = stress[i] + hooke_increment(p_.elastic, in.strain_increment[i]);
    stress[i] = return_to_yield_surface(trial);
  }
}

double DruckerPrager::wave_speed(double density) const {
  return std::sqrt(p_.elastic.p_wave_modulus() / density);
}

}  // namespace mesosph::material
