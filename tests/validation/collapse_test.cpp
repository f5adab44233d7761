// The multi-scale collapse end to end, coarse: cell500 in plane strain (10 mm lattice, 100
// particles) with 24 orientations per RVE. It guards the coupling (geostatic confinement, gate,
// Coulomb floor, RVE stress in the momentum balance) against regressions; the paper-scale
// comparison with Lube 2005 is `mesosph run cases/collapse/...` (README, "Collapse results").
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/material/rve_material.hpp"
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
  // Stored bounds, measured here: [L] = 1.595, [H] = 0.989 on an AVX-512 machine; 1.541 on an
  // AVX2 one, and 1.741 there with stress-free RVEs waiting for contact (micro.lazy_open, the
  // default). With so few orientations the run-out depends on the quadrature itself: the same
  // case gave [L] = 1.344 with the set's polar axis along z instead of y, and 1.796 with 50
  // orientations; the bounds span that spread.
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

TEST(MultiscaleCollapse, StressFreeRvesThatWaitForContactSkipUpdatesNotPhysics) {
  // micro.lazy_open (README, "The multi-scale coupling"): the coarse column to [t] = 3, where the
  // flow is under way and most RVEs are open, with the rule and without it.
  omp_set_num_threads(1);
  struct Run {
    double L_norm = 0.0, H_norm = 0.0, deferred_share = 0.0;
    std::uint64_t steps = 0, updates = 0;
  };
  const auto run = [](bool lazy_open) {
    const auto config = scenario::read_case_file(
        std::filesystem::path(MESOSPH_CASES_DIR) / "collapse/cell500-plane-strain.toml",
        {"micro.orientations=24", "output.particles=false", "case.end_time=0.3",
         std::string("micro.lazy_open=") + (lazy_open ? "true" : "false")});
    auto built = scenario::build_scene<2>(config);
    sph::Simulation<2> sim(built.scene);
    Recorder<2> recorder;
    const scenario::RunResult result = scenario::run_case<2>(config, sim, built, {&recorder});
    EXPECT_EQ(result.status, "completed");
    const auto* rve = dynamic_cast<const material::RveMaterial*>(sim.scene().material.get());
    Run r;
    if (!rve || recorder.rows.empty()) return r;
    r.L_norm = recorder.rows.back().L_norm;
    r.H_norm = recorder.rows.back().H_norm;
    r.steps = recorder.rows.back().step;
    r.updates = rve->updates();
    r.deferred_share = static_cast<double>(rve->deferred_updates()) /
                       static_cast<double>(rve->updates() + rve->deferred_updates());
    return r;
  };
  const Run waits = run(true), every_step = run(false);
  std::printf(
      "to [t] = 3: [L] %.4f and %.4f, [H] %.4f and %.4f, %llu and %llu RVE updates "
      "(%.1f and %.1f %% deferred), with and without the rule\n",
      waits.L_norm, every_step.L_norm, waits.H_norm, every_step.H_norm,
      static_cast<unsigned long long>(waits.updates),
      static_cast<unsigned long long>(every_step.updates), 100.0 * waits.deferred_share,
      100.0 * every_step.deferred_share);
  ASSERT_GT(every_step.L_norm, 0.1);  // the flow is under way
  // The flow amplifies any rounding-level change: the column fails at a bifurcation, and the
  // farthest of its 100 particles is one particle. Measured with micro.seed = 1 to 4, with and
  // without the rule, on two builds whose pair sums differ only in rounding: [L] at [t] = 3
  // spans 0.506-0.690 (mean 0.617 with the rule, 0.611 without), the rule moves a run by -0.032
  // to +0.089, and rounding alone moves the same run by up to 0.109 (+21 %). The band is 1.5
  // lattice spacings (one spacing is dx / Li = 0.1 in [L]), beyond that.
  EXPECT_NEAR(waits.L_norm, every_step.L_norm, 0.15);
  EXPECT_NEAR(waits.H_norm, every_step.H_norm, 0.01);
  EXPECT_NEAR(static_cast<double>(waits.steps), static_cast<double>(every_step.steps),
              0.01 * static_cast<double>(every_step.steps));
  // The stress-based rule alone defers a few per cent; the open RVEs' wait a quarter or more.
  EXPECT_LT(every_step.deferred_share, 0.1);
  EXPECT_GT(waits.deferred_share, 0.25);
  EXPECT_LT(static_cast<double>(waits.updates), 0.8 * static_cast<double>(every_step.updates));
}

}  // namespace
}  // namespace mesosph::validation
