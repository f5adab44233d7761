#include "solver/micro/orientations.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace mesosph::micro {
namespace {

constexpr double pi = std::numbers::pi;

// Gauss-Legendre nodes and weights on [-1, 1] by Newton on the Legendre polynomial.
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.resize(static_cast<std::size_t>(n));
  weights.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / derivative;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    nodes[static_cast<std::size_t>(i)] = x;
    weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

}  // namespace

OrientationLayout layout_for_count(int count) {
  if (count < 12 || count > 200000) {
    throw std::invalid_argument("micro.orientations = " + std::to_string(count) +
                                " is out of range: allowed [12, 200000]");
  }
  OrientationLayout layout;
  layout.n_phi = std::max(2, static_cast<int>(std::lround(std::cbrt(count / 4.0))));
  layout.n_psi = layout.n_phi;
  layout.n_theta = std::max(
      3, static_cast<int>(std::lround(static_cast<double>(count) / (layout.n_phi * layout.n_psi))));
  return layout;
}

OrientationSet OrientationSet::quadrature(const OrientationLayout& layout, std::uint64_t seed) {
  if (layout.n_phi < 2 || layout.n_theta < 3 || layout.n_psi < 1) {
    throw std::invalid_argument(
        "micro.orientation_layout needs n_phi >= 2, n_theta >= 3, n_psi >= 1 (got " +
        std::to_string(layout.n_phi) + ", " + std::to_string(layout.n_theta) + ", " +
        std::to_string(layout.n_psi) + ")");
  }
  std::vector<double> mu, mu_weight;
  gauss_legendre(layout.n_phi, mu, mu_weight);
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  OrientationSet set;
  set.layout_ = layout;
  std::vector<double> weights;
  for (int i = 0; i < layout.n_phi; ++i) {
    // Map [-1, 1] -> [0, 1]: mu = cos(phi) on the upper hemisphere.
    const double cos_phi = 0.5 * (mu[static_cast<std::size_t>(i)] + 1.0);
    const double sin_phi = std::sqrt(1.0 - cos_phi * cos_phi);
    set.phi_angles_.push_back(std::acos(cos_phi));
    for (int j = 0; j < layout.n_theta; ++j) {
      const double theta = 2.0 * pi * (j + 0.5) / layout.n_theta;
      const Eigen::Vector3d n(sin_phi * std::cos(theta), sin_phi * std::sin(theta), cos_phi);
      const Eigen::Vector3d e_phi(cos_phi * std::cos(theta), cos_phi * std::sin(theta), -sin_phi);
      const Eigen::Vector3d e_theta(-std::sin(theta), std::cos(theta), 0.0);
      for (int k = 0; k < layout.n_psi; ++k) {
        const double psi = 0.5 * pi * (k + uniform(generator)) / layout.n_psi;
        Frame frame;
        frame.n = n;
        frame.t = std::cos(psi) * e_phi + std::sin(psi) * e_theta;
        frame.w = frame.n.cross(frame.t);
        set.frames_.push_back(frame);
        // The 1/2 maps the [-1, 1] Gauss weights onto [0, 1]; the sum is then 1.
        weights.push_back(0.5 * mu_weight[static_cast<std::size_t>(i)] /
                          (layout.n_theta * layout.n_psi));
        set.phi_node_.push_back(i);
      }
    }
  }
  set.count_ = static_cast<int>(set.frames_.size());
  set.stride_ = padded_length(set.count_);
  double total = 0.0;
  for (double w : weights) total += w;
  set.weight_.assign(static_cast<std::size_t>(set.stride_), 0.0);
  for (int m = 0; m < set.count_; ++m)
    set.weight_[static_cast<std::size_t>(m)] = weights[static_cast<std::size_t>(m)] / total;
  set.build_products();
  return set;
}

OrientationSet OrientationSet::from_frames(const std::vector<Frame>& frames,
                                           const std::vector<double>& weights) {
  if (frames.empty() || frames.size() != weights.size()) {
    throw std::invalid_argument("micro.orientations: need as many weights as frames, at least one");
  }
  OrientationSet set;
  set.frames_ = frames;
  set.count_ = static_cast<int>(frames.size());
  set.stride_ = padded_length(set.count_);
  set.layout_ = OrientationLayout{1, set.count_, 1};
  set.phi_node_.assign(frames.size(), 0);
  set.phi_angles_ = {0.0};
  double total = 0.0;
  for (double w : weights) {
    if (!(w >= 0.0)) throw std::invalid_argument("micro.orientations: negative weight");
    total += w;
  }
  if (!(total > 0.0)) throw std::invalid_argument("micro.orientations: weights sum to zero");
  set.weight_.assign(static_cast<std::size_t>(set.stride_), 0.0);
  for (int m = 0; m < set.count_; ++m)
    set.weight_[static_cast<std::size_t>(m)] = weights[static_cast<std::size_t>(m)] / total;
  set.build_products();
  return set;
}

OrientationSet OrientationSet::rotated(const Eigen::Matrix3d& rotation) const {
  OrientationSet set = *this;
  for (Frame& frame : set.frames_) {
    frame.n = rotation * frame.n;
    frame.t = rotation * frame.t;
    frame.w = rotation * frame.w;
  }
  set.build_products();
  return set;
}

void OrientationSet::build_products() {
  products_.assign(static_cast<std::size_t>(18 * stride_), 0.0);
  for (int m = 0; m < count_; ++m) {
    const Frame& f = frames_[static_cast<std::size_t>(m)];
    const Eigen::Vector3d* axes[3] = {&f.n, &f.t, &f.w};
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d& e = *axes[axis];
      const double values[6] = {e.x() * e.x(),       e.y() * e.y(),       e.z() * e.z(),
                                2.0 * e.x() * e.y(), 2.0 * e.x() * e.z(), 2.0 * e.y() * e.z()};
      for (int c = 0; c < 6; ++c) {
        products_[static_cast<std::size_t>((axis * 6 + c) * stride_ + m)] = values[c];
      }
    }
  }
}

}  // namespace mesosph::micro
