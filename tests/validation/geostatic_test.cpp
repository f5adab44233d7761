// A column at rest between rigid walls: sigma_v = rho g depth below the top two layers (within 2 %
// for the continuum materials, 5 % for the 3D-H RVEs), no drift over 10^4 damped steps, kinetic
// energy decaying.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/validation/validation_support.hpp"

namespace mesosph::validation {
namespace {

void check_geostatic(const std::string& file, double tolerance = 0.02) {
  const auto config = scenario::read_case_file(std::filesystem::path(MESOSPH_CASES_DIR) / file);
  auto built = scenario::build_scene<2>(config);
  const auto initial = built.scene.particles;
  sph::Simulation<2> sim(built.scene);
  Recorder<2> recorder;
  const auto result = scenario::run_case<2>(config, sim, built, {&recorder});
  ASSERT_EQ(result.status, "completed");
  EXPECT_GE(result.settling_steps, 10000u);
  const auto& p = sim.scene().particles;
  const double rho = config.material.density(), g = config.gravity;
  const double height = config.geometry.column_height, dx = config.sph.spacing;
  double worst = 0.0, drift = 0.0, lateral = 0.0, vertical = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    drift = std::max(drift, (p.position[i] - initial.position[i]).norm());
    if (initial.position[i][1] > height - 2.0 * dx) continue;
    const double expected = -rho * g * (height - initial.position[i][1]);
    worst = std::max(worst, std::abs(p.stress[i](1, 1) - expected) / std::abs(expected));
    lateral += p.stress[i](0, 0), vertical += p.stress[i](1, 1);
  }
  std::printf(
      "%s: worst |sigma_yy - rho g depth| / rho g depth = %.4f, lateral ratio sigma_xx / "
      "sigma_yy %.3f, drift %.2e m, residual kinetic energy %.2e M g H\n",
      file.c_str(), worst, lateral / vertical, drift, result.settling_residual);
  EXPECT_LT(worst, tolerance);
  EXPECT_LT(drift, 0.05 * dx);                // no creep: particles stay on their lattice sites
  EXPECT_LT(result.settling_residual, 1e-9);  // the damped settling leaves the column at rest
}

TEST(Geostatic, ElasticColumnCarriesItsWeight) {
  check_geostatic("validation/geostatic_elastic.toml");
}
TEST(Geostatic, DruckerPragerColumnCarriesItsWeight) {
  check_geostatic("validation/geostatic_drucker_prager.toml");
}
TEST(Geostatic, MultiscaleColumnCarriesItsWeight) {
  // 24 meso-structures per RVE: their stress jumps by a few per cent as groups slide.
  check_geostatic("validation/geostatic_multiscale.toml", 0.05);
}

}  // namespace
}  // namespace mesosph::validation
