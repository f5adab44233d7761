// hmodel.md section 11, self-check 3 (psi -> psi + pi/2 and n -> -n leave the response unchanged)
// and objectivity: a rigidly rotated loading path rotates the stress and changes nothing else.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <vector>

#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

constexpr double p0 = 1e5;

// A general strain path (tension-positive increments): compression with shear, then extension.
std::vector<Eigen::Matrix3d> loading_path() {
  std::vector<Eigen::Matrix3d> path;
  Eigen::Matrix3d a, b;
  a << 2e-5, 1.5e-5, -0.5e-5, 1.5e-5, 1e-5, 0.8e-5, -0.5e-5, 0.8e-5, -6e-5;
  b << -3e-5, -0.4e-5, 1e-5, -0.4e-5, 2.5e-5, -1.2e-5, 1e-5, -1.2e-5, 1e-5;
  for (int i = 0; i < 60; ++i) path.push_back(a);
  for (int i = 0; i < 40; ++i) path.push_back(b);
  return path;
}

std::vector<Eigen::Matrix3d> stress_history(const OrientationSet& set) {
  const RveModel model(MicroParameters{}, std::make_shared<const OrientationSet>(set));
  RveState state = model.isotropic_state(p0);
  std::vector<Eigen::Matrix3d> history;
  for (const Eigen::Matrix3d& step : loading_path()) history.push_back(model.update(state, step));
  return history;
}

std::vector<Frame> frames_of(const OrientationSet& set) {
  std::vector<Frame> frames;
  for (int m = 0; m < set.size(); ++m) frames.push_back(set.frame(m));
  return frames;
}
std::vector<double> weights_of(const OrientationSet& set) {
  return {set.weights(), set.weights() + set.size()};
}

double largest_difference(const std::vector<Eigen::Matrix3d>& a,
                          const std::vector<Eigen::Matrix3d>& b) {
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, (a[i] - b[i]).norm());
  return largest;
}

TEST(Symmetry, PsiPlusHalfPiAndFlippedNormalLeaveTheHistoryUnchanged) {
  const OrientationSet base = OrientationSet::quadrature(300, 5);
  std::vector<Frame> quarter_turn = frames_of(base), flipped = frames_of(base);
  for (Frame& f : quarter_turn) {  // psi + pi/2: t -> w, w -> -t (A and B swap roles)
    const Eigen::Vector3d t = f.t;
    f.t = f.w;
    f.w = -t;
  }
  for (Frame& f : flipped) {  // n -> -n, keeping a right-handed frame
    f.n = -f.n;
    f.w = -f.w;
  }
  const auto reference = stress_history(base);
  const auto swapped = stress_history(OrientationSet::from_frames(quarter_turn, weights_of(base)));
  const auto mirrored = stress_history(OrientationSet::from_frames(flipped, weights_of(base)));
  const double scale = reference.front().norm();
  // The path must have made meso-structures slide and open, or the check would be weak.
  EXPECT_GT(largest_difference(reference,
                               std::vector<Eigen::Matrix3d>(reference.size(), reference.front())),
            0.3 * scale);
  EXPECT_LT(largest_difference(reference, swapped), 1e-12 * scale);
  EXPECT_LT(largest_difference(reference, mirrored), 1e-12 * scale);
}

TEST(Objectivity, RotatingOrientationsAndPathRotatesTheStress) {
  const OrientationSet base = OrientationSet::quadrature(300, 9);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  const RveModel model(MicroParameters{}, std::make_shared<const OrientationSet>(base));
  const RveModel rotated_model(MicroParameters{},
                               std::make_shared<const OrientationSet>(base.rotated(rotation)));
  RveState a = model.isotropic_state(p0), b = rotated_model.isotropic_state(p0);
  double largest = 0.0, scale = 0.0;
  for (const Eigen::Matrix3d& step : loading_path()) {
    const Eigen::Matrix3d sa = model.update(a, step);
    const Eigen::Matrix3d sb = rotated_model.update(b, rotation * step * rotation.transpose());
    largest = std::max(largest, (sb - rotation * sa * rotation.transpose()).norm());
    scale = std::max(scale, sa.norm());
  }
  EXPECT_LT(largest, 1e-10 * scale);
  // The meso-scale state is the same meso-structure by meso-structure.
  double state_difference = 0.0;
  for (std::size_t i = 0; i < a.fields.size(); ++i) {
    state_difference = std::max(
        state_difference, std::abs(a.fields[i] - b.fields[i]) / (std::abs(a.fields[i]) + 1e-3));
  }
  EXPECT_LT(state_difference, 1e-8);
  EXPECT_DOUBLE_EQ(a.active_fraction, b.active_fraction);
}

TEST(Objectivity, CoRotatedUpdateRotatesTheStressAndKeepsTheMaterialState) {
  const RveModel model(MicroParameters{},
                       std::make_shared<const OrientationSet>(OrientationSet::quadrature(200, 2)));
  RveState fixed = model.isotropic_state(p0), spun = fixed;
  const std::vector<Eigen::Matrix3d> path = loading_path();
  for (std::size_t i = 0; i < path.size(); ++i) {
    // A material rotation that grows along the path (a rigid spin of the particle).
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.02 * static_cast<double>(i),
                                                       Eigen::Vector3d(0.3, 0.4, 0.85).normalized())
                                         .toRotationMatrix();
    const Eigen::Matrix3d material = model.update(fixed, path[i]);
    const Eigen::Matrix3d global =
        model.update_rotated(spun, rotation * path[i] * rotation.transpose(), rotation);
    EXPECT_LT((global - rotation * material * rotation.transpose()).norm(), 1e-9 * material.norm());
  }
  double state_difference = 0.0;
  for (std::size_t i = 0; i < fixed.fields.size(); ++i) {
    state_difference = std::max(state_difference, std::abs(fixed.fields[i] - spun.fields[i]));
  }
  EXPECT_LT(state_difference, 1e-12);
}

}  // namespace
}  // namespace mesosph::micro
