// Drained triaxial compression at 100 kPa (Table 1 parameters) under the paper's rule (no
// meso-structure born, micro.reactivation = "paper"): contractancy then dilatancy, a peak and
// softening, the lateral stress held by the mixed control, and the peak stress ratio converging
// with the orientation count. Reference shape: an independent prototype of the same algorithm
// (not published data). The default rule's critical state: test_renewal.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "solver/micro/element_test.hpp"
#include "solver/micro/mesostructure.hpp"
#include "solver/micro/mixed_control.hpp"
#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

ElementResult triaxial(int orientations, double final_strain, std::uint64_t seed = 1) {
  ElementTestOptions options;
  options.kind = ElementTestKind::triaxial;
  options.micro.reactivation = Reactivation::paper;
  options.orientations = orientations;
  options.final_strain = final_strain;
  options.seed = seed;
  return run_element_test(options);
}

TEST(DrainedTriaxial, ContractantThenDilatantWithAPeakAndSoftening) {
  const ElementResult r = triaxial(1000, 0.10);
  const auto& rows = r.records;
  ASSERT_EQ(rows.size(), 1001u);
  // Lateral stress held: within the 0.1 % tolerance on most steps. Where a group of
  // meso-structures opens inside one increment the lateral stress jumps across the target and no
  // lateral strain meets the tolerance; the best trial is kept (hmodel.md section 10 accepts
  // about 1 %). The jumps shrink as the orientation count grows.
  int held = 0;
  for (const ElementRecord& row : rows) {
    if (std::abs(row.stress(0, 0) + 1e5) <= 100.0 && std::abs(row.stress(1, 1) + 1e5) <= 100.0) {
      ++held;
    }
  }
  int beyond_one_percent = 0;
  for (const ElementRecord& row : rows) beyond_one_percent += row.control_residual > 1e3 ? 1 : 0;
  EXPECT_GT(held, static_cast<int>(0.9 * static_cast<double>(rows.size())));
  EXPECT_LE(beyond_one_percent, 10);
  EXPECT_LT(r.max_control_residual, 0.02e5);
  // The jumps shrink with more meso-structures: fewer steps miss the tolerance. (The largest
  // single miss is a chaotic quantity: it changes with the rounding of the build.)
  const ElementResult finer = triaxial(3000, 0.03);
  const auto missed_share = [](const ElementResult& result) {
    int missed = 0;
    for (const ElementRecord& row : result.records) missed += row.control_residual > 100.0 ? 1 : 0;
    return static_cast<double>(missed) / static_cast<double>(result.records.size());
  };
  std::printf("steps missing the 0.1 %% tolerance: %.3f with %d orientations, %.3f with %d\n",
              missed_share(r), r.orientations, missed_share(finer), finer.orientations);
  EXPECT_LT(missed_share(finer), missed_share(r));

  // Contractancy: eps_v > 0 at first, maximum at a few 1e-4 axial strain (hmodel.md: +1.1e-4
  // at 3e-4), then the sign changes near 1e-3 with q/p about 1.42.
  const auto max_contraction = std::max_element(rows.begin(), rows.end(),
                                                [](const ElementRecord& a, const ElementRecord& b) {
                                                  return a.volumetric_strain < b.volumetric_strain;
                                                });
  EXPECT_GT(max_contraction->volumetric_strain, 0.5e-4);
  EXPECT_LT(max_contraction->volumetric_strain, 2.5e-4);
  EXPECT_LT(max_contraction->axial_strain, 1e-3);
  const auto crossing = std::find_if(max_contraction, rows.end(), [](const ElementRecord& row) {
    return row.volumetric_strain < 0.0;
  });
  ASSERT_NE(crossing, rows.end());
  EXPECT_GT(crossing->axial_strain, 0.5e-3);
  EXPECT_LT(crossing->axial_strain, 2e-3);
  EXPECT_NEAR(crossing->q_over_p, 1.42, 0.12);
  // Strong dilatancy afterwards: -d eps_v / d eps_a about 1 between 2 % and 10 %.
  const ElementRecord& at2 = rows[200];
  const ElementRecord& at10 = rows[1000];
  const double dilatancy =
      -(at10.volumetric_strain - at2.volumetric_strain) / (at10.axial_strain - at2.axial_strain);
  EXPECT_GT(dilatancy, 0.7);
  EXPECT_LT(dilatancy, 1.6);
  // Peak inside the path, then softening; the peak angle is high for phi_g = 25 deg (45-49 deg
  // in the prototype).
  EXPECT_GT(r.axial_strain_at_peak, 0.002);
  EXPECT_LT(r.axial_strain_at_peak, 0.05);
  EXPECT_LT(rows.back().q_over_p, 0.93 * r.peak_q_over_p);
  EXPECT_GT(r.phi_peak_deg, 44.0);
  EXPECT_LT(r.phi_peak_deg, 50.0);
  // Massive failure: most meso-structures are labelled within 1 % axial strain.
  EXPECT_LT(rows[100].active_fraction, 0.2);
  EXPECT_GT(rows[100].active_fraction, 0.0);
  std::printf(
      "peak q/p %.4f (phi %.2f deg) at eps_a %.4f; eps_v max %.2e at %.2e, zero at %.2e "
      "(q/p %.3f); dilatancy 2-10 %% %.2f; active at 1 %%: %.3f\n",
      r.peak_q_over_p, r.phi_peak_deg, r.axial_strain_at_peak, max_contraction->volumetric_strain,
      max_contraction->axial_strain, crossing->axial_strain, crossing->q_over_p, dilatancy,
      rows[100].active_fraction);
}

TEST(DrainedTriaxial, PeakConvergesWithTheOrientationCount) {
  // The peak is reached below 3 % axial strain for every count; 4 % keeps the suite fast.
  const int counts[] = {50, 100, 300, 1000, 3000, 10000};
  double peaks[6];
  std::printf("%12s %12s %14s %10s\n", "orientations", "peak q/p", "eps_a at peak", "time (s)");
  for (int i = 0; i < 6; ++i) {
    const ElementResult r = triaxial(counts[i], 0.04);
    peaks[i] = r.peak_q_over_p;
    std::printf("%12d %12.4f %14.4f %10.3f\n", r.orientations, r.peak_q_over_p,
                r.axial_strain_at_peak, r.wall_time_s);
  }
  const double reference = peaks[5];
  EXPECT_NEAR(peaks[4], reference, 0.02 * reference);  // 3000
  EXPECT_NEAR(peaks[3], reference, 0.02 * reference);  // 1000
  // Coarse grids fail in synchronised groups and under-estimate the peak.
  EXPECT_LT(peaks[2], reference);
  EXPECT_GT(std::abs(peaks[0] - reference), std::abs(peaks[3] - reference));
}

TEST(DrainedTriaxial, PsiJitterSeedBarelyMatters) {
  const double a = triaxial(1000, 0.02, 1).peak_q_over_p;
  const double b = triaxial(1000, 0.02, 2).peak_q_over_p;
  EXPECT_NE(a, b);
  EXPECT_NEAR(a, b, 0.01 * a);
}

TEST(Oedometer, LateralStressBelowVerticalAndSymmetric) {
  ElementTestOptions options;
  options.kind = ElementTestKind::oedometer;
  options.orientations = 1000;
  options.final_strain = 0.002;
  options.strain_step = 2e-5;
  const ElementResult r = run_element_test(options);
  const ElementRecord& last = r.records.back();
  const double k0 = last.stress(0, 0) / last.stress(2, 2);
  EXPECT_GT(k0, 0.1);
  EXPECT_LT(k0, 1.0);
  EXPECT_NEAR(last.stress(0, 0), last.stress(1, 1), 0.02 * std::abs(last.stress(0, 0)));
  EXPECT_NEAR(last.volumetric_strain, last.axial_strain, 1e-15);  // no lateral strain
  EXPECT_GT(last.p, 1e5);
  std::printf("oedometer: K0 = %.3f at eps_a = %.4f, sigma_v = %.0f Pa\n", k0, last.axial_strain,
              -last.stress(2, 2));
}

TEST(Confinement, AnisotropicTargetIsReachedByTheStressPath) {
  const RveModel model(MicroParameters{},
                       std::make_shared<const OrientationSet>(OrientationSet::quadrature(600, 3)));
  Eigen::Matrix3d target = Eigen::Matrix3d::Zero();
  target(0, 0) = target(1, 1) = -0.5e5;  // K0 = 0.5 geostatic state, sigma_v = 100 kPa
  target(2, 2) = -1e5;
  RveState state;
  const Eigen::Matrix3d strain = model.confine(state, target);
  const Eigen::Matrix3d stress = model.stress(state);
  EXPECT_LT((stress - target).cwiseAbs().maxCoeff(), 1e-3 * 1e5);
  EXPECT_LT(strain(2, 2), 0.0);  // shortened vertically
  EXPECT_GT(state.active_fraction, 0.0);
  // Isotropic targets are reached exactly and cost nothing beyond the copy.
  RveState iso;
  model.confine(iso, -2e5 * Eigen::Matrix3d::Identity());
  EXPECT_LT((model.stress(iso) + 2e5 * Eigen::Matrix3d::Identity()).norm(), 1e-9 * 2e5);
}

TEST(Confinement, RefusesAStressRatioBeyondTheRvesStrength) {
  // q/p = 3 (1 - K0) / (1 + 2 K0): 0.88 at K0 = 0.445 is carried (some meso-structures open on
  // the way), 2.25 at K0 = 0.1 is beyond the peak, and the path ends with every meso-structure
  // open and no stress: refused, not returned.
  const RveModel model(MicroParameters{},
                       std::make_shared<const OrientationSet>(OrientationSet::quadrature(100, 1)));
  const auto geostatic = [](double k0) {
    Eigen::Matrix3d target = Eigen::Matrix3d::Zero();
    target(0, 0) = target(1, 1) = -k0 * 1e3;
    target(2, 2) = -1e3;
    return target;
  };
  RveState state;
  model.confine(state, geostatic(0.445));
  EXPECT_LT((model.stress(state) - geostatic(0.445)).cwiseAbs().maxCoeff(), 0.01e3);
  EXPECT_LT(state.active_fraction, 1.0);
  EXPECT_GT(state.active_fraction, 0.5);
  try {
    model.confine(state, geostatic(0.1));
    ADD_FAILURE() << "K0 = 0.1 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot carry the target stress"), std::string::npos)
        << e.what();
  }
}

TEST(SimpleShear, ReachesAPeakShearStressRatio) {
  ElementTestOptions options;
  options.kind = ElementTestKind::shear;
  options.orientations = 1000;
  options.final_strain = 0.03;
  const ElementResult r = run_element_test(options);
  double peak_ratio = 0.0;
  for (const ElementRecord& row : r.records) {
    // Normal stress held; the same failure jumps as in triaxial (max 3.4 kPa with 1000
    // orientations, 1.2 kPa with 3000).
    EXPECT_NEAR(row.stress(2, 2), -1e5, 0.05e5);
    peak_ratio = std::max(peak_ratio, std::abs(row.stress(0, 2)) / -row.stress(2, 2));
  }
  // tau / sigma_n at peak between the inter-granular tan(phi_g) and the triaxial peak.
  EXPECT_GT(peak_ratio, std::tan(25.0 * 3.14159265358979 / 180.0));
  EXPECT_LT(peak_ratio, 1.2);
  std::printf("simple shear: peak tau/sigma_n = %.3f\n", peak_ratio);
}

}  // namespace
}  // namespace mesosph::micro

namespace mesosph::micro {
namespace {

TEST(ModelOptions, AlternativesOfHmodelAreSwitchableAndBehaveAsReported) {
  // The label matters where failed meso-structures stay failed: under the paper's rule.
  ElementTestOptions options;
  options.kind = ElementTestKind::triaxial;
  options.micro.reactivation = Reactivation::paper;
  options.orientations = 1000;
  options.final_strain = 0.04;
  const ElementResult reference = run_element_test(options);
  // Per-hexagon label: hmodel.md section 6 reports a peak about 3 % lower.
  options.micro.label = FailureLabel::per_hexagon;
  const ElementResult per_hexagon = run_element_test(options);
  options.micro.label = FailureLabel::per_mesostructure;
  // Box volume: same forces for the same strain, stresses scaled by V_polyhedron / V_box.
  options.micro.volume = MesoVolume::box;
  const ElementResult box = run_element_test(options);
  options.micro.volume = MesoVolume::polyhedron;
  options.micro.closure = LateralClosure::without_g2;
  const ElementResult old_closure = run_element_test(options);
  std::printf(
      "peak q/p: reference %.4f, per-hexagon label %.4f, box volume %.4f, old closure "
      "%.4f\n",
      reference.peak_q_over_p, per_hexagon.peak_q_over_p, box.peak_q_over_p,
      old_closure.peak_q_over_p);
  const double drop = 1.0 - per_hexagon.peak_q_over_p / reference.peak_q_over_p;
  EXPECT_GT(drop, 0.01);
  EXPECT_LT(drop, 0.08);
  const double alpha0 = initial_opening_angle(0.53);
  EXPECT_NEAR(box.bulk_modulus / reference.bulk_modulus,
              virgin_volume(alpha0, 1.0) / virgin_volume(alpha0, 0.0), 1e-3);
  EXPECT_NE(old_closure.peak_q_over_p, reference.peak_q_over_p);
}

TEST(DrainedTriaxial, StopsWhereTheRveCanNoLongerHoldTheLateralStress) {
  // At 1 kPa the contacts overlap by about 1e-6 r: 52 meso-structures all open within about
  // 0.1 % of axial strain (at 100 kPa they last to 7 %). With none in contact the RVE carries no
  // stress, so no lateral strain holds p0: the test stops there and keeps only the steps that
  // held it. Which step the last meso-structures fail at depends on the rounding of the build
  // (0.079 % with FMA, 0.112 % without), so the bounds are those of the physics.
  ElementTestOptions options;
  options.kind = ElementTestKind::triaxial;
  options.micro.reactivation = Reactivation::paper;
  options.p0 = 1e3;
  options.orientations = 52;
  options.final_strain = 0.01;
  options.strain_step = 1e-5;
  const ElementResult r = run_element_test(options);
  std::printf("%s; peak q/p %.4f\n", r.stopped.c_str(), r.peak_q_over_p);
  ASSERT_FALSE(r.stopped.empty());
  EXPECT_NE(r.stopped.find("every meso-structure has opened"), std::string::npos);
  const ElementRecord& last = r.records.back();
  EXPECT_GT(last.axial_strain, 2e-4);
  EXPECT_LT(last.axial_strain, 3e-3);
  EXPECT_GT(last.active_fraction, 0.0);
  // What is kept still holds the lateral stress within p0, and nothing is many times p0.
  for (const ElementRecord& row : r.records) {
    ASSERT_LE(row.control_residual, options.p0) << "at axial strain " << row.axial_strain;
    ASSERT_LT(row.p, 5.0 * options.p0) << "at axial strain " << row.axial_strain;
  }
  // The peak comes from those steps: a frictional q/p near 2 (1.96 with FMA, 2.03 without),
  // not the 3 of an axial stress alone.
  EXPECT_GT(r.peak_q_over_p, 1.8);
  EXPECT_LT(r.peak_q_over_p, 2.2);
  EXPECT_LT(r.axial_strain_at_peak, last.axial_strain);
  // At 100 kPa and 200 orientations the same test reaches its final strain.
  options.p0 = 1e5;
  options.orientations = 200;
  options.final_strain = 0.1;
  options.strain_step = 1e-4;
  EXPECT_TRUE(run_element_test(options).stopped.empty());
}

}  // namespace
}  // namespace mesosph::micro
