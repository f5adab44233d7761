// Objective stress rates on the classic test: hypoelastic simple shear (Dienes 1979).
// Jaumann: sigma_xy = G sin(gamma) (spurious oscillation); Green-Naghdi: monotonic growth.
// Rigid rotation: both rotate the stress rigidly.
#include "solver/sph/objective_rate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "solver/material/linear_elastic.hpp"

namespace mesosph::sph {
namespace {

template <int Dim>
Mat3 integrate(const Mat<Dim>& velocity_gradient, double duration, int steps, bool green_naghdi,
               const Mat3& initial, const material::ElasticParameters& elastic,
               bool track_frame = false, MidStepRotation mid = MidStepRotation::polar_of_mid_f) {
  Mat3 stress = initial;
  Mat<Dim> f = Mat<Dim>::Identity();
  Mat3 material_frame = Mat3::Identity();
  const double dt = duration / steps;
  for (int s = 0; s < steps; ++s) {
    const ObjectiveStep step = begin_objective_step<Dim>(
        stress, f, material_frame, velocity_gradient, dt, green_naghdi, track_frame, mid);
    const Mat3 frame =
        step.frame_stress + material::hooke_increment(elastic, step.strain_increment);
    stress = step.rotate_back * frame * step.rotate_back.transpose();
  }
  return stress;
}

TEST(ObjectiveRate, JaumannSimpleShearOscillatesAsGSinGamma) {
  const material::ElasticParameters e{1000.0, 2.6e6, 0.3};
  const double g = e.shear_modulus();
  Mat<2> l = Mat<2>::Zero();
  l(0, 1) = 1.0;  // shear rate 1/s
  for (double gamma : {1.0, 2.0, 3.5}) {
    const Mat3 s = integrate<2>(l, gamma, 20000, false, Mat3::Zero(), e);
    EXPECT_NEAR(s(0, 1) / g, std::sin(gamma), 2e-3) << "gamma = " << gamma;
    EXPECT_NEAR(s(0, 0) / g, 1.0 - std::cos(gamma), 2e-3);
  }
}

TEST(ObjectiveRate, JaumannInATrackedFrameGivesTheSameRate) {
  // The frame an RVE lives in under Jaumann (the integrated spin) integrates the same rate.
  const material::ElasticParameters e{1000.0, 2.6e6, 0.3};
  const double g = e.shear_modulus();
  Mat<2> l = Mat<2>::Zero();
  l(0, 1) = 1.0;
  for (double gamma : {1.0, 3.5}) {
    const Mat3 s = integrate<2>(l, gamma, 20000, false, Mat3::Zero(), e, true);
    EXPECT_NEAR(s(0, 1) / g, std::sin(gamma), 2e-3) << "gamma = " << gamma;
    EXPECT_NEAR(s(0, 0) / g, 1.0 - std::cos(gamma), 2e-3);
  }
}

TEST(ObjectiveRate, GreenNaghdiSimpleShearStaysMonotonic) {
  const material::ElasticParameters e{1000.0, 2.6e6, 0.3};
  const double g = e.shear_modulus();
  Mat<2> l = Mat<2>::Zero();
  l(0, 1) = 1.0;
  double previous = 0.0;
  for (double gamma : {1.0, 2.0, 4.0, 8.0}) {
    const Mat3 s = integrate<2>(l, gamma, 20000, true, Mat3::Zero(), e);
    EXPECT_GT(s(0, 1), previous) << "gamma = " << gamma;
    previous = s(0, 1);
  }
  // Dienes 1979 closed form with beta = atan(gamma / 2):
  //   sigma_xy = 2G cos 2b (2b - 2 tan 2b ln cos b - tan b)
  for (double gamma : {1.0, 4.0}) {
    const double b = std::atan(gamma / 2.0);
    const double closed =
        2.0 * std::cos(2 * b) * (2 * b - 2 * std::tan(2 * b) * std::log(std::cos(b)) - std::tan(b));
    for (MidStepRotation mid : {MidStepRotation::polar_of_mid_f, MidStepRotation::half_way}) {
      const Mat3 s = integrate<2>(l, gamma, 40000, true, Mat3::Zero(), e, false, mid);
      EXPECT_NEAR(s(0, 1) / g, closed, 2e-3 * std::abs(closed)) << "gamma = " << gamma;
    }
  }
}

TEST(ObjectiveRate, HalfWayRotationIsTheGeodesicMidpoint) {
  // b = a Rot(t, n) -> a Rot(t / 2, n), for turns up to nearly pi; past pi the shorter way round
  // is -(2 pi - t).
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int sample = 0; sample < 200; ++sample) {
    const Vec<3> axis_a = Vec<3>(unit(random), unit(random), unit(random)).normalized();
    const Vec<3> n = Vec<3>(unit(random), unit(random), unit(random)).normalized();
    const Mat3 a = Eigen::AngleAxisd(3.0 * unit(random), axis_a).toRotationMatrix();
    const double t = 3.1 * std::abs(unit(random));
    const Mat3 b = a * Eigen::AngleAxisd(t, n).toRotationMatrix();
    const Mat3 expected = a * Eigen::AngleAxisd(0.5 * t, n).toRotationMatrix();
    EXPECT_LT((half_way_rotation(a, b) - expected).norm(), 1e-14) << "turn " << t;
    const Mat3 long_way = a * Eigen::AngleAxisd(2.0 * std::numbers::pi - t, n).toRotationMatrix();
    const Mat3 short_mid = a * Eigen::AngleAxisd(-0.5 * t, n).toRotationMatrix();
    EXPECT_LT((half_way_rotation(a, long_way) - short_mid).norm(), 1e-14) << "turn " << t;
  }
  EXPECT_LT((half_way_rotation(Mat3::Identity(), Mat3::Identity()) - Mat3::Identity()).norm(),
            1e-16);
}

TEST(ObjectiveRate, HalfWayMidStepRotationConvergesToThePolarOneAtSecondOrder) {
  // A 3D flow of shear, stretch and spin to a strain of order one: the two mid-step rotations
  // give stresses that differ by O(dt^2): a quarter per halving of dt.
  const material::ElasticParameters e{1000.0, 2.6e6, 0.3};
  Mat<3> l;
  l << 0.2, 1.0, 0.3, -0.4, -0.1, 0.5, 0.2, -0.6, -0.1;
  Mat3 initial = Mat3::Zero();
  initial.diagonal() << -2e4, -3e4, -1e4;
  std::vector<double> gap;
  for (int steps : {250, 500, 1000}) {
    const Mat3 polar =
        integrate<3>(l, 1.5, steps, true, initial, e, false, MidStepRotation::polar_of_mid_f);
    const Mat3 half =
        integrate<3>(l, 1.5, steps, true, initial, e, false, MidStepRotation::half_way);
    gap.push_back((half - polar).norm() / polar.norm());
  }
  EXPECT_GT(gap[0], 1e-9);  // the two are different discretisations
  EXPECT_LT(gap[0], 1e-4);
  for (int k = 1; k < 3; ++k) EXPECT_NEAR(gap[k - 1] / gap[k], 4.0, 0.4) << k;
}

TEST(ObjectiveRate, RigidRotationRotatesTheStress) {
  const material::ElasticParameters e{1000.0, 2.6e6, 0.3};
  Mat3 initial = Mat3::Zero();
  initial(0, 0) = -100.0;
  initial(1, 1) = -300.0;
  initial(2, 2) = -50.0;
  Mat<2> spin = Mat<2>::Zero();
  spin(0, 1) = -1.0;
  spin(1, 0) = 1.0;  // rotation rate 1 rad/s
  const double angle = std::numbers::pi / 3.0;
  Mat3 r = Mat3::Identity();
  r(0, 0) = std::cos(angle);
  r(0, 1) = -std::sin(angle);
  r(1, 0) = std::sin(angle);
  r(1, 1) = std::cos(angle);
  const Mat3 expected = r * initial * r.transpose();
  for (bool gn : {true, false}) {
    const Mat3 s = integrate<2>(spin, angle, 4000, gn, initial, e);
    EXPECT_LT((s - expected).norm() / expected.norm(), 1e-3) << (gn ? "Green-Naghdi" : "Jaumann");
  }
}

TEST(ObjectiveRate, PolarRotationRecoversR) {
  const double angle = 0.7;
  Mat<2> r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  Mat<2> u;
  u << 1.3, 0.2, 0.2, 0.8;
  const Mat3 r2 = polar_rotation<2>(Mat<2>(r * u));
  EXPECT_NEAR((r2.topLeftCorner<2, 2>() - r).norm(), 0.0, 1e-12);
  Mat<3> r3 = Eigen::AngleAxisd(0.9, Vec<3>(1, 2, 3).normalized()).toRotationMatrix();
  Mat<3> u3;
  u3 << 1.2, 0.1, 0.0, 0.1, 0.9, 0.05, 0.0, 0.05, 1.1;
  EXPECT_NEAR((polar_rotation<3>(Mat<3>(r3 * u3)) - r3).norm(), 0.0, 1e-10);
}

TEST(ObjectiveRate, NewtonPolarRotationEqualsTheSvdsForAnyStretch) {
  // F = R U with U = Q diag(s) Q^T: stretches from a flow's 1e-6 to a spray's 1e3, and the
  // rotation the SVD finds, to rounding.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto rotation = [&] {
    return Mat3(Eigen::AngleAxisd(3.0 * unit(random),
                                  Vec<3>(unit(random), unit(random), unit(random)).normalized())
                    .toRotationMatrix());
  };
  for (double spread : {1e-6, 1e-2, 0.5, 3.0, 30.0, 1e3}) {
    for (int sample = 0; sample < 50; ++sample) {
      const Mat3 r = rotation(), q = rotation();
      Vec<3> s;
      for (int d = 0; d < 3; ++d) s[d] = std::exp(std::log1p(spread) * unit(random));
      const Mat3 f = r * q * s.asDiagonal() * q.transpose();
      Mat3 newton = Mat3::Zero();
      ASSERT_TRUE(polar_rotation_newton(f, newton)) << "spread " << spread;
      EXPECT_LT((newton - r).norm(), 1e-14 * (1.0 + spread)) << "spread " << spread;
      EXPECT_LT((newton - polar_rotation_svd(f)).norm(), 3e-14 * (1.0 + spread));
      EXPECT_LT((newton.transpose() * newton - Mat3::Identity()).norm(), 1e-14);
    }
  }
}

TEST(ObjectiveRate, PolarRotationOfAReflectionFallsBackToTheSvd) {
  // det F < 0 has no polar rotation: Newton refuses it and the SVD's nearest rotation is used.
  Mat3 f = Mat3::Identity();
  f(2, 2) = -0.5;
  Mat3 r = Mat3::Zero();
  EXPECT_FALSE(polar_rotation_newton(f, r));
  EXPECT_EQ(r, Mat3::Zero());
  const Mat3 rotation = polar_rotation<3>(Mat<3>(f));
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-14);
  EXPECT_LT((rotation - polar_rotation_svd(f)).norm(), 1e-15);
}

}  // namespace
}  // namespace mesosph::sph
