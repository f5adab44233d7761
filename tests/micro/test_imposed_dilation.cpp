// A strain-driven RVE at a column's confinement (300 Pa), as an SPH particle drives it:
// plane-strain compression along z with a lateral extension along x that imposes a dilatancy beta =
// d eps_v / d eps_a. Linear contacts store an elastic strain of only p0 / K (4e-7 here), far less
// than the strain an SPH step gives a flowing particle (about 1e-5), so whether the RVE carries
// stress must not depend on the step: it carries stress while the imposed dilation stays below the
// packing's own dilatancy and none beyond it.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>

#include "solver/micro/orientations.hpp"
#include "solver/micro/parameters.hpp"
#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

struct Response {
  double mean_pressure = 0.0;  // Pa, compression-positive, over 1-2 % axial strain
  double mean_sin_phi = 0.0;   // (s_z - s_x) / (s_z + s_x), over the same window
  double largest_pressure = 0.0;
};

Response sheared(double dilatancy, double step) {
  const MicroParameters parameters;  // Table 1, renew_at_void_ratio, e0 = 0.53
  const auto orientations =
      std::make_shared<const OrientationSet>(OrientationSet::quadrature(100, 1));
  const RveModel model(parameters, orientations);
  RveState state = model.isotropic_state(300.0);
  Eigen::Matrix3d increment = Eigen::Matrix3d::Zero();  // tension-positive
  increment(2, 2) = -step;
  increment(0, 0) = step * (1.0 + dilatancy);
  const int steps = static_cast<int>(0.02 / step + 0.5);
  Response r;
  int counted = 0;
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Matrix3d sigma = model.update(state, increment);
    if (i * step <= 0.01) continue;
    const double p = -sigma.trace() / 3.0;
    const double sz = -sigma(2, 2), sx = -sigma(0, 0);
    r.mean_pressure += p;
    r.mean_sin_phi += sz + sx > 0.0 ? (sz - sx) / (sz + sx) : 0.0;
    r.largest_pressure = std::max(r.largest_pressure, std::abs(p));
    ++counted;
  }
  r.mean_pressure /= counted;
  r.mean_sin_phi /= counted;
  return r;
}

TEST(ImposedDilation, TheResponseAtAColumnsConfinementDoesNotDependOnTheStrainStep) {
  // A step of 25 times the elastic strain p0 / K, as in a flowing SPH particle, against one of a
  // quarter of it.
  const Response fine = sheared(0.4, 1e-7);
  const Response sph_like = sheared(0.4, 1e-5);
  EXPECT_NEAR(sph_like.mean_pressure / fine.mean_pressure, 1.0, 1e-3);
  EXPECT_NEAR(sph_like.mean_sin_phi, fine.mean_sin_phi, 1e-3);
}

TEST(ImposedDilation, TheRveCarriesStressOnlyWhileTheImposedDilationIsBelowItsOwn) {
  // Dense (e0 = 0.53): a dilation of 0.4 per unit of axial strain is less than the packing wants,
  // so its contacts are compressed and the pressure climbs far above p0 with a frictional stress
  // ratio; at 1.2 every meso-structure is pulled apart as soon as it is born and the RVE carries
  // nothing, whatever the step.
  const Response held = sheared(0.4, 1e-5);
  EXPECT_GT(held.mean_pressure, 100.0 * 300.0);
  EXPECT_GT(held.mean_sin_phi, 0.5);  // phi above 30 deg
  for (double step : {1e-7, 1e-5}) {
    const Response pulled = sheared(1.2, step);
    EXPECT_EQ(pulled.largest_pressure, 0.0) << "step " << step;
  }
}

}  // namespace
}  // namespace mesosph::micro
