// Reactivation::renew_failed: a meso-structure that fails is replaced by a virgin one in the same
// orientation. Checked against answers known without the kernel: the renewed fields are the
// virgin fields, a renewed RVE answers a compression exactly as a virgin one does, the paper's
// rule needs the opening gap closed first, and drained triaxial compression at the kPa stresses
// of a collapsing column keeps its frictional resistance.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "solver/micro/element_test.hpp"
#include "solver/micro/mesostructure.hpp"
#include "solver/micro/parameters.hpp"
#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

std::shared_ptr<const OrientationSet> grid(int count) {
  return std::make_shared<const OrientationSet>(OrientationSet::quadrature(count, 3));
}

MicroParameters with(Reactivation rule) {
  MicroParameters parameters;
  parameters.reactivation = rule;
  return parameters;
}

// Isotropic extension from 1 kPa, in steps of 1e-6, until no meso-structure carries force.
int open_everything(const RveModel& model, RveState& state) {
  const Eigen::Matrix3d extension = 1e-6 * Eigen::Matrix3d::Identity();
  int steps = 0;
  while (model.stress(state).norm() > 0.0 && steps < 1000) {
    model.update(state, extension);
    ++steps;
  }
  return steps;
}

TEST(Renewal, AFailedMesostructureBecomesTheVirginOne) {
  const RveModel model(with(Reactivation::renew_failed), grid(60));
  RveState state = model.isotropic_state(1e3);
  const int steps = open_everything(model, state);
  ASSERT_LT(steps, 1000);
  // 1 kPa over K = 0.77 GPa is a volumetric strain of 1.3e-6: a few steps of 3e-6 open all.
  EXPECT_LE(steps, 3);
  const RveState virgin = model.virgin_state();
  for (int f = 0; f < meso_field_count; ++f) {
    const auto field = static_cast<MesoField>(f);
    for (int m = 0; m < state.count; ++m) {
      EXPECT_EQ(state.value(field, m), virgin.value(field, m)) << "field " << f << " m " << m;
    }
  }
  EXPECT_EQ(model.stress(state).norm(), 0.0);
  // The kernel sums the volumes lane by lane, the read-out in order: equal to round-off.
  EXPECT_NEAR(state.mean_volume, virgin.mean_volume, 1e-13 * virgin.mean_volume);
}

TEST(Renewal, ARenewedRveIsCompressedAsAVirginOne) {
  const RveModel model(with(Reactivation::renew_failed), grid(60));
  RveState state = model.isotropic_state(1e3);
  open_everything(model, state);
  RveState virgin = model.virgin_state();
  const Eigen::Matrix3d compression = -2e-6 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d renewed_stress = model.update(state, compression);
  const Eigen::Matrix3d virgin_stress = model.update(virgin, compression);
  EXPECT_EQ((renewed_stress - virgin_stress).norm(), 0.0);
  // About K times the strain: 0.77 GPa x 6e-6 = 4.6 kPa of mean compression.
  const double p = -renewed_stress.trace() / 3.0;
  EXPECT_NEAR(p, model.elastic_moduli().bulk * 6e-6, 0.05 * model.elastic_moduli().bulk * 6e-6);
}

TEST(Renewal, ThePapersRuleFirstClosesTheGap) {
  // The same path under the paper's rule (integrate_open_geometry): after the extension the gap
  // is remembered, and a compression of a third of it leaves the RVE without stress.
  const RveModel model(with(Reactivation::integrate_open_geometry), grid(60));
  RveState state = model.isotropic_state(1e3);
  const Eigen::Matrix3d extension = 1e-5 * Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) model.update(state, extension);
  EXPECT_EQ(model.stress(state).norm(), 0.0);
  EXPECT_EQ(model.update(state, -extension).norm(), 0.0);
  const RveModel renewing(with(Reactivation::renew_failed), grid(60));
  RveState renewed = renewing.isotropic_state(1e3);
  for (int i = 0; i < 3; ++i) renewing.update(renewed, extension);
  EXPECT_GT(-renewing.update(renewed, -extension).trace() / 3.0, 1e3);
}

TEST(Renewal, DrainedTriaxialAtOneKilopascalKeepsItsFriction) {
  // At a column's stresses the paper's rule loses every meso-structure within a few per cent of
  // axial strain, and the test stops there; renewed meso-structures keep carrying the load, so
  // the stress ratio between 5 and 10 % strain stays near the one at 100 kPa (a cohesionless
  // frictional material).
  const auto run = [](Reactivation rule, double p0) {
    ElementTestOptions options;
    options.kind = ElementTestKind::triaxial;
    options.micro.reactivation = rule;
    options.p0 = p0;
    options.orientations = 200;
    options.final_strain = 0.10;
    options.strain_step = 1e-4;
    return run_element_test(options);
  };
  const auto late_mean = [](const ElementResult& r, double (*value)(const ElementRecord&)) {
    double sum = 0.0;
    int count = 0;
    for (const ElementRecord& row : r.records) {
      if (row.axial_strain >= 0.05) sum += value(row), ++count;
    }
    return sum / count;
  };
  const auto ratio = [](const ElementRecord& row) { return row.q_over_p; };
  const auto active = [](const ElementRecord& row) { return row.active_fraction; };
  const ElementResult paper = run(Reactivation::integrate_open_geometry, 1e3);
  const ElementResult renewed_low = run(Reactivation::renew_failed, 1e3);
  const ElementResult renewed_high = run(Reactivation::renew_failed, 1e5);
  std::printf(
      "paper's rule at 1 kPa: %s\n5-10 %% strain: renewal q/p %.3f (1 kPa), %.3f (100 kPa)\n",
      paper.stopped.c_str(), late_mean(renewed_low, ratio), late_mean(renewed_high, ratio));
  ASSERT_FALSE(paper.stopped.empty());
  EXPECT_LT(paper.records.back().axial_strain, 0.05);
  EXPECT_LT(paper.records.back().active_fraction, 0.05);
  EXPECT_TRUE(renewed_low.stopped.empty()) << renewed_low.stopped;
  EXPECT_TRUE(renewed_high.stopped.empty()) << renewed_high.stopped;
  EXPECT_GT(late_mean(renewed_low, active), 0.5);
  // The load is carried: on average the control holds the lateral stress at p0. Single steps
  // can miss it widely (up to 74 % with `mesosph element triaxial --p0 1000 --orientations 200
  // --reactivation renew_failed`), as renewals switch meso-structures on and off.
  const auto lateral = [](const ElementRecord& row) {
    return -0.5 * (row.stress(0, 0) + row.stress(1, 1));
  };
  EXPECT_NEAR(late_mean(renewed_low, lateral), 1e3, 0.02e3);
  EXPECT_NEAR(late_mean(renewed_low, ratio), late_mean(renewed_high, ratio),
              0.2 * late_mean(renewed_high, ratio));
  EXPECT_GT(late_mean(renewed_high, ratio), 1.2);
}

}  // namespace
}  // namespace mesosph::micro
