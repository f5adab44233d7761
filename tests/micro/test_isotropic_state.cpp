// hmodel.md section 11, self-checks 1, 2, 5 and 6: the virgin geometry, the isotropic state and
// its bulk modulus, exact isotropy of the averaged stress, opening and reactivation, volume
// scaling.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/micro/mesostructure.hpp"
#include "solver/micro/parameters.hpp"
#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double p0 = 1e5;

std::shared_ptr<const OrientationSet> grid(int count, std::uint64_t seed = 7) {
  return std::make_shared<const OrientationSet>(OrientationSet::quadrature(count, seed));
}

TEST(VirginMesostructure, OpeningAngleAndVolumeOfTable1) {
  const double alpha0 = initial_opening_angle(0.53);
  EXPECT_NEAR(alpha0 * 180.0 / pi, 48.122, 5e-4);
  EXPECT_NEAR(void_ratio_of_opening_angle(alpha0), 0.53, 1e-12);
  EXPECT_NEAR(virgin_volume(alpha0, 1.0), 12.818, 5e-4);
  // Eq. 21 is "polyhedron volume over two grain volumes minus one".
  EXPECT_NEAR(virgin_volume(alpha0, 1.0) / (2.0 * 4.0 / 3.0 * pi) - 1.0, 0.53, 1e-12);
  EXPECT_NEAR(max_void_ratio(), 1.089, 1e-3);
  for (double e0 : {0.45, 0.70, 0.90}) {
    const double expected = e0 == 0.45 ? 46.10 : (e0 == 0.70 ? 52.80 : 59.60);
    EXPECT_NEAR(initial_opening_angle(e0) * 180.0 / pi, expected, 5e-3) << "e0 = " << e0;
  }
}

TEST(IsotropicState, ForcesAndBulkModulusMatchTheReconstruction) {
  const RveModel model(MicroParameters{}, grid(200));
  const RveState state = model.isotropic_state(p0);
  const double kn = model.parameters().kn_over_r;
  // Forces normalised by p0 r^2 (r = 1, so kn * overlap is in Pa r^2).
  const double n1 = kn * state.value(MesoField::a_overlap_inclined, 0) / p0;
  const double n2 = kn * state.value(MesoField::a_overlap_vertical, 0) / p0;
  const double t1 = state.value(MesoField::a_tangential, 0) / p0;
  EXPECT_NEAR(n1, 1.752, 1e-3);
  EXPECT_NEAR(n2, 1.302, 1e-3);
  EXPECT_NEAR(t1, 0.0755, 1e-4);
  EXPECT_NEAR(state.value(MesoField::a_overlap_inclined, 0), 9.2e-5, 0.05e-5);
  // Lateral-grain balance (new closure) holds to round-off in the isotropic state.
  const double s = state.value(MesoField::a_sin_alpha, 0),
               c = state.value(MesoField::a_cos_alpha, 0);
  EXPECT_LT(std::abs(n2 - n1 * c - t1 * (1.0 + s)), 1e-6 * n1);
  // alpha changes by only about 2e-4 degrees.
  EXPECT_NEAR(std::atan2(s, c) * 180.0 / pi - model.initial_opening_angle() * 180.0 / pi, 0.0,
              5e-4);
  // Bulk modulus ~ 0.773 GPa (eps_v = 1.294e-4 at 100 kPa).
  const double l_t0 = 4.0 * std::sin(model.initial_opening_angle());
  const double eps = 1.0 - state.value(MesoField::l_t, 0) / l_t0;
  const double eps_v = 1.0 - std::pow(1.0 - eps, 3);
  EXPECT_NEAR(eps_v, 1.294e-4, 0.002e-4);
  EXPECT_NEAR(p0 / eps_v / 1e9, 0.773, 2e-3);
  EXPECT_NEAR(model.elastic_moduli().bulk / 1e9, 0.773, 0.01);
  EXPECT_GT(model.elastic_moduli().shear, 0.0);
}

TEST(IsotropicState, OldClosureGivesItsOwnForces) {
  MicroParameters parameters;
  parameters.closure = LateralClosure::without_g2;
  const RveModel model(parameters, grid(60));
  const RveState state = model.isotropic_state(p0);
  const double kn = parameters.kn_over_r;
  EXPECT_NEAR(kn * state.value(MesoField::a_overlap_inclined, 0) / p0, 1.777, 1e-3);
  EXPECT_NEAR(kn * state.value(MesoField::a_overlap_vertical, 0) / p0, 1.252, 1e-3);
  EXPECT_NEAR(state.value(MesoField::a_tangential, 0) / p0, 0.088, 1e-3);
}

TEST(IsotropicState, AveragedStressIsExactlyIsotropicForEveryGridSize) {
  for (int count : {50, 500, 2000}) {
    const RveModel model(MicroParameters{}, grid(count, 11));
    RveState state = model.isotropic_state(p0);
    const Eigen::Matrix3d stress = model.stress(state);
    EXPECT_NEAR(stress(0, 0), -p0, 1e-9 * p0) << count;
    EXPECT_NEAR(stress(1, 1), -p0, 1e-9 * p0) << count;
    EXPECT_NEAR(stress(2, 2), -p0, 1e-9 * p0) << count;
    EXPECT_LT(std::abs(stress(0, 1)) + std::abs(stress(0, 2)) + std::abs(stress(1, 2)), 1e-9 * p0);
    // Further isotropic compression stays isotropic.
    const Eigen::Matrix3d after = model.update(state, -1e-5 * Eigen::Matrix3d::Identity());
    const Eigen::Matrix3d deviator = after - after.trace() / 3.0 * Eigen::Matrix3d::Identity();
    EXPECT_LT(deviator.norm(), 1e-9 * p0) << count;
    EXPECT_NEAR(state.active_fraction, 1.0, 1e-12);  // weights sum to 1 up to round-off
  }
}

TEST(IsotropicState, KernelAssemblyAgreesWithTheScalarReadOut) {
  const RveModel model(MicroParameters{}, grid(300));
  RveState state = model.isotropic_state(p0);
  Eigen::Matrix3d strain;
  strain << -2e-4, 3e-5, -1e-5, 3e-5, 1e-4, 2e-5, -1e-5, 2e-5, 5e-5;
  model.update(state, strain);
  const Eigen::Matrix3d from_kernel = model.stress(state);
  RveState copy = state;
  model.refresh(copy);
  EXPECT_LT((model.stress(copy) - from_kernel).norm(), 1e-10 * from_kernel.norm());
  EXPECT_NEAR(copy.active_fraction, state.active_fraction, 1e-13);  // summation order
}

TEST(IsotropicState, ExtensionOpensEverythingAndRecompressionReactivates) {
  // The paper's rule: the opened hexagons stay, and close again under the recompression.
  MicroParameters paper;
  paper.reactivation = Reactivation::paper;
  const RveModel model(paper, grid(120));
  RveState state = model.isotropic_state(p0);
  const Eigen::Matrix3d step = 1e-5 * Eigen::Matrix3d::Identity();
  Eigen::Matrix3d stress;
  int steps_out = 0;
  while (state.active_fraction > 0.0 && steps_out < 100) {
    stress = model.update(state, step);
    ++steps_out;
  }
  // About 4.3e-5 per component of elastic strain is stored at 100 kPa: all open within 5 steps.
  EXPECT_LE(steps_out, 5);
  EXPECT_EQ(state.active_fraction, 0.0);
  EXPECT_EQ(model.stress(state).norm(), 0.0);
  for (const MesoProbe& p : model.probe(state)) {
    EXPECT_TRUE(p.open_a && p.open_b);
  }
  // Recompress: the hexagons close again and carry load.
  for (int i = 0; i < steps_out + 3; ++i) stress = model.update(state, -step);
  EXPECT_NEAR(state.active_fraction, 1.0, 1e-12);  // weights sum to 1 up to round-off
  EXPECT_GT(-stress.trace() / 3.0, 0.5 * p0);
  const Eigen::Matrix3d deviator = stress - stress.trace() / 3.0 * Eigen::Matrix3d::Identity();
  EXPECT_LT(deviator.norm(), 1e-8 * p0);
}

TEST(IsotropicState, DoublingTheVolumeHalvesTheStressOnAnyPath) {
  const RveModel model(MicroParameters{}, grid(200));
  RveState state = model.isotropic_state(p0);
  MesoConstants single = model.constants(), doubled = model.constants();
  doubled.volume_scale = 2.0;
  RveState a = state, b = state;
  Eigen::Matrix3d total;
  total << -1e-3, 1e-4, 0, 1e-4, 4e-4, -2e-4, 0, -2e-4, 3e-4;
  for (int i = 0; i < 40; ++i) {
    MesoSums sa, sb;
    const std::array<double, 6> e = to_voigt(-total / 40.0);
    advance_mesostructures(model.orientations(), a.fields.data(), a.stride, e, single, &sa);
    advance_mesostructures(model.orientations(), b.fields.data(), b.stride, e, doubled, &sb);
    for (std::size_t c = 0; c < 6; ++c) {
      EXPECT_NEAR(sb.virial[c] / sb.volume, 0.5 * sa.virial[c] / sa.volume,
                  1e-14 * std::abs(sa.virial[0] / sa.volume));
    }
  }
}

}  // namespace
}  // namespace mesosph::micro

namespace mesosph::micro {
namespace {

TEST(Reactivation, RecreatedHexagonsCloseWithTheirBalanceAndLengths) {
  MicroParameters parameters;
  parameters.reactivation = Reactivation::recreate_from_lengths;
  const RveModel model(parameters, grid(120));
  RveState state = model.isotropic_state(p0);
  const Eigen::Matrix3d step = 1e-5 * Eigen::Matrix3d::Identity();
  int out = 0;
  while (state.active_fraction > 0.0 && out < 100) {
    model.update(state, step);
    ++out;
  }
  EXPECT_EQ(state.active_fraction, 0.0);
  for (int i = 0; i < out + 3; ++i) model.update(state, -step);
  EXPECT_NEAR(state.active_fraction, 1.0, 1e-12);
  const Eigen::Matrix3d stress = model.stress(state);
  EXPECT_GT(-stress.trace() / 3.0, 0.5 * p0);
  // Every hexagon: geometric lengths on the targets, and the lateral-grain balance restored
  // (re-created with T1 = 0 and N2 = N1 cos(alpha), then advanced elastically).
  const double kn = parameters.kn_over_r;
  for (int m = 0; m < state.count; ++m) {
    const double ov1 = state.value(MesoField::a_overlap_inclined, m);
    const double ov2 = state.value(MesoField::a_overlap_vertical, m);
    const double s = state.value(MesoField::a_sin_alpha, m),
                 c = state.value(MesoField::a_cos_alpha, m);
    const double t = state.value(MesoField::a_tangential, m);
    const double d1 = 2.0 - ov1, d2 = 2.0 - ov2;
    EXPECT_NEAR(d2 + 2.0 * d1 * c, state.value(MesoField::l_n, m), 1e-10);
    EXPECT_NEAR(2.0 * d1 * s, state.value(MesoField::l_t, m), 1e-10);
    EXPECT_LT(std::abs(kn * ov2 - kn * ov1 * c - t * (1.0 + s)), 1e-4 * kn * ov1);
  }
}

TEST(Reactivation, BothRulesGiveTheSameTriaxialPeak) {
  // hmodel.md section 6: the two rules agree within 0.3 % up to 16 % axial strain in monotonic
  // triaxial compression.
  const auto peak = [](Reactivation rule) {
    MicroParameters parameters;
    parameters.reactivation = rule;
    const RveModel model(parameters, grid(1000, 1));
    RveState state = model.isotropic_state(p0);
    // Strain-driven triaxial-like path (constant-volume-free lateral expansion 0.6 eps_a).
    Eigen::Matrix3d step = Eigen::Matrix3d::Zero();
    step(2, 2) = -1e-4;
    step(0, 0) = step(1, 1) = 0.6e-4;
    double best = 0.0, mean_ratio = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const Eigen::Matrix3d s = -model.update(state, step);
      const double p = s.trace() / 3.0;
      const double ratio = (s(2, 2) - 0.5 * (s(0, 0) + s(1, 1))) / std::max(p, 1.0);
      best = std::max(best, ratio);
      if (i >= 500) mean_ratio += ratio / 500.0;
    }
    return std::array<double, 2>{best, mean_ratio};
  };
  const auto integrate = peak(Reactivation::paper);
  const auto recreate = peak(Reactivation::recreate_from_lengths);
  std::printf(
      "strain path to 10 %%: peak q/p integrate %.4f, recreate %.4f; mean q/p over "
      "5-10 %%: %.4f, %.4f\n",
      integrate[0], recreate[0], integrate[1], recreate[1]);
  EXPECT_NEAR(recreate[0], integrate[0], 0.02 * integrate[0]);
  EXPECT_NEAR(recreate[1], integrate[1], 0.05 * integrate[1]);
  EXPECT_NE(recreate[1], integrate[1]);
}

}  // namespace
}  // namespace mesosph::micro
