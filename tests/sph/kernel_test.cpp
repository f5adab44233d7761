// Cubic-spline kernel: normalisation, partition of unity on a lattice, gradient consistency and
// antisymmetry, in 2D and 3D.
#include "solver/sph/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mesosph::sph {
namespace {

template <int Dim>
struct LatticeSums {
  double sum_w = 0.0;                      // sum_j V W(x_i - x_j): 1 (partition of unity)
  Vec<Dim> sum_grad = Vec<Dim>::Zero();    // sum_j V grad W: 0
  Mat<Dim> sum_x_grad = Mat<Dim>::Zero();  // sum_j V (x_j - x_i) (x) grad_i W: -I
};

template <int Dim>
LatticeSums<Dim> lattice_sums(double dx, double h_over_dx, const Vec<Dim>& offset) {
  CubicSplineKernel<Dim> kernel(h_over_dx * dx);
  LatticeSums<Dim> s;
  const int reach = static_cast<int>(std::ceil(2.0 * h_over_dx)) + 1;
  const double volume = std::pow(dx, Dim);
  const int kmax = Dim == 3 ? reach : 0;
  for (int k = -kmax; k <= kmax; ++k)
    for (int j = -reach; j <= reach; ++j)
      for (int i = -reach; i <= reach; ++i) {
        Vec<Dim> xj;
        xj[0] = i * dx;
        xj[1] = j * dx;
        if constexpr (Dim == 3) xj[2] = k * dx;
        const Vec<Dim> x_ij = offset - xj;
        s.sum_w += volume * kernel.value(x_ij.norm());
        const Vec<Dim> grad = kernel.gradient(x_ij);
        s.sum_grad += volume * grad;
        s.sum_x_grad += volume * (xj - offset) * grad.transpose();
      }
  return s;
}

TEST(CubicSplineKernel, IntegratesToOneIn2DAnd3D) {
  // Radial quadrature of W over its support: 2 pi int W r dr (2D), 4 pi int W r^2 dr (3D).
  const double h = 0.37;
  CubicSplineKernel<2> k2(h);
  CubicSplineKernel<3> k3(h);
  const int n = 20000;
  double i2 = 0.0, i3 = 0.0;
  for (int s = 0; s < n; ++s) {
    const double r = (s + 0.5) * 2.0 * h / n;
    const double dr = 2.0 * h / n;
    i2 += 2.0 * std::numbers::pi * r * k2.value(r) * dr;
    i3 += 4.0 * std::numbers::pi * r * r * k3.value(r) * dr;
  }
  EXPECT_NEAR(i2, 1.0, 1e-7);
  EXPECT_NEAR(i3, 1.0, 1e-7);
  EXPECT_EQ(k2.value(2.0 * h), 0.0);
  EXPECT_EQ(k3.value(2.0 * h + 1e-9), 0.0);
}

TEST(CubicSplineKernel, DerivativeMatchesFiniteDifference) {
  CubicSplineKernel<2> k(1.0);
  for (double r : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
    const double e = 1e-6;
    const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
    EXPECT_NEAR(k.derivative_over_r(r) * r, fd, 1e-6) << "r = " << r;
  }
}

template <int Dim>
double consistency_error(const LatticeSums<Dim>& s, double dx) {
  return std::abs(s.sum_w - 1.0) + s.sum_grad.norm() * dx +
         (s.sum_x_grad - Mat<Dim>::Identity()).norm();
}

template <int Dim>
void check_lattice_consistency() {
  // The lattice sums equal the kernel's integrals (sum V W = 1, sum V grad W = 0,
  // sum V x_ji (x) grad W = I) up to the lattice's quadrature error, which shrinks as the kernel
  // covers more particles; on a node, sum V grad W vanishes exactly by symmetry.
  const double dx = 1e-3;
  Vec<Dim> offset = Vec<Dim>::Constant(0.27e-3);
  offset[0] = 0.41e-3;
  for (const Vec<Dim>& at : {Vec<Dim>(Vec<Dim>::Zero()), offset}) {
    const auto coarse = lattice_sums<Dim>(dx, 1.3, at);
    const auto wide = lattice_sums<Dim>(dx, 2.0, at);
    if (at.isZero()) {
      EXPECT_NEAR(coarse.sum_grad.norm() * dx, 0.0, 1e-12);
    }
    EXPECT_LT(consistency_error(coarse, dx), 0.03);
    EXPECT_LT(consistency_error(wide, dx), 0.5 * consistency_error(coarse, dx));
  }
}

TEST(CubicSplineKernel, PartitionOfUnityAndGradientConsistency2D) {
  check_lattice_consistency<2>();
}
TEST(CubicSplineKernel, PartitionOfUnityAndGradientConsistency3D) {
  check_lattice_consistency<3>();
}

TEST(CubicSplineKernel, GradientIsAntisymmetric) {
  CubicSplineKernel<3> k(0.01);
  const Vec<3> xi(0.003, -0.004, 0.011), xj(-0.002, 0.001, 0.004);
  const Vec<3> g = k.gradient(xi - xj);
  EXPECT_LE((g + k.gradient(xj - xi)).norm(), 1e-15 * g.norm());
  // And points from j to i scaled by a negative derivative: repulsive for a positive pressure.
  EXPECT_LT(k.gradient(xi - xj).dot(xi - xj), 0.0);
}

}  // namespace
}  // namespace mesosph::sph
