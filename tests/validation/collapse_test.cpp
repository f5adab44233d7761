// The multi-scale collapse end to end, coarse: cell500 in plane strain (10 mm lattice, 100
// particles) with 24 orientations per RVE. It guards the coupling (geostatic confinement, gate,
// Coulomb floor, RVE stress in the momentum balance) against regressions; the paper-scale
// comparison with Lube 2005 is `mesosph run cases/collapse/...` (README, "Collapse results").
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/validation/validation_support.hpp"

namespace mesosph::validation {
namespace {

// cell500-plane-strain at 24 orientations with extra overrides, checked for what any rule must
// give: both stages complete, the RVEs settle without losing a contact, and the front spreads to
// [t] = 6 without ever retreating.
auto coarse_collapse(std::vector<std::string> overrides) {
  // 100 particles: one thread does it best, and ctest runs tests side by side (results do not
  // depend on the thread count).
  omp_set_num_threads(1);
  overrides.insert(overrides.end(), {"micro.orientations=24", "output.particles=false"});
  auto out = run_case_file<2>("collapse/cell500-plane-strain.toml", overrides);
  EXPECT_EQ(out.result.status, "completed");
  EXPECT_GE(out.rows.size(), 100u);
  if (out.rows.empty()) return out;
  const auto& first = out.rows.front();
  const auto& last = out.rows.back();
  std::printf(
      "cell500 plane strain, 24 orientations: [L] = %.4f, [H] = %.4f at [t] = %.2f, "
      "settling residual %.2e M g Hi, active fraction %.3f -> %.4f\n",
      last.L_norm, last.H_norm, last.t_norm, out.result.settling_residual, first.active_fraction,
      last.active_fraction);
  // Stage 1: the isotropically confined RVEs settle without losing a contact.
  EXPECT_LT(out.result.settling_residual, 1e-9);
  EXPECT_NEAR(first.active_fraction, 1.0, 1e-9);
  EXPECT_NEAR(first.L_norm, 0.0, 1e-6);
  // Stage 2 to [t] = 6: the column spreads and its front never retreats.
  EXPECT_GT(last.t_norm, 6.0);
  for (std::size_t k = 1; k < out.rows.size(); ++k)
    EXPECT_GE(out.rows[k].front_x, out.rows[k - 1].front_x - 0.5 * 0.01) << "row " << k;
  return out;
}

TEST(MultiscaleCollapse, CoarsePlaneStrainColumnRunsOutWithinStoredBounds) {
  const auto out = coarse_collapse({});
  ASSERT_FALSE(out.rows.empty());
  const auto& last = out.rows.back();
  // Stored bounds, measured here: [L] = 1.595, [H] = 0.989. With so few orientations the run-out
  // depends on the quadrature itself: the same case gave [L] = 1.344 with the set's polar axis
  // along z instead of y, and 1.796 with 50 orientations; the bounds span that spread.
  // (Lube 2005 gives [L] = 1.2 and [H] = 1.0 at a = 1.)
  EXPECT_GT(last.L_norm, 1.3);
  EXPECT_LT(last.L_norm, 2.1);
  EXPECT_GT(last.H_norm, 0.93);
  EXPECT_LE(last.H_norm, 1.0 + 0.5 * 0.01 / 0.1);
  // In the flow almost every meso-structure opens (see the README): the guard of that finding.
  EXPECT_LT(last.active_fraction, 0.2);
}

TEST(MultiscaleCollapse, RenewedMesostructuresKeepAStaticCoreAndShortenTheRunOut) {
  // micro.reactivation = "renew_failed" (README, "Collapse results"): failed meso-structures
  // come back as virgin ones, so the column stays frictional where it fails.
  const auto out = coarse_collapse({"micro.reactivation=\"renew_failed\""});
  ASSERT_FALSE(out.rows.empty());
  const auto& last = out.rows.back();
  // Stored bounds, measured here: [L] = 1.239, [H] = 0.999, against 1.595 with the paper's rule
  // (the test above). The back keeps its full height: a static core stays behind the wedge that
  // fails, where the paper's rule lets the whole column creep.
  EXPECT_GT(last.L_norm, 1.0);
  EXPECT_LT(last.L_norm, 1.45);
  EXPECT_GT(last.H_norm, 0.99);
}

}  // namespace
}  // namespace mesosph::validation
