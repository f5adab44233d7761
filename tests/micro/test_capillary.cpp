// Capillary bridges (Eqs. 27-35, hmodel.md section 12): the fitted functions, the water split
// with its coalescence limits, and the macroscopic effect: cohesion.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/micro/capillary.hpp"
#include "solver/micro/element_test.hpp"
#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

constexpr double pi = std::numbers::pi;

TEST(CapillaryFit, ForceAndFillingAngleFunctionsOfEq27) {
  EXPECT_DOUBLE_EQ(capillary_force_star(0.0), 5.380);
  EXPECT_NEAR(capillary_force_star(1.0), 0.701 - 3.167 + 5.150 - 4.290 + 5.380, 1e-12);
  EXPECT_NEAR(capillary_force_star(0.5),
              0.701 * 0.0625 - 3.167 * 0.125 + 5.150 * 0.25 - 4.290 * 0.5 + 5.380, 1e-12);
  EXPECT_DOUBLE_EQ(half_filling_angle_deg(1.0), 68.0);
  EXPECT_NEAR(half_filling_angle_deg(0.5), 68.0 * std::pow(0.5, 0.293), 1e-12);
  EXPECT_NEAR(bridge_volume_for_angle_deg(half_filling_angle_deg(0.37)), 0.37, 1e-12);
  // The quartic decreases up to its minimum near V* = 1.85 and rises after it.
  const double limit = capillary_force_fit_limit();
  EXPECT_NEAR(limit, 1.85, 0.05);
  EXPECT_LT(capillary_force_star(limit), capillary_force_star(limit - 0.1));
  EXPECT_LT(capillary_force_star(limit), capillary_force_star(limit + 0.1));
}

TEST(CapillarySplit, CoalescenceBranchIsActiveForTheWetCaseOfTable1) {
  const double water = mesostructure_water_volume_star(0.10);
  EXPECT_NEAR(water, 0.10 * 40.0 * pi / 3.0 * 2.4, 1e-12);  // ~10.05
  const double alpha0 = initial_opening_angle(0.53);
  const CapillarySplit split = split_capillary_water(water, alpha0, CapillaryFit::clamp_at_minimum);
  EXPECT_TRUE(split.inclined_limited);
  // beta_i limit: cos(beta) = sqrt((1 + cos^2 alpha) / 2) -> 31.7 deg at alpha = 48.1 deg.
  const double limit_deg =
      std::acos(std::sqrt(0.5 * (1.0 + std::pow(std::cos(alpha0), 2)))) * 180.0 / pi;
  EXPECT_NEAR(limit_deg, 31.7, 0.1);  // hmodel.md gives 3 digits
  EXPECT_NEAR(split.beta_inclined_deg, limit_deg, 1e-9);
  EXPECT_NEAR(split.inclined_volume_star, 0.074, 0.001);
  EXPECT_NEAR(split.vertical_volume_star, 2.36, 0.01);
  // Mass balance (Eq. 29) and the corrected vertical condition beta_v < pi - alpha - beta_i.
  EXPECT_NEAR(8.0 * split.inclined_volume_star + 4.0 * split.vertical_volume_star +
                  split.unbridged_volume_star,
              water, 1e-12);
  EXPECT_FALSE(split.vertical_limited);
  EXPECT_LT(split.beta_vertical_deg, 180.0 - alpha0 * 180.0 / pi - split.beta_inclined_deg);
  // V_v* = 2.36 is beyond the fitted (decreasing) branch: the force is clamped at its minimum.
  EXPECT_DOUBLE_EQ(split.vertical_force_star, capillary_force_star(capillary_force_fit_limit()));
  const CapillarySplit raw = split_capillary_water(water, alpha0, CapillaryFit::raw_polynomial);
  EXPECT_GT(raw.vertical_force_star, split.vertical_force_star);
}

TEST(CapillarySplit, LowWaterContentKeepsTheEnergyMinimum) {
  const double water = mesostructure_water_volume_star(0.001);
  const CapillarySplit split =
      split_capillary_water(water, initial_opening_angle(0.53), CapillaryFit::clamp_at_minimum);
  EXPECT_FALSE(split.inclined_limited);
  EXPECT_FALSE(split.vertical_limited);
  EXPECT_DOUBLE_EQ(split.inclined_volume_star, water / 12.0);
  EXPECT_DOUBLE_EQ(split.vertical_volume_star, water / 12.0);
}

TEST(CapillaryRve, DryModelComputesNothingCapillary) {
  const RveModel model(MicroParameters{},
                       std::make_shared<const OrientationSet>(OrientationSet::quadrature(50, 1)));
  EXPECT_EQ(model.capillary(), nullptr);
}

// Capillary forces enter Love-Weber only, so on the same strain path the wet stress is the dry
// stress plus the bridges' (tensile) contribution, exactly.
struct ExtensionRun {
  double strength = 0.0;          // largest tension-positive mean stress
  double bridge_pressure = 0.0;   // capillary mean stress of the virgin geometry
  double largest_mismatch = 0.0;  // |wet - dry - bridges| over the path, Pa
};

ExtensionRun isotropic_extension(CapillaryBridges bridges) {
  MicroParameters dry_parameters, wet_parameters;
  wet_parameters.water_content = 0.10;
  wet_parameters.grain_radius_m = dry_parameters.grain_radius_m = 0.2e-3;
  wet_parameters.capillary_bridges = bridges;
  auto set = std::make_shared<const OrientationSet>(OrientationSet::quadrature(200, 1));
  const RveModel dry(dry_parameters, set), wet(wet_parameters, set);
  RveState dry_state = dry.isotropic_state(5e3);
  RveState wet_state = dry_state;  // same skeleton
  wet.refresh(wet_state);
  ExtensionRun run;
  const CapillaryModel::Forces f = wet.capillary()->bridge_forces(wet.initial_opening_angle());
  // 8 inclined and 4 vertical bridges at d = 2r: trace of V sigma = sum of F d.
  run.bridge_pressure = (8.0 * f.inclined * 2.0 + 4.0 * f.vertical * 2.0) /
                        (3.0 * virgin_volume(wet.initial_opening_angle(), 1.0));
  for (int i = 0; i < 400; ++i) {
    const Eigen::Matrix3d step = 2e-7 * Eigen::Matrix3d::Identity();
    const double dry_mean = dry.update(dry_state, step).trace() / 3.0;
    const double wet_mean = wet.update(wet_state, step).trace() / 3.0;
    EXPECT_LE(dry_mean, 0.0);  // a dry RVE never carries tension
    run.strength = std::max(run.strength, wet_mean);
    if (bridges == CapillaryBridges::until_rupture) {
      run.largest_mismatch =
          std::max(run.largest_mismatch, std::abs(wet_mean - dry_mean - run.bridge_pressure));
    }
  }
  EXPECT_EQ(dry.stress(dry_state).norm(), 0.0);  // every contact of the dry skeleton opened
  return run;
}

TEST(CapillaryRve, UnsaturatedSampleHasATensileStrength) {
  const ExtensionRun run = isotropic_extension(CapillaryBridges::until_rupture);
  std::printf(
      "until_rupture: tensile strength %.1f Pa, bridge pressure %.1f Pa, "
      "|wet - dry - bridges| <= %.2e Pa\n",
      run.strength, run.bridge_pressure, run.largest_mismatch);
  EXPECT_GT(run.strength, 0.0);
  // Bridges survive the tiny gaps of an extension of 8e-5: the tension reaches the bridge
  // pressure once the skeleton forces vanish (alpha and d change by < 1e-4 on this path).
  EXPECT_NEAR(run.strength, run.bridge_pressure, 1e-3 * run.bridge_pressure);
  EXPECT_LT(run.largest_mismatch, 1e-3 * run.bridge_pressure);
  // With bridges only in contributing meso-structures, the strength is what is left of the bridge
  // pressure when the first contact of each hexagon opens: positive but smaller.
  const ExtensionRun labelled = isotropic_extension(CapillaryBridges::contributing_only);
  std::printf("contributing_only: tensile strength %.1f Pa\n", labelled.strength);
  EXPECT_GT(labelled.strength, 0.0);
  EXPECT_LT(labelled.strength, run.bridge_pressure);
}

TEST(CapillaryRve, WetSampleIsStrongerInTriaxialCompression) {
  ElementTestOptions options;
  options.kind = ElementTestKind::triaxial;
  options.orientations = 300;
  options.final_strain = 0.015;
  options.p0 = 2e4;
  options.micro.grain_radius_m = 0.2e-3;
  const double dry = run_element_test(options).peak_q_over_p;
  options.micro.water_content = 0.10;
  const double wet = run_element_test(options).peak_q_over_p;
  std::printf("peak q/p at 20 kPa: dry %.4f, w_c = 10 %% %.4f\n", dry, wet);
  EXPECT_GT(wet, dry * 1.01);
}

}  // namespace
}  // namespace mesosph::micro
