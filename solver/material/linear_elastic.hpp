#pragma once
// Isotropic linear elasticity in rate form: d sigma = lambda tr(d eps) I + 2 G d eps.
#include "solver/material/material.hpp"

namespace mesosph::material {

struct ElasticParameters {
  double density = 2000.0;       // kg/m^3
  double young_modulus = 5.0e6;  // Pa
  double poisson_ratio = 0.3;    // -
  double bulk_modulus() const { return young_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
  double shear_modulus() const { return young_modulus / (2.0 * (1.0 + poisson_ratio)); }
  // P-wave (constrained) modulus K + 4G/3: the fastest wave speed is sqrt(M / rho).
  double p_wave_modulus() const { return bulk_modulus() + 4.0 * shear_modulus() / 3.0; }
};

inline Mat3 hooke_increment(const ElasticParameters& p, const Mat3& strain_increment) {
  const double g = p.shear_modulus();
  const double lambda = p.bulk_modulus() - 2.0 * g / 3.0;
  return lambda * strain_increment.trace() * Mat3::Identity() + 2.0 * g * strain_increment;
}

class LinearElastic final : public Material {
 public:
  explicit LinearElastic(const ElasticParameters& p) : p_(p) {}
  std::string name() const override { return "linear_elastic"; }
  double reference_density() const override { return p_.density; }
  void update_stress(const StressUpdateInput& in, std::span<Mat3> stress) override;
  double wave_speed(double density) const override;

 private:
  ElasticParameters p_;
};

}  // namespace mesosph::material
