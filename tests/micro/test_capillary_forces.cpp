// The capillary forces as the stress update evaluates them: from the hexagons' (sin, cos), a
// block of meso-structures at a time, through the vector math of solver/micro/vector_math.hpp.
// Besides the native build's suite, tests/CMakeLists.txt builds this file with the target
// narrowed to AVX2 and to no vector extension, so each path of vector_math.hpp runs here.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "solver/micro/capillary.hpp"
#include "solver/micro/vector_math.hpp"

namespace mesosph::micro {
namespace {

constexpr double pi = std::numbers::pi;

// Distance in units in the last place between two finite doubles.
std::int64_t ulps_between(double a, double b) {
  const auto ordered = [](double x) {
    const auto i = std::bit_cast<std::int64_t>(x);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

#ifdef MESOSPH_EXPECTED_VECTOR_PATH
TEST(VectorMath, CompiledPathIsTheOneThisSuiteIsBuiltFor) {
  EXPECT_EQ(std::string(vector_math_path), MESOSPH_EXPECTED_VECTOR_PATH);
}
#endif

// glibc documents libmvec's acos and pow within 4 ulp of the correctly rounded result; the
// scalar path is libm itself.
TEST(VectorMath, AcosOfABlockIsWithinFourUlpOfLibm) {
  constexpr int n = simd_width_doubles;
  std::int64_t worst = 0;
  int count = 0;
  const auto check = [&](const double* x) {
    double y[n];
    acos_block(x, y);
    for (int i = 0; i < n; ++i) {
      worst = std::max(worst, ulps_between(y[i], std::acos(x[i])));
      ++count;
    }
  };
  double x[n];
  for (int k = 0; k <= 20000; k += n) {
    for (int i = 0; i < n; ++i) x[i] = std::clamp(-1.0 + 1e-4 * (k + i), -1.0, 1.0);
    check(x);
  }
  // The ends, zero of both signs, and the neighbourhood of +-1 where acos is steepest.
  const double edges[n] = {-1.0, 1.0, 0.0, -0.0, 1.0 - 1e-15, -1.0 + 1e-15, 0.5, -0.5};
  check(edges);
  std::printf("acos, %s path: %d values, at most %lld ulp from libm\n", vector_math_path, count,
              static_cast<long long>(worst));
  EXPECT_LE(worst, 4);
  double ends[n];
  acos_block(edges, ends);
  EXPECT_EQ(ends[0], pi);
  EXPECT_EQ(ends[1], 0.0);
}

TEST(VectorMath, PowOfABlockIsWithinFourUlpOfLibm) {
  constexpr int n = simd_width_doubles;
  std::int64_t worst = 0;
  int count = 0;
  // 1 / 0.293 is the exponent of the capillary block (Eq. 27's filling angle, inverted).
  for (const double e : {1.0 / 0.293, 0.293, 0.5, 2.0, 1.0 / 3.0}) {
    for (int k = 0; k < 8000; k += n) {
      double x[n], y[n];
      for (int i = 0; i < n; ++i) x[i] = 1e-6 * std::pow(1.003, k + i);  // 1e-6 ... 2.6e4
      pow_block(x, e, y);
      for (int i = 0; i < n; ++i) {
        worst = std::max(worst, ulps_between(y[i], std::pow(x[i], e)));
        ++count;
      }
    }
  }
  std::printf("pow, %s path: %d values, at most %lld ulp from libm\n", vector_math_path, count,
              static_cast<long long>(worst));
  EXPECT_LE(worst, 4);
}

// The stress update's evaluation from the hexagons' (sin, cos) against the reference split, over
// every branch of Eq. 33: neither limit, the inclined limit, and both.
TEST(CapillaryModelForces, FromTheHexagonAnglesEqualTheReferenceSplit) {
  int neither = 0, inclined_only = 0, both = 0;
  double worst = 0.0;
  for (const double water_content : {0.001, 0.03, 0.10, 0.30}) {
    for (const CapillaryFit fit : {CapillaryFit::clamp_at_minimum, CapillaryFit::raw_polynomial}) {
      MicroParameters parameters;
      parameters.water_content = water_content;
      parameters.capillary_fit = fit;
      const CapillaryModel model(parameters);
      for (double a_deg = 30.0; a_deg <= 80.0; a_deg += 1.7) {
        for (double b_deg = 30.0; b_deg <= 80.0; b_deg += 2.3) {
          const double a = a_deg * pi / 180.0, b = b_deg * pi / 180.0;
          const CapillarySplit split =
              split_capillary_water(model.water_volume_star(), 0.5 * (a + b), fit);
          (split.vertical_limited ? both : split.inclined_limited ? inclined_only : neither)++;
          const CapillaryModel::Forces reference = model.bridge_forces(0.5 * (a + b));
          // The kernel's (sin, cos) are unit to first order only: scale them off the circle.
          const CapillaryModel::Forces fast = model.bridge_forces(
              1.000001 * std::sin(a), 1.000001 * std::cos(a), std::sin(b), std::cos(b));
          const auto relative = [](double x, double y) {
            return std::abs(x - y) / std::max(std::abs(y), 1e-300);
          };
          worst = std::max({worst, relative(fast.inclined, reference.inclined),
                            relative(fast.vertical, reference.vertical),
                            relative(fast.inclined_volume_star, reference.inclined_volume_star),
                            relative(fast.vertical_volume_star, reference.vertical_volume_star)});
        }
      }
    }
  }
  std::printf("%d + %d + %d angle pairs (neither limit, inclined, both): largest difference %.2e\n",
              neither, inclined_only, both, worst);
  EXPECT_GT(neither, 0);
  EXPECT_GT(inclined_only, 0);
  EXPECT_GT(both, 0);
  EXPECT_LT(worst, 1e-12);
}

// The block form, with a different angle pair in every lane (the stress update's form).
TEST(CapillaryModelForces, ABlockEqualsTheReferenceLaneByLane) {
  MicroParameters parameters;
  parameters.water_content = 0.10;
  const CapillaryModel model(parameters);
  constexpr int n = simd_width_doubles;
  double worst = 0.0;
  for (int block = 0; block < 50; ++block) {
    double sa[n], ca[n], sb[n], cb[n], alpha_mean[n];
    for (int i = 0; i < n; ++i) {
      const double a = (31.0 + 0.137 * (block * n + i)) * pi / 180.0;  // 31 ... 85.7 deg
      const double b = (85.0 - 0.119 * (block * n + i)) * pi / 180.0;  // 85 ... 37.5 deg
      sa[i] = std::sin(a), ca[i] = std::cos(a), sb[i] = std::sin(b), cb[i] = std::cos(b);
      alpha_mean[i] = 0.5 * (a + b);
    }
    CapillaryModel::ForceBlock forces;
    model.bridge_forces(sa, ca, sb, cb, forces);
    for (int i = 0; i < n; ++i) {
      const CapillaryModel::Forces reference = model.bridge_forces(alpha_mean[i]);
      worst = std::max(
          {worst, std::abs(forces.inclined[i] / reference.inclined - 1.0),
           std::abs(forces.vertical[i] / reference.vertical - 1.0),
           std::abs(forces.inclined_volume_star[i] / reference.inclined_volume_star - 1.0),
           std::abs(forces.vertical_volume_star[i] / reference.vertical_volume_star - 1.0)});
    }
  }
  std::printf("block of %d lanes, %s path: largest difference %.2e\n", n, vector_math_path, worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(CapillaryModelForces, ABridgeHoldsUpToItsRuptureDistance) {
  // Rupture at V*^(1/3): V* = 0.125 breaks beyond a gap of 0.5 r; overlaps always hold.
  EXPECT_TRUE(CapillaryModel::holds(-0.3, 0.125));
  EXPECT_TRUE(CapillaryModel::holds(0.0, 0.0));
  EXPECT_TRUE(CapillaryModel::holds(0.4999, 0.125));
  EXPECT_FALSE(CapillaryModel::holds(0.5001, 0.125));
  EXPECT_FALSE(CapillaryModel::holds(1e-6, 0.0));
}

}  // namespace
}  // namespace mesosph::micro
