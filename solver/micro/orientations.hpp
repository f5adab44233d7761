#pragma once
// The orientation set of an RVE: Euler-angle frames (n, t, w) of the meso-structures and their
// quadrature weights (Eqs. 7, 17-19). One set is shared, read-only, by every RVE.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "solver/micro/aligned.hpp"

namespace mesosph::micro {

struct Frame {
  Eigen::Vector3d n, t, w;  // rows of P (Eq. 7): branch axis n, hexagon A plane (n, t), B (n, w)
};

// Quadrature layout on the symmetry-reduced domain (hmodel.md section 8): Gauss-Legendre in
// mu = cos(phi) on [0, 1] (hemisphere: n and -n are equivalent), uniform midpoints in
// theta in [0, 2 pi), and psi stratified-jittered in [0, pi/2) (psi + pi/2 swaps A and B).
struct OrientationLayout {
  int n_phi = 6;     // Gauss-Legendre nodes in cos(phi), >= 2
  int n_theta = 28;  // uniform nodes in theta, >= 3
  int n_psi = 6;     // jittered nodes in psi, >= 1
};

// A layout whose product count is close to `count` (50 ... 1e4), with about equal angular spacing
// in phi, theta and psi: count ~ 4 n_phi^3.
OrientationLayout layout_for_count(int count);

class OrientationSet {
 public:
  // Gauss-Legendre x uniform x jittered grid. The psi jitter is drawn per node from `seed`.
  static OrientationSet quadrature(const OrientationLayout& layout, std::uint64_t seed);
  static OrientationSet quadrature(int approximate_count, std::uint64_t seed) {
    return quadrature(layout_for_count(approximate_count), seed);
  }
  // Arbitrary frames (orthonormal, right-handed) and weights (normalised here to sum 1).
  static OrientationSet from_frames(const std::vector<Frame>& frames,
                                    const std::vector<double>& weights);

  // The same set with every frame rotated by R (n -> R n, ...).
  OrientationSet rotated(const Eigen::Matrix3d& rotation) const;

  int size() const { return count_; }
  // Padded length of every per-orientation array (a multiple of the SIMD width).
  int stride() const { return stride_; }
  const Frame& frame(int m) const { return frames_[static_cast<std::size_t>(m)]; }
  double weight(int m) const { return weight_[static_cast<std::size_t>(m)]; }
  // Index of the phi node an orientation belongs to (quadrature sets; 0 for from_frames sets),
  // and that node's angle, for the phi-profiles of Eq. 37.
  int phi_node(int m) const { return phi_node_[static_cast<std::size_t>(m)]; }
  const std::vector<double>& phi_nodes() const { return phi_angles_; }
  const OrientationLayout& layout() const { return layout_; }

  // Products of frame components, SoA, for localisation (Eq. 7) and assembly (Eq. 17):
  // for axis k in {n, t, w}: e_x^2, e_y^2, e_z^2, 2 e_x e_y, 2 e_x e_z, 2 e_y e_z.
  // Padding entries have weight 0 and zero products.
  const double* product(int axis, int component) const {
    return products_.data() + static_cast<std::size_t>((axis * 6 + component) * stride_);
  }
  const double* weights() const { return weight_.data(); }

 private:
  void build_products();

  int count_ = 0, stride_ = 0;
  OrientationLayout layout_{};
  std::vector<Frame> frames_;
  AlignedVector<double> weight_;
  AlignedVector<double> products_;
  std::vector<int> phi_node_;
  std::vector<double> phi_angles_;
};

}  // namespace mesosph::micro
