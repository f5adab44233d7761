// The spreading stages of a collapse (paper Sec. 3.3) on curves whose stage speeds are known.
#include "solver/scenario/spreading_stages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/scenario/binary_stream.hpp"

namespace mesosph::scenario {
namespace {

// The paper's four stages drawn exactly: [L] = 0.5 [t]^2 to [t] = 1 (accelerating), slope 1 to 2,
// decelerating to rest at 3 ([L] = 1.5 + ([t] - 2) - ([t] - 2)^2 / 2), then constant at 2.
double paper_curve(double t) {
  if (t < 1.0) return 0.5 * t * t;
  if (t < 2.0) return 0.5 + (t - 1.0);
  if (t < 3.0) return 1.5 + (t - 2.0) - 0.5 * (t - 2.0) * (t - 2.0);
  return 2.0;
}

TEST(SpreadingStages, MeanSpeedsAndLengthsOfTheFourStages) {
  std::vector<double> t, l;
  for (int k = 0; k <= 500; ++k) {  // outputs every 0.01, as a case's output interval does
    t.push_back(0.01 * k);
    l.push_back(paper_curve(t.back()));
  }
  const SpreadingStages s = spreading_stages(t, l);
  EXPECT_NEAR(s.L_norm_at[0], 0.5, 1e-12);
  EXPECT_NEAR(s.L_norm_at[1], 1.5, 1e-12);
  EXPECT_NEAR(s.L_norm_at[2], 2.0, 1e-12);
  EXPECT_NEAR(s.speed[0], 0.5, 1e-12);  // mean of an acceleration from rest to speed 1
  EXPECT_NEAR(s.speed[1], 1.0, 1e-12);
  EXPECT_NEAR(s.speed[2], 0.5, 1e-12);
  EXPECT_NEAR(s.speed[3], 0.0, 1e-12);  // at rest
}

TEST(SpreadingStages, InterpolatesBetweenOutputsAndLeavesLaterStagesOpen) {
  // Outputs at [t] = 0, 0.8, 1.6, 2.4 on the line [L] = 0.3 [t]: the run ends inside stage 3.
  const std::vector<double> t{0.0, 0.8, 1.6, 2.4}, l{0.0, 0.24, 0.48, 0.72};
  const SpreadingStages s = spreading_stages(t, l);
  EXPECT_NEAR(s.L_norm_at[0], 0.3, 1e-12);
  EXPECT_NEAR(s.L_norm_at[1], 0.6, 1e-12);
  EXPECT_TRUE(std::isnan(s.L_norm_at[2]));
  EXPECT_NEAR(s.speed[0], 0.3, 1e-12);
  EXPECT_NEAR(s.speed[1], 0.3, 1e-12);
  EXPECT_TRUE(std::isnan(s.speed[2]));
  EXPECT_TRUE(std::isnan(s.speed[3]));
  EXPECT_TRUE(std::isnan(spreading_stages({}, {}).speed[0]));
}

TEST(SpreadingStages, TheRecorderKeepsItsCurveThroughACheckpoint) {
  SpreadingRecorder<2> before;
  for (int k = 0; k <= 400; ++k) {
    ColumnMetrics m;
    m.t_norm = 0.01 * k;
    m.L_norm = paper_curve(m.t_norm);
    before.record(m);
  }
  BinaryWriter w;
  before.save_state(w);
  const std::string bytes = w.take();
  SpreadingRecorder<2> after;
  BinaryReader r(bytes, "test.ckpt", "section observer/spreading");
  after.restore_state(r);
  r.finish();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(after.stages().speed[k], before.stages().speed[k]);
  EXPECT_NEAR(after.stages().speed[3], 0.0, 1e-12);
}

}  // namespace
}  // namespace mesosph::scenario
