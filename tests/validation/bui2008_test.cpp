// Bui et al. 2008: the aluminium-bar column (a = 0.5) with Drucker-Prager comes to rest, keeps its
// initial height at the back (a < 0.65), and fails along a straight surface. Run at 4 mm spacing
// here (the shipped case uses 2 mm).
#include <gtest/gtest.h>

#include "tests/validation/validation_support.hpp"

namespace mesosph::validation {
namespace {

TEST(Bui2008, ColumnComesToRestKeepingItsBackHeight) {
  const auto out =
      run_case_file<2>("validation/bui2008.toml", {"sph.spacing=0.004", "case.end_time=0.8"});
  ASSERT_EQ(out.result.status, "completed");
  const auto& last = out.rows.back();
  const double dx = 0.004;
  // Height at the back wall: the tallest particle within one spacing of it.
  double back_height = 0.0;
  for (std::size_t i = 0; i < out.particles.size(); ++i)
    if (out.particles.position[i][0] < dx)
      back_height = std::max(back_height, out.particles.position[i][1] + dx / 2);
  std::printf(
      "Bui 2008 (4 mm): run-out %.4f m ([L] = %.3f), back height %.4f m, failure surface "
      "%.1f deg, at rest from t = %.3f s\n",
      last.front_x, last.L_norm, back_height, out.result.failure_surface_angle_deg,
      out.result.time_to_rest);
  EXPECT_GE(out.result.time_to_rest, 0.0) << "not at rest by the end";
  EXPECT_NEAR(back_height, 0.1, dx);
  EXPECT_GT(last.L_norm, 0.3);  // it did collapse and run out
  // A straight failure surface steeper than the friction angle, as for a Rankine wedge
  // (45 + phi/2 = 54.9 deg for phi = 19.8).
  EXPECT_GT(out.result.failure_surface_angle_deg, 19.8);
  EXPECT_LT(out.result.failure_surface_angle_deg, 75.0);
}

}  // namespace
}  // namespace mesosph::validation
