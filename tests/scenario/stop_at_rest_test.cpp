// case.stop_at_rest: a run ends once it has been still for the hold, counted from its last motion
// and not before a lifted gate has cleared the column; without the key it runs to end_time.
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <string>
#include <vector>

#include "solver/scenario/case_run.hpp"

namespace mesosph::scenario {
namespace {

RunResult run_geostatic_column(const std::vector<std::string>& extra) {
  // An elastic column between rigid walls, settled: it stays still after release.
  omp_set_num_threads(1);
  std::vector<std::string> overrides = {"case.end_time=0.02", "settling.duration=0.01"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const CaseConfig config = read_case_file(
      std::filesystem::path(MESOSPH_CASES_DIR) / "validation/geostatic_elastic.toml", overrides);
  auto built = build_scene<2>(config);
  sph::Simulation<2> sim(built.scene);
  return run_case<2>(config, sim, built, {});
}

TEST(StopAtRest, AColumnThatStaysStillEndsAfterTheHold) {
  const RunResult held = run_geostatic_column({"case.stop_at_rest=0.004"});
  EXPECT_TRUE(held.ended_at_rest);
  EXPECT_EQ(held.status, "completed");
  EXPECT_EQ(held.time_to_rest, 0.0);  // never moved after release
  // It ends at the first step past the hold, a step or so after 0.004 s.
  const double last_dt = 0.01 / static_cast<double>(held.settling_steps);
  EXPECT_GE(held.final_metrics.t, 0.004 - 1e-12);
  EXPECT_LT(held.final_metrics.t, 0.004 + 3.0 * last_dt);

  const RunResult full = run_geostatic_column({});
  EXPECT_FALSE(full.ended_at_rest);
  EXPECT_GE(full.final_metrics.t, 0.02 - 1e-12);
  EXPECT_LT(full.final_metrics.t, 0.02 + 3.0 * last_dt);
  EXPECT_EQ(full.time_to_rest, 0.0);
  // The same run, cut short: the steps after the hold are the ones saved, and the column is where
  // the full run leaves it.
  EXPECT_LT(held.steps - held.settling_steps, (full.steps - full.settling_steps) / 4);
  EXPECT_NEAR(held.final_metrics.L_norm, full.final_metrics.L_norm, 1e-5);
  EXPECT_NEAR(held.final_metrics.H_norm, full.final_metrics.H_norm, 1e-5);
}

TEST(StopAtRest, RestIsCountedFromTheLastMotionAndNotBeforeTheGateClears) {
  // Gate clear at 0.1 s, hold 0.02 s.
  EXPECT_FALSE(rest_held(0.119, 0.0, 0.1, 0.02));
  EXPECT_TRUE(rest_held(0.12, 0.0, 0.1, 0.02));
  // Moving until 0.15 s: still only from there.
  EXPECT_FALSE(rest_held(0.169, 0.15, 0.1, 0.02));
  EXPECT_TRUE(rest_held(0.17, 0.15, 0.1, 0.02));
  // No gate: from release.
  EXPECT_TRUE(rest_held(0.02, 0.0, 0.0, 0.02));
  // Off.
  EXPECT_FALSE(rest_held(100.0, 0.0, 0.0, 0.0));

  CaseConfig config;
  config.geometry.column_height = 0.1;
  config.geometry.gate_speed = 1.0;
  config.geometry.gate = GateMode::lift;
  EXPECT_DOUBLE_EQ(gate_clear_time(config, true), 0.1);
  EXPECT_DOUBLE_EQ(gate_clear_time(config, false), 0.0);
  config.geometry.gate = GateMode::remove;
  EXPECT_DOUBLE_EQ(gate_clear_time(config, true), 0.0);
}

}  // namespace
}  // namespace mesosph::scenario
