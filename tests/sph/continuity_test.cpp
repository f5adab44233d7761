// The two SPH forms of the continuity equation on a uniform expansion v = eps x, where
// d rho / dt = -rho div v = -Dim eps rho is known: both agree with it where the density is
// uniform; at a particle with half its neighbours' density the mass form (Eq. 5 as printed) runs
// twice as fast, the volume form does not.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/material/linear_elastic.hpp"
#include "solver/sph/kernel.hpp"
#include "solver/sph/simulation.hpp"

namespace mesosph::sph {
namespace {

constexpr double dx = 0.01, rho0 = 2000.0, eps = 0.5;  // 1/s
constexpr int n = 15;                                  // particles per side
constexpr std::size_t centre = (n / 2) * n + n / 2;

// An n x n lattice of elastic particles at `density` (their masses consistent with it), the
// first at `corner`, moving with `velocity(x)`; no stress yet.
template <class Velocity>
Scene<2> elastic_block(ContinuityForm form, double density, const Vec<2>& corner,
                       Velocity velocity) {
  Scene<2> scene;
  scene.sph.spacing = dx;
  scene.sph.continuity = form;
  scene.material =
      std::make_shared<material::LinearElastic>(material::ElasticParameters{rho0, 1e6, 0.3});
  auto& p = scene.particles;
  p.resize(static_cast<std::size_t>(n * n));
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) {
      const auto k = static_cast<std::size_t>(b * n + a);
      const Vec<2> x = corner + Vec<2>(a * dx, b * dx);
      p.position[k] = p.initial_position[k] = x;
      p.velocity[k] = velocity(x);
      p.stress[k].setZero();
      p.density[k] = density;
      p.mass[k] = density * dx * dx;
      p.id[k] = static_cast<std::int64_t>(k);
    }
  scene.domain_min = Vec<2>::Constant(-10.0);
  scene.domain_max = Vec<2>::Constant(10.0);
  return scene;
}

// Separating pairs: no artificial viscosity.
Scene<2> expanding_block(ContinuityForm form, double centre_density) {
  Scene<2> scene = elastic_block(form, rho0, Vec<2>::Constant(-(n / 2) * dx),
                                 [](const Vec<2>& x) { return Vec<2>(eps * x); });
  scene.particles.density[centre] = centre_density;
  return scene;
}

// The divergence of v = eps x as the lattice's kernel sums give it at the centre:
// -sum_j V_j (v_i - v_j) . grad_i W_ij with V_j = dx^2 (the continuum's 2 eps within about 1 %,
// the moment error of the cubic spline at h = 1.3 dx).
double lattice_divergence() {
  const CubicSplineKernel<2> kernel(1.3 * dx);
  double div = 0.0;
  for (int b = -3; b <= 3; ++b)
    for (int a = -3; a <= 3; ++a) {
      const Vec<2> x_ij = -Vec<2>(a * dx, b * dx);  // x_i - x_j with x_i = 0
      const double r = x_ij.norm();
      if (r == 0.0 || r >= kernel.support_radius()) continue;
      const Vec<2> grad = x_ij * kernel.derivative_over_r(r);
      div -= dx * dx * (eps * x_ij).dot(grad);  // v_i - v_j = eps x_ij
    }
  return div;
}

// d ln rho / dt of the centre particle after one step, in units of the lattice's -div v.
double rate_over_exact(ContinuityForm form, double centre_density) {
  Simulation<2> sim(expanding_block(form, centre_density));
  sim.step();
  return sim.scene().particles.density_rate[centre] / centre_density / -lattice_divergence();
}

TEST(Continuity, TheLatticeDivergenceIsTheContinuumOne) {
  EXPECT_NEAR(lattice_divergence() / (2.0 * eps), 1.0, 0.02);
}

TEST(Continuity, BothFormsGiveTheDivergenceWhereTheDensityIsUniform) {
  for (auto form : {ContinuityForm::mass, ContinuityForm::volume})
    EXPECT_NEAR(rate_over_exact(form, rho0), 1.0, 1e-9);
}

TEST(Continuity, OnlyTheMassFormOverrunsTheDivergenceOfALessDenseParticle) {
  EXPECT_NEAR(rate_over_exact(ContinuityForm::mass, 0.5 * rho0), 2.0, 1e-9);  // rho_j / rho_i
  EXPECT_NEAR(rate_over_exact(ContinuityForm::volume, 0.5 * rho0), 1.0, 1e-9);
}

// A block at half the reference density on a frictionless floor of dummy particles, stretched
// away from it (v = eps y): a particle of the first layer sees the dummies as neighbours.
Scene<2> dilated_block_on_floor(ContinuityForm form, WallDensity wall_density) {
  Scene<2> scene = elastic_block(form, 0.5 * rho0, Vec<2>(-(n / 2) * dx, 0.5 * dx),
                                 [](const Vec<2>& x) { return Vec<2>(0.0, eps * x.y()); });
  scene.sph.wall_density = wall_density;
  Wall<2> floor;
  floor.name = "floor";
  floor.normal = Vec<2>(0.0, 1.0);
  scene.walls.push_back(floor);
  auto& w = scene.wall_particles;
  w.volume = dx * dx;
  for (int b = 0; b < 3; ++b)
    for (int a = -3; a < n + 3; ++a) {
      w.position.push_back(Vec<2>((a - n / 2) * dx, -(b + 0.5) * dx));
      w.wall.push_back(0);
    }
  return scene;
}

TEST(Continuity, DummiesAtTheNeighboursDensityKeepTheMassFormOnTheDivergence) {
  // Uniform density, consistent masses: away from walls both forms agree exactly. Next to the
  // floor the mass form weighs each dummy by its mass rho_w V_wall: at the reference density the
  // dummies are twice as dense as the dilated block and its first layer loses density faster
  // than the divergence says; at the neighbours' density the two forms agree there too.
  constexpr std::size_t first_layer = n / 2;  // x = 0, y = dx / 2
  const auto after_a_step = [](ContinuityForm form, WallDensity wall_density) {
    Simulation<2> sim(dilated_block_on_floor(form, wall_density));
    sim.step();
    return sim;
  };
  const auto volume = after_a_step(ContinuityForm::volume, WallDensity::material);
  const auto mass_neighbours = after_a_step(ContinuityForm::mass, WallDensity::neighbours);
  const auto mass_material = after_a_step(ContinuityForm::mass, WallDensity::material);
  const double exact = volume.scene().particles.density_rate[first_layer];
  ASSERT_LT(exact, 0.0);  // stretched away from the floor, it dilates
  EXPECT_NEAR(mass_neighbours.scene().particles.density_rate[first_layer], exact,
              1e-9 * std::abs(exact));
  EXPECT_LT(mass_material.scene().particles.density_rate[first_layer], 1.2 * exact);
  // The wetted dummies carry the Shepard mean of the block's density, or the reference density.
  const auto& wn = mass_neighbours.scene().wall_particles;
  const auto& wm = mass_material.scene().wall_particles;
  int wetted = 0;
  for (std::size_t k = 0; k < wn.size(); ++k) {
    if (!wn.wetted[k]) continue;
    ++wetted;
    EXPECT_NEAR(wn.density[k], 0.5 * rho0, 1e-9 * rho0) << k;
    EXPECT_DOUBLE_EQ(wm.density[k], rho0) << k;
  }
  EXPECT_GT(wetted, n);
}

}  // namespace
}  // namespace mesosph::sph
