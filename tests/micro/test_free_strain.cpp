// RveState::free_strain: the strain a stress-free RVE can take before any of its contacts can
// close, the bound behind the lazy rule of open RVEs (rve_material.hpp). Checked against what it
// promises: an RVE with stress has none; an opened one keeps exactly zero stress under any strain
// of that size (and twice it, the bound's own margin), in random directions and after paths that
// leave its hexagons at different angles; the bound is not vacuous (a compression some fifty
// times larger closes contacts again); the vectorised pass agrees with one orientation at a time.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "solver/micro/mesostructure.hpp"
#include "solver/micro/parameters.hpp"
#include "solver/micro/rve.hpp"
#include "tests/support/random_strain.hpp"

namespace mesosph::micro {
namespace {

std::shared_ptr<const OrientationSet> grid(int count) {
  return std::make_shared<const OrientationSet>(OrientationSet::quadrature(count, 3));
}

// The free strain and the blocks' waits apply under the paper's rule only: renewed
// meso-structures are born in contact.
MicroParameters papers_rule() {
  MicroParameters p;
  p.reactivation = Reactivation::paper;
  return p;
}

using testing::random_direction;

// Extension paths from 1 kPa, applied in steps of 1e-5, that leave every meso-structure open:
// isotropic, and two uneven ones (extension mostly along x; extension with shear), which leave
// the hexagons of different orientations at different openings.
std::vector<Eigen::Matrix3d> opening_paths() {
  Eigen::Matrix3d uneven = Eigen::Matrix3d::Zero();
  uneven.diagonal() << 1.0, 0.4, 0.2;
  Eigen::Matrix3d sheared = 0.3 * Eigen::Matrix3d::Identity();
  sheared(0, 1) = sheared(1, 0) = 0.25;
  return {Eigen::Matrix3d::Identity() / std::sqrt(3.0), uneven / uneven.norm(),
          sheared / sheared.norm()};
}

RveState opened(const RveModel& model, const Eigen::Matrix3d& direction, double strain) {
  RveState state = model.isotropic_state(1e3);
  const int steps = static_cast<int>(std::ceil(strain / 1e-5));
  for (int k = 0; k < steps; ++k) model.update(state, direction * (strain / steps));
  return state;
}

TEST(FreeStrain, AnRveThatCarriesStressHasNone) {
  const RveModel model(papers_rule(), grid(60));
  const RveState state = model.isotropic_state(1e3);
  EXPECT_NEAR(state.active_fraction, 1.0, 1e-12);
  EXPECT_EQ(state.free_strain, 0.0);
  // A virgin RVE touches without force: any compression loads it.
  EXPECT_EQ(model.virgin_state().free_strain, 0.0);
}

TEST(FreeStrain, TableOnesBoundIsSixPointOne) {
  // rho = kt / kn = 0.6 and G2 on: D = 6 - 0.8 s^2 + 1.2 s is least at s = -1, 4, and
  // K = 1 + (18 + 2 rho 2) / 4 (rve.cpp).
  const RveModel model(papers_rule(), grid(12));
  EXPECT_DOUBLE_EQ(model.closure_amplification(), 1.0 + (18.0 + 2.4) / 4.0);
}

TEST(FreeStrain, NoStrainOfTwiceItsSizeGivesAnOpenedRveStress) {
  const RveModel model(papers_rule(), grid(60));
  std::mt19937 random(7);
  for (const Eigen::Matrix3d& path : opening_paths()) {
    for (const double strain : {1e-4, 1e-3, 1e-2}) {
      const RveState start = opened(model, path, strain);
      ASSERT_EQ(model.stress(start).norm(), 0.0) << strain;
      ASSERT_GT(start.free_strain, 0.0) << strain;
      for (int trial = 0; trial < 100; ++trial) {
        RveState state = start;
        const Eigen::Matrix3d increment = 2.0 * start.free_strain * random_direction(random);
        EXPECT_EQ(model.update(state, increment).norm(), 0.0)
            << "path " << path << ", opened by " << strain << ", trial " << trial;
        EXPECT_EQ(state.active_fraction, 0.0);
      }
    }
  }
}

TEST(FreeStrain, ACompressionFiftyTimesLargerClosesContacts) {
  // The bound is conservative, not empty: compressing back along the opening path first loads
  // meso-structures again after 46 to 68 times the free strain (the worst-case angle and
  // direction of K, the longest length and the factor 2 make up the difference). Without the
  // blocks' own waits: with them the RVE's free strain is what its blocks have left, after the
  // strain they already hold (test_block_wait.cpp compares the strain that loads it again).
  MicroParameters whole_rve = papers_rule();
  whole_rve.lazy_open_blocks = false;
  const RveModel model(whole_rve, grid(60));
  for (const Eigen::Matrix3d& path : opening_paths()) {
    for (const double strain : {1e-4, 1e-3}) {
      RveState state = opened(model, path, strain);
      const double free = state.free_strain;
      ASSERT_GT(free, 0.0);
      double applied = 0.0;
      while (model.stress(state).norm() == 0.0 && applied < 1000.0 * free) {
        model.update(state, -0.1 * free * path);
        applied += 0.1 * free;
      }
      EXPECT_GT(model.stress(state).norm(), 0.0) << strain;
      EXPECT_GT(applied, 2.0 * free);
      EXPECT_LT(applied, 100.0 * free) << "path " << path << ", opened by " << strain;
    }
  }
}

TEST(FreeStrain, IsTheReachOfEveryWeightedMesostructure) {
  // The update's free strain is the vectorised pass over the blocks (closure_reach), its
  // padding lanes masked by their zero weight; here it is recomputed one orientation at a time.
  // 60 orientations leave a partly filled last block. Without the blocks' own waits, which take
  // it block by block (test_block_wait.cpp).
  MicroParameters whole_rve = papers_rule();
  whole_rve.lazy_open_blocks = false;
  const RveModel model(whole_rve, grid(60));
  ASSERT_NE(model.orientations().size() % meso_block, 0);
  for (const Eigen::Matrix3d& path : opening_paths()) {
    const RveState state = opened(model, path, 1e-3);
    ASSERT_GT(state.free_strain, 0.0);
    double gap = std::numeric_limits<double>::infinity(), longest = 0.0;
    for (int m = 0; m < state.count; ++m) {
      const auto v = [&](MesoField f) { return state.value(f, m); };
      const double ln = v(MesoField::l_n), lt = v(MesoField::l_t), lw = v(MesoField::l_w);
      gap = std::min(
          gap, closure_gap(v(MesoField::a_overlap_inclined), v(MesoField::a_overlap_vertical),
                           v(MesoField::b_overlap_inclined), v(MesoField::b_overlap_vertical), ln,
                           lt, lw, true));
      longest = std::max(longest, longest_length(ln, lt, lw));
    }
    EXPECT_EQ(state.free_strain, model.free_strain(gap, longest));
  }
}

TEST(FreeStrain, WetRvesAndRecreatedOrRenewedHexagonsHaveNone) {
  // Capillary bridges pull across open gaps, re-created hexagons follow another update, and
  // renewed meso-structures are back in contact.
  MicroParameters wet;
  wet.water_content = 0.1;
  MicroParameters recreate;
  recreate.reactivation = Reactivation::recreate_from_lengths;
  MicroParameters renew;
  renew.reactivation = Reactivation::renew_at_void_ratio;
  for (const MicroParameters& parameters : {wet, recreate, renew}) {
    const RveModel model(parameters, grid(60));
    EXPECT_FALSE(model.has_free_strain_bound());
    const RveState state = opened(model, Eigen::Matrix3d::Identity() / std::sqrt(3.0), 1e-2);
    EXPECT_EQ(state.free_strain, 0.0);
  }
  EXPECT_TRUE(RveModel(papers_rule(), grid(60)).has_free_strain_bound());
}

TEST(FreeStrain, TheGapIsTheOpeningTheLabelNeedsClosed) {
  // Hexagon A open by 1e-3 r (its inclined contact), hexagon B closed, lengths near the virgin
  // ones: under the paper's label the meso-structure counts again once A closes, per hexagon it
  // already counts (B).
  EXPECT_EQ(closure_gap(-1e-3, 2e-6, 1e-6, 1e-6, 3.8, 3.3, 3.3, true), 1e-3);
  EXPECT_EQ(closure_gap(-1e-3, 2e-6, 1e-6, 1e-6, 3.8, 3.3, 3.3, false), 0.0);
  // Both open: the wider opening per meso-structure, the narrower per hexagon.
  EXPECT_EQ(closure_gap(-1e-3, 2e-6, 1e-6, -4e-3, 3.8, 3.3, 3.3, true), 4e-3);
  EXPECT_EQ(closure_gap(-1e-3, 2e-6, 1e-6, -4e-3, 3.8, 3.3, 3.3, false), 1e-3);
  // A pathological contact (l2 nearing 2r) that is nearer than the openings sets the gap.
  EXPECT_NEAR(closure_gap(-1e-3, 2e-6, 1e-6, -4e-3, 3.8, 2.0005, 3.3, true), 5e-4, 1e-15);
  EXPECT_EQ(longest_length(3.8, 2.0005, 3.9), 3.9);
}

}  // namespace
}  // namespace mesosph::micro
