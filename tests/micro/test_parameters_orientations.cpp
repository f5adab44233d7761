// Parameter validation and the orientation quadrature (hmodel.md section 8).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "solver/micro/orientations.hpp"
#include "solver/micro/parameters.hpp"

namespace mesosph::micro {
namespace {

std::string validation_message(const MicroParameters& p) {
  try {
    validate(p);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return {};
}

TEST(MicroParameters, Table1DefaultsAreValid) {
  const MicroParameters p;
  EXPECT_EQ(p.kn_over_r, 1.9e9);
  EXPECT_EQ(p.kt_over_kn, 0.6);
  EXPECT_EQ(p.e0, 0.53);
  EXPECT_EQ(p.phi_g_deg, 25.0);
  EXPECT_EQ(p.water_content, 0.0);
  EXPECT_NO_THROW(validate(p));
}

TEST(MicroParameters, ErrorsNameTheKeyTheValueAndTheRange) {
  MicroParameters p;
  p.kn_over_r = -3.0;
  std::string message = validation_message(p);
  EXPECT_NE(message.find("micro.kn_over_r"), std::string::npos) << message;
  EXPECT_NE(message.find("-3"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed"), std::string::npos) << message;
  p = MicroParameters{};
  p.e0 = 1.2;  // beyond the 1.089 maximum of Eq. 21
  message = validation_message(p);
  EXPECT_NE(message.find("micro.e0 = 1.2"), std::string::npos) << message;
  p = MicroParameters{};
  p.water_content = -0.1;
  EXPECT_NE(validation_message(p).find("micro.water_content"), std::string::npos);
  p = MicroParameters{};
  p.phi_g_deg = 95.0;
  EXPECT_NE(validation_message(p).find("micro.phi_g_deg"), std::string::npos);
}

TEST(OrientationSet, CountsWeightsAndFramesForAnySize) {
  for (int target : {50, 200, 1000, 3000, 10000}) {
    const OrientationSet set = OrientationSet::quadrature(target, 3);
    EXPECT_NEAR(set.size(), target, 0.1 * target) << target;
    EXPECT_EQ(set.stride() % 8, 0);
    double total = 0.0;
    Eigen::Matrix3d fabric = Eigen::Matrix3d::Zero();
    for (int m = 0; m < set.size(); ++m) {
      const Frame& f = set.frame(m);
      total += set.weight(m);
      EXPECT_GE(f.n.z(), 0.0);  // hemisphere
      EXPECT_NEAR(f.n.norm(), 1.0, 1e-14);
      EXPECT_NEAR(f.t.norm(), 1.0, 1e-14);
      EXPECT_NEAR(f.n.dot(f.t), 0.0, 1e-14);
      EXPECT_NEAR((f.n.cross(f.t) - f.w).norm(), 0.0, 1e-14);
      fabric += set.weight(m) * f.n * f.n.transpose();
    }
    for (int m = set.size(); m < set.stride(); ++m) EXPECT_EQ(set.weights()[m], 0.0);
    EXPECT_NEAR(total, 1.0, 1e-13);
    // Gauss-Legendre x uniform theta integrates n (x) n exactly: I / 3.
    EXPECT_LT((fabric - Eigen::Matrix3d::Identity() / 3.0).norm(), 1e-12)
        << target;  // round-off of 1e4 terms
  }
}

TEST(OrientationSet, PsiJitterIsStratifiedAndSeeded) {
  const OrientationSet a = OrientationSet::quadrature(500, 42);
  const OrientationSet b = OrientationSet::quadrature(500, 42);
  const OrientationSet c = OrientationSet::quadrature(500, 43);
  double difference = 0.0;
  const int n_psi = a.layout().n_psi;
  for (int m = 0; m < a.size(); ++m) {
    EXPECT_EQ(a.frame(m).t, b.frame(m).t);
    difference += (a.frame(m).t - c.frame(m).t).norm();
    // psi from t = cos(psi) e_phi + sin(psi) e_theta, inside its stratum of [0, pi/2).
    const Eigen::Vector3d& n = a.frame(m).n;
    const double phi = std::acos(n.z()), theta = std::atan2(n.y(), n.x());
    const Eigen::Vector3d e_theta(-std::sin(theta), std::cos(theta), 0.0);
    const Eigen::Vector3d e_phi(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta),
                                -std::sin(phi));
    const double psi = std::atan2(a.frame(m).t.dot(e_theta), a.frame(m).t.dot(e_phi));
    const int stratum = m % n_psi;
    EXPECT_GE(psi, 0.5 * std::numbers::pi * stratum / n_psi - 1e-12);
    EXPECT_LT(psi, 0.5 * std::numbers::pi * (stratum + 1) / n_psi + 1e-12);
  }
  EXPECT_GT(difference, 0.1);
}

TEST(OrientationSet, RejectsCountsOutsideTheSupportedRange) {
  EXPECT_THROW(OrientationSet::quadrature(5, 1), std::invalid_argument);
  EXPECT_THROW(OrientationSet::quadrature(OrientationLayout{1, 10, 1}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace mesosph::micro
