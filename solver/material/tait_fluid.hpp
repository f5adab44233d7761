#pragma once
// Weakly compressible fluid: Tait equation of state p = B ((rho / rho0)^gamma - 1), B = rho0 c0^2 /
// gamma (Monaghan 1994). The stress is -p I; shear dissipation comes from the artificial viscosity
// (Eq. 6).
#include "solver/material/material.hpp"

namespace mesosph::material {

struct TaitFluidParameters {
  double density = 1000.0;    // rho0, kg/m^3
  double sound_speed = 30.0;  // c0, m/s: about 10x the fastest flow speed keeps |drho/rho| < 1 %
  double gamma = 7.0;
};

class TaitFluid final : public Material {
 public:
  explicit TaitFluid(const TaitFluidParameters& p);
  std::string name() const override { return "tait_fluid"; }
  double reference_density() const override { return p_.density; }
  void update_stress(const StressUpdateInput& in, std::span<Mat3> stress) override;
  double wave_speed(double density) const override;
  bool is_fluid() const override { return true; }
  double wall_density(const Mat3& stress) const override;
  Mat3 stress_from_density(double density) const override;

  double pressure(double density) const;
  double density_at_pressure(double pressure) const;

 private:
  TaitFluidParameters p_;
  double bulk_constant_;  // B
};

}  // namespace mesosph::material
