// The pair sums of one step against Eq. 5 written out over every ordered pair, with
// Monaghan's viscosity (Eq. 6) in its textbook form: the solver's branch-free viscosity, its
// products of inverse densities, the cell list's order and the Verlet candidates change nothing
// beyond round-off (measured: 4e-16 of the sum of the terms' magnitudes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/sph/kernel.hpp"
#include "solver/sph/simulation.hpp"
#include "tests/support/free_block.hpp"

namespace mesosph::sph {
namespace {

// A block of particles in random motion and random stress, no walls, no gravity: one step's
// accelerations are Eq. 5 at the state before the step, and its density rate (mass form) and
// velocity gradient are those of the kicked velocities at the positions before the drift. With a
// Verlet skin some candidates lie beyond the support and must count for nothing.
class StepSums : public ::testing::TestWithParam<double> {};

TEST_P(StepSums, EqualEquationFiveOverEveryOrderedPair) {
  Scene<3> scene = testing::free_block<3>(17, 9, 9);
  scene.sph.neighbour_skin = GetParam();
  const ParticleSet<3> before = scene.particles;
  const SphParameters sph = scene.sph;
  const auto material = scene.material;

  Simulation<3> sim(std::move(scene));
  sim.step();
  const ParticleSet<3>& after = sim.scene().particles;

  const CubicSplineKernel<3> kernel(sph.smoothing_length());
  const double h = sph.smoothing_length();
  double worst_a = 0.0, worst_rate = 0.0, worst_l = 0.0, pairs = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    Vec<3> a = Vec<3>::Zero();
    double rate = 0.0;
    Mat3 l = Mat3::Zero();
    double scale_a = 0.0, scale_rate = 0.0, scale_l = 0.0;
    for (std::size_t j = 0; j < before.size(); ++j) {
      if (j == i) continue;
      const Vec<3> x_ij = before.position[i] - before.position[j];
      if (x_ij.norm() >= kernel.support_radius()) continue;
      pairs += 1.0;
      const Vec<3> grad = kernel.gradient(x_ij);
      const Vec<3> v_ij = before.velocity[i] - before.velocity[j];
      const double rho_i = before.density[i], rho_j = before.density[j];
      double pi = 0.0;
      if (v_ij.dot(x_ij) < 0.0) {
        const double mu = h * v_ij.dot(x_ij) / (x_ij.squaredNorm() + std::pow(0.1 * h, 2));
        const double c = 0.5 * (material->wave_speed(rho_i) + material->wave_speed(rho_j));
        pi = (-sph.viscosity_alpha * c * mu + sph.viscosity_beta * mu * mu) /
             (0.5 * (rho_i + rho_j));
      }
      const Vec<3> term =
          before.mass[j] *
          (((before.stress[i] + before.stress[j]) / (rho_i * rho_j)) * grad - pi * grad);
      a += term;
      scale_a += term.norm();
      const Vec<3> kicked_ij = after.velocity[i] - after.velocity[j];
      rate += before.mass[j] * kicked_ij.dot(grad);
      scale_rate += std::abs(before.mass[j] * kicked_ij.dot(grad));
      const Mat3 dl = -(before.mass[j] / rho_j) * kicked_ij * grad.transpose();
      l += dl;
      scale_l += dl.norm();
    }
    worst_a = std::max(worst_a, (after.acceleration[i] - a).norm() / scale_a);
    worst_rate = std::max(worst_rate, std::abs(after.density_rate[i] - rate) / scale_rate);
    worst_l = std::max(worst_l, (after.velocity_gradient[i] - l).norm() / scale_l);
  }
  EXPECT_GT(pairs, 30.0 * static_cast<double>(before.size()));  // 60-odd neighbours inside
  EXPECT_LT(worst_a, 1e-14);
  EXPECT_LT(worst_rate, 1e-14);
  EXPECT_LT(worst_l, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Skin, StepSums, ::testing::Values(0.0, 0.3));

}  // namespace
}  // namespace mesosph::sph
