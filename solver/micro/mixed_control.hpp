#pragma once
// Mixed strain/stress control of an RVE for element tests and confinement: some components of
// the strain increment are prescribed, the others are found so that the matching stress
// components reach their targets (drained triaxial: lateral stress held; hmodel.md section 10
// recommends a secant iteration and accepting a small error, since the response jumps when
// groups of meso-structures fail). Broyden's method from the elastic stiffness, on trial copies.

#include <Eigen/Core>
#include <array>

#include "solver/micro/rve.hpp"

namespace mesosph::micro {

struct MixedControl {
  // Per component (xx, yy, zz, xy, xz, yz) of the control frame: true = stress-controlled.
  std::array<bool, 6> stress_controlled{};
  double tolerance = 100.0;  // Pa, on the largest stress residual
  int max_iterations = 25;
  double max_unknown_step = 1e-3;  // bound on one Broyden correction of a strain component
  // Control frame: strain and stress components are taken in the basis of the columns of this
  // rotation (global = R local R^T).
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
};

struct MixedResult {
  std::array<double, 6> strain_increment{};          // tension-positive, control frame
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();  // tension-positive, global
  double residual = 0.0;  // Pa, largest |stress - target| over the controlled components
  int iterations = 0;
  bool converged = false;
};

// Advances `state` by one increment. `strain_guess` holds the prescribed strain components and
// the initial guess of the others; `target_stress` the targets of the stress-controlled ones
// (tension-positive, control frame). If no trial converges the best one is kept. The secant
// Jacobian is carried from one increment to the next (the elastic stiffness is a poor start
// once meso-structures slide and open).
class MixedController {
 public:
  explicit MixedController(const MixedControl& control) : control_(control) {}
  MixedResult step(const RveModel& model, RveState& state,
                   const std::array<double, 6>& strain_guess,
                   const std::array<double, 6>& target_stress);
  const MixedControl& control() const { return control_; }
  int evaluations() const { return evaluations_; }

 private:
  MixedControl control_;
  std::array<std::array<double, 6>, 6> jacobian_{};
  bool primed_ = false;
  int evaluations_ = 0;
  // Trial and best states kept between increments so that copies reuse their storage.
  RveState trial_, best_;
};

// One increment with a fresh controller (elastic initial Jacobian).
MixedResult mixed_step(const RveModel& model, RveState& state,
                       const std::array<double, 6>& strain_guess,
                       const std::array<double, 6>& target_stress, const MixedControl& control);

}  // namespace mesosph::micro
