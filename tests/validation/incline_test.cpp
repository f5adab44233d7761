// A block on an inclined floor: a = g sin(theta) without friction; at rest when tan(theta) < mu;
// a = g (sin theta - mu cos theta) when it slides.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/validation/validation_support.hpp"

namespace mesosph::validation {
namespace {

// Least-squares slope of the block's mean velocity over the second half of the run.
double measured_acceleration(const std::vector<scenario::ColumnMetrics>& rows) {
  const double t0 = rows.back().t / 2.0;
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  for (const auto& m : rows) {
    if (m.t < t0) continue;
    n += 1;
    st += m.t;
    sv += m.block_velocity;
    stt += m.t * m.t;
    stv += m.t * m.block_velocity;
  }
  return (n * stv - st * sv) / (n * stt - st * st);
}

constexpr double kDegree = std::numbers::pi / 180.0;

TEST(Incline, FrictionlessBlockAcceleratesAtGSinTheta) {
  const auto out = run_case_file<2>("validation/incline_block.toml", {"floor.friction=0"});
  ASSERT_EQ(out.result.status, "completed");
  const double expected = 9.81 * std::sin(30.0 * kDegree);
  const double a = measured_acceleration(out.rows);
  std::printf("frictionless: a = %.4f m/s^2, g sin(theta) = %.4f\n", a, expected);
  EXPECT_NEAR(a, expected, 0.03 * expected);
}

TEST(Incline, BlockStaysAtRestWhenTanThetaIsBelowMu) {
  const auto out = run_case_file<2>("validation/incline_block.toml", {"floor.incline_deg=10"});
  ASSERT_EQ(out.result.status, "completed");
  ASSERT_LT(std::tan(10.0 * kDegree), 0.3);
  const auto& last = out.rows.back();
  std::printf("tan(theta) < mu: displacement %.2e m, velocity %.2e m/s\n", last.block_displacement,
              last.block_velocity);
  // At rest: it moves less than a hundredth of a particle spacing over 0.2 s.
  EXPECT_LT(std::abs(last.block_displacement), 0.01 * 0.0025);
  EXPECT_LT(std::abs(last.block_velocity), 1e-3);
}

TEST(Incline, SlidingBlockDeceleratesByMuGCosTheta) {
  const auto out = run_case_file<2>("validation/incline_block.toml");
  ASSERT_EQ(out.result.status, "completed");
  const double expected = 9.81 * (std::sin(30.0 * kDegree) - 0.3 * std::cos(30.0 * kDegree));
  const double a = measured_acceleration(out.rows);
  std::printf("Coulomb mu = 0.3: a = %.4f m/s^2, g (sin - mu cos) = %.4f\n", a, expected);
  EXPECT_NEAR(a, expected, 0.03 * expected);
}

}  // namespace
}  // namespace mesosph::validation
