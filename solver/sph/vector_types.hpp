#pragma once
// Small fixed-size algebra shared by the SPH core. Dim = 2 is plane strain, Dim = 3 full 3D.
#include <Eigen/Dense>

namespace mesosph::sph {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;
template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;
// Stress, strain and their increments are always 3x3: plane strain keeps sigma_zz.
using Mat3 = Eigen::Matrix3d;

// Embeds a Dim x Dim tensor into the upper-left block of a 3x3 one (zeros elsewhere).
template <int Dim>
inline Mat3 embed3(const Mat<Dim>& a) {
  Mat3 out = Mat3::Zero();
  out.template topLeftCorner<Dim, Dim>() = a;
  return out;
}

}  // namespace mesosph::sph
