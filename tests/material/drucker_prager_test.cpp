// Drucker-Prager (Bui et al. 2008): plane-strain constants, return to the cone, tension cut-off.
#include "solver/material/drucker_prager.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mesosph::material {
namespace {

DruckerPragerParameters bui_sand() {
  DruckerPragerParameters p;
  p.elastic = {2040.0, 5.84e6, 0.3};
  p.friction_angle_deg = 21.9;
  p.cohesion = 0.0;
  return p;
}

TEST(DruckerPrager, PlaneStrainConstantsOfBui2008) {
  auto p = bui_sand();
  p.cohesion = 1000.0;
  const double t = std::tan(21.9 * std::numbers::pi / 180.0);
  EXPECT_NEAR(p.alpha_phi(), t / std::sqrt(9.0 + 12.0 * t * t), 1e-15);
  EXPECT_NEAR(p.k_c(), 3000.0 / std::sqrt(9.0 + 12.0 * t * t), 1e-9);
}

TEST(DruckerPrager, ElasticInsideTheCone) {
  DruckerPrager dp(bui_sand());
  Mat3 s = -1000.0 * Mat3::Identity();
  s(0, 1) = s(1, 0) = 50.0;
  EXPECT_LT(dp.yield_function(s), 0.0);
  EXPECT_TRUE(dp.return_to_yield_surface(s).isApprox(s, 1e-15));
}

TEST(DruckerPrager, ReturnLandsOnTheConeKeepingPressureWithoutDilatancy) {
  DruckerPrager dp(bui_sand());
  Mat3 trial = -1000.0 * Mat3::Identity();
  trial(0, 1) = trial(1, 0) = 2000.0;
  trial(0, 0) = -3000.0;
  ASSERT_GT(dp.yield_function(trial), 0.0);
  const Mat3 s = dp.return_to_yield_surface(trial);
  EXPECT_NEAR(dp.yield_function(s), 0.0, 1e-9);
  EXPECT_NEAR(s.trace(), trial.trace(), 1e-9);  // psi = 0: no volumetric plastic flow
  // The deviator is scaled, not rotated (radial return).
  const Mat3 dt = trial - trial.trace() / 3.0 * Mat3::Identity();
  const Mat3 ds = s - s.trace() / 3.0 * Mat3::Identity();
  EXPECT_NEAR((ds / ds.norm() - dt / dt.norm()).norm(), 0.0, 1e-12);
}

TEST(DruckerPrager, DilatancyReducesTheMeanStressOnReturn) {
  auto p = bui_sand();
  p.dilatancy_angle_deg = 10.0;
  DruckerPrager dp(p);
  Mat3 trial = -1000.0 * Mat3::Identity();
  trial(0, 1) = trial(1, 0) = 2000.0;
  const Mat3 s = dp.return_to_yield_surface(trial);
  EXPECT_NEAR(dp.yield_function(s), 0.0, 1e-9);
  EXPECT_LT(s.trace(), trial.trace());  // dilation under confinement: more compression
}

TEST(DruckerPrager, TensionIsCutOffAtTheApex) {
  DruckerPrager dp(bui_sand());
  Mat3 trial = 500.0 * Mat3::Identity();
  trial(0, 1) = trial(1, 0) = 100.0;
  const Mat3 s = dp.return_to_yield_surface(trial);
  EXPECT_NEAR(s.norm(), 0.0, 1e-12);  // cohesionless: the apex is the stress-free state
}

TEST(LinearElastic, UniaxialStrainGivesTheConstrainedModulus) {
  ElasticParameters p{2000.0, 1e7, 0.25};
  LinearElastic e(p);
  Mat3 eps = Mat3::Zero();
  eps(1, 1) = -1e-4;
  std::vector<Mat3> stress(1, Mat3::Zero());
  std::vector<double> rho(1, 2000.0);
  e.update_stress({std::span<const Mat3>(&eps, 1), rho}, stress);
  const double m =
      p.young_modulus * (1 - p.poisson_ratio) / ((1 + p.poisson_ratio) * (1 - 2 * p.poisson_ratio));
  EXPECT_NEAR(stress[0](1, 1), -1e-4 * m, 1e-6);
  EXPECT_NEAR(stress[0](0, 0) / stress[0](1, 1), p.poisson_ratio / (1 - p.poisson_ratio), 1e-12);
  EXPECT_NEAR(e.wave_speed(2000.0), std::sqrt(m / 2000.0), 1e-9);
}

}  // namespace
}  // namespace mesosph::material
