#pragma once
// Objective stress rates. Green-Naghdi (Eq. 36): the stress is updated in the frame that rotates
// with R from the polar decomposition F = R U. Jaumann: the frame rotates with the spin W, through
// the Hughes-Winget increment Q = (I - W dt/2)^-1 (I + W dt/2), exactly orthogonal.
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

#include "solver/sph/sph_parameters.hpp"
#include "solver/sph/vector_types.hpp"

namespace mesosph::sph {

// R of F = R U in 3D by the SVD, F = W S V^T -> R = W V^T (a reflection turned into a rotation).
inline Mat3 polar_rotation_svd(const Mat3& f) {
  Eigen::JacobiSVD<Mat3> svd(f, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 u = svd.matrixU();
  const Mat3 v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0.0) u.col(2) = -u.col(2);
  return u * v.transpose();
}

// R of F = R U in 3D for det F > 0 by Newton's iteration X <- (g X + X^-T / g) / 2 from X = F
// (Higham 1986), with the Frobenius scaling g = sqrt(|X^-1| / |X|) while X is far from
// orthogonal. It converges quadratically for any conditioning of U, and it is 2.5-8x cheaper
// than the Jacobi SVD (86-273 against 632-730 ns on this machine for stretches from 1e-6 to 1e3;
// the SVD took 28 % of a 3D RVE collapse's step loop).
// X^-T is the cofactor matrix over det X (columns b x c, c x a, a x b of X = [a b c]).
// Returns false, leaving r alone, where det F <= 0 or the iteration does not settle.
inline bool polar_rotation_newton(const Mat3& f, Mat3& r) {
  Mat3 x = f;
  bool scale = true;
  for (int iteration = 0; iteration < 40; ++iteration) {
    Mat3 cofactor;
    cofactor.col(0) = x.col(1).cross(x.col(2));
    cofactor.col(1) = x.col(2).cross(x.col(0));
    cofactor.col(2) = x.col(0).cross(x.col(1));
    const double det = x.col(0).dot(cofactor.col(0));
    if (!(det > 0.0)) return false;
    const double g = scale ? std::sqrt(cofactor.norm() / (det * x.norm())) : 1.0;
    const Mat3 next = 0.5 * (g * x + cofactor / (g * det));
    const double change = (next - x).norm();
    x = next;
    // Quadratic convergence: the error after this step is of the order of change^2, at
    // rounding once the change is below 1e-9 (|R| = sqrt 3).
    if (change < 1e-9) {
      r = x;
      return true;
    }
    scale = change > 1e-2;  // unscaled near the end, where the scaling would slow the rate
  }
  return false;
}

// R of F = R U, embedded in 3x3.
template <int Dim>
inline Mat3 polar_rotation(const Mat<Dim>& f) {
  Mat3 r = Mat3::Identity();
  if constexpr (Dim == 2) {
    // In 2D the rotation angle of the polar decomposition has a closed form.
    const double angle = std::atan2(f(1, 0) - f(0, 1), f(0, 0) + f(1, 1));
    const double c = std::cos(angle), s = std::sin(angle);
    r(0, 0) = c;
    r(0, 1) = -s;
    r(1, 0) = s;
    r(1, 1) = c;
  } else {
    if (!polar_rotation_newton(f, r)) r = polar_rotation_svd(f);
  }
  return r;
}

// The rotation half-way from a to b on the shortest path, a exp(log(a^T b) / 2): the relative
// rotation a^T b as a unit quaternion (cos t/2, sin t/2 n) with cos t/2 >= 0, plus the identity,
// points along (cos t/4, sin t/4 n).
inline Mat3 half_way_rotation(const Mat3& a, const Mat3& b) {
  Eigen::Quaterniond q{Mat3(a.transpose() * b)};
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  q.w() += 1.0;
  q.normalize();
  return a * q.toRotationMatrix();
}

inline Mat3 jaumann_increment(const Mat3& spin, double dt) {
  const Mat3 identity = Mat3::Identity();
  return (identity - 0.5 * dt * spin).inverse() * (identity + 0.5 * dt * spin);
}

}  // namespace mesosph::sph

namespace mesosph::sph {

// One step of an objective stress update, split around the constitutive call:
//   frame_stress + strain_increment -> material -> new frame stress -> rotate_back.
// The material lives in a frame that rotates with the particle: R of the polar decomposition
// (Green-Naghdi) or the integrated spin (Jaumann). A material with internal state (an RVE whose
// meso-structures have orientations) therefore never sees its frame change under it.
struct ObjectiveStep {
  Mat3 frame_stress;      // stress seen by the material before the step
  Mat3 strain_increment;  // D dt in the material's frame
  Mat3 rotate_back;       // new spatial stress = rotate_back * frame stress * rotate_back^T
};

// Advances F by dF = L F dt and returns the quantities above for the chosen rate. Under Jaumann a
// material without internal orientations is updated in the current frame (the stress rotated by
// the Hughes-Winget increment q first); one with them (`track_frame`) lives in the integrated spin
// frame Q <- q Q. `material_frame` carries the frame from step to step: Q under Jaumann, R of F
// under Green-Naghdi (so that each step decomposes only the mid-step and the new F).
template <int Dim>
inline ObjectiveStep begin_objective_step(const Mat3& stress, Mat<Dim>& deformation_gradient,
                                          Mat3& material_frame, const Mat<Dim>& velocity_gradient,
                                          double dt, bool green_naghdi, bool track_frame = false,
                                          MidStepRotation mid = MidStepRotation::polar_of_mid_f) {
  const Mat<Dim>& l = velocity_gradient;
  const Mat3 rate = embed3<Dim>(Mat<Dim>(0.5 * (l + l.transpose())));
  const Mat<Dim> f_old = deformation_gradient;
  const Mat<Dim> f_new = (Mat<Dim>::Identity() + dt * l) * f_old;
  deformation_gradient = f_new;
  ObjectiveStep s;
  if (!green_naghdi && !track_frame) {
    const Mat3 spin = embed3<Dim>(Mat<Dim>(0.5 * (l - l.transpose())));
    const Mat3 q = jaumann_increment(spin, dt);
    s.frame_stress = q * stress * q.transpose();
    s.strain_increment = dt * rate;
    s.rotate_back = Mat3::Identity();
    return s;
  }
  Mat3 r_old, r_mid, r_new;
  if (green_naghdi) {
    // Eq. 36: the frame of R (F = R U); the strain increment is pulled back with the mid-step R.
    // R of the old F is the last step's new R.
    r_old = material_frame;
    r_new = polar_rotation<Dim>(f_new);
    r_mid = mid == MidStepRotation::half_way ? half_way_rotation(r_old, r_new)
                                             : polar_rotation<Dim>(Mat<Dim>(0.5 * (f_old + f_new)));
    material_frame = r_new;
  } else {
    // Jaumann in a tracked frame: the frame rotates with the spin W.
    const Mat3 spin = embed3<Dim>(Mat<Dim>(0.5 * (l - l.transpose())));
    r_old = material_frame;
    r_mid = jaumann_increment(spin, 0.5 * dt) * r_old;
    r_new = jaumann_increment(spin, dt) * r_old;
    material_frame = r_new;
  }
  s.frame_stress = r_old.transpose() * stress * r_old;
  s.strain_increment = dt * (r_mid.transpose() * rate * r_mid);
  s.rotate_back = r_new;
  return s;
}

}  // namespace mesosph::sph
