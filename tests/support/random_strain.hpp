#pragma once
// A random direction of strain: a symmetric 3 x 3 tensor of unit Frobenius norm, its components
// normal draws, for the bounds of the 3D-H waits that hold for any direction.
#include <Eigen/Core>
#include <random>

namespace mesosph::testing {

inline Eigen::Matrix3d random_direction(std::mt19937& random) {
  std::normal_distribution<double> normal;
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e(i, j) = normal(random);
  e = 0.5 * (e + e.transpose());
  return e / e.norm();
}

}  // namespace mesosph::testing
