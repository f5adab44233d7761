#pragma once
// Elastic-perfectly plastic Drucker-Prager as in Bui et al. 2008 (IJNAMG 32:1537):
//   f = alpha_phi I1 + sqrt(J2) - k_c,  g = alpha_psi I1 + sqrt(J2)   (tension-positive I1)
// with the plane-strain matching of Mohr-Coulomb (Bui Eq. 30):
//   alpha_phi = tan(phi) / sqrt(9 + 12 tan^2 phi),  k_c = 3 c / sqrt(9 + 12 tan^2 phi).
// The update is an elastic predictor with a closed-form return to the cone, and Bui's tension
// cut-off (a state beyond the apex is moved back onto it along the hydrostatic axis).
#include "solver/material/linear_elastic.hpp"

namespace mesosph::material {

struct DruckerPragerParameters {
  ElasticParameters elastic;
  double friction_angle_deg = 30.0;
  double dilatancy_angle_deg = 0.0;
  double cohesion = 0.0;  // Pa
  double alpha_phi() const;
  double alpha_psi() const;
  double k_c() const;
};

class DruckerPrager final : public Material {
 public:
  explicit DruckerPrager(const DruckerPragerParameters& p);
  std::string name() const override { return "drucker_prager"; }
  double reference_density() const override { return p_.elastic.density; }
  void update_stress(const StressUpdateInput& in, std::span<Mat3> stress) override;
  double wave_speed(double density) const override;

  // The plastic corrector alone: maps a trial stress onto the admissible set.
  Mat3 return_to_yield_surface(const Mat3& trial) const;
  double yield_function(const Mat3& stress) const;

 private:
  DruckerPragerParameters p_;
  double alpha_phi_, alpha_psi_, k_c_;
};

}  // namespace mesosph::material
