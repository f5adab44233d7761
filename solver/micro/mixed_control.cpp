#include "solver/micro/mixed_control.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mesosph::micro {
namespace {

constexpr int max_unknowns = 6;
using Vector = std::array<double, max_unknowns>;
using Matrix = std::array<Vector, max_unknowns>;

// Solves J x = b (k <= 6) by Gaussian elimination with partial pivoting; returns false if
// singular.
bool solve_small(Matrix jacobian, Vector b, int k, Vector& x) {
  for (int col = 0; col < k; ++col) {
    int pivot = col;
    for (int row = col + 1; row < k; ++row) {
      if (std::abs(jacobian[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)]) >
          std::abs(jacobian[static_cast<std::size_t>(pivot)][static_cast<std::size_t>(col)])) {
        pivot = row;
      }
    }
    std::swap(jacobian[static_cast<std::size_t>(col)], jacobian[static_cast<std::size_t>(pivot)]);
    std::swap(b[static_cast<std::size_t>(col)], b[static_cast<std::size_t>(pivot)]);
    const double diagonal = jacobian[static_cast<std::size_t>(col)][static_cast<std::size_t>(col)];
    if (!(std::abs(diagonal) > 0.0)) return false;
    for (int row = col + 1; row < k; ++row) {
      const double factor =
          jacobian[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)] / diagonal;
      for (int j = col; j < k; ++j) {
        jacobian[static_cast<std::size_t>(row)][static_cast<std::size_t>(j)] -=
            factor * jacobian[static_cast<std::size_t>(col)][static_cast<std::size_t>(j)];
      }
      b[static_cast<std::size_t>(row)] -= factor * b[static_cast<std::size_t>(col)];
    }
  }
  for (int row = k - 1; row >= 0; --row) {
    double sum = b[static_cast<std::size_t>(row)];
    for (int j = row + 1; j < k; ++j) {
      sum -= jacobian[static_cast<std::size_t>(row)][static_cast<std::size_t>(j)] *
             x[static_cast<std::size_t>(j)];
    }
    x[static_cast<std::size_t>(row)] =
        sum / jacobian[static_cast<std::size_t>(row)][static_cast<std::size_t>(row)];
  }
  return true;
}

double max_abs(const Vector& v, int k) {
  double largest = 0.0;
  for (int i = 0; i < k; ++i) largest = std::max(largest, std::abs(v[static_cast<std::size_t>(i)]));
  return largest;
}

}  // namespace

MixedResult mixed_step(const RveModel& model, RveState& state,
                       const std::array<double, 6>& strain_guess,
                       const std::array<double, 6>& target_stress, const MixedControl& control) {
  MixedController controller(control);
  return controller.step(model, state, strain_guess, target_stress);
}

MixedResult MixedController::step(const RveModel& model, RveState& state,
                                  const std::array<double, 6>& strain_guess,
                                  const std::array<double, 6>& target_stress) {
  const MixedControl& control = control_;
  std::vector<int> unknown;
  for (int c = 0; c < 6; ++c) {
    if (control.stress_controlled[static_cast<std::size_t>(c)]) unknown.push_back(c);
  }
  const int k = static_cast<int>(unknown.size());
  const Eigen::Matrix3d& frame = control.frame;

  const auto evaluate = [&](const std::array<double, 6>& strain, RveState& trial_state) {
    trial_state = state;
    ++evaluations_;
    const Eigen::Matrix3d global = frame * from_voigt(strain) * frame.transpose();
    const Eigen::Matrix3d stress = model.update(trial_state, global);
    return stress;
  };
  const auto residual_of = [&](const Eigen::Matrix3d& stress) {
    const std::array<double, 6> local = to_voigt(frame.transpose() * stress * frame);
    Vector r{};
    for (int i = 0; i < k; ++i) {
      const auto c = static_cast<std::size_t>(unknown[static_cast<std::size_t>(i)]);
      r[static_cast<std::size_t>(i)] = local[c] - target_stress[c];
    }
    return r;
  };

  MixedResult best;
  std::array<double, 6> strain = strain_guess;
  RveState& trial = trial_;
  Eigen::Matrix3d stress = evaluate(strain, trial);
  if (k == 0) {
    std::swap(state, trial);
    best.strain_increment = strain;
    best.stress = stress;
    best.converged = true;
    return best;
  }
  Vector r = residual_of(stress);
  RveState& best_state = best_;
  best_state = trial;
  best.strain_increment = strain;
  best.stress = stress;
  best.residual = max_abs(r, k);

  // Initial Jacobian: isotropic elastic stiffness d sigma_c / d eps_c on the unknowns. Also the
  // fallback where the secant Jacobian has become singular: an RVE whose meso-structures all
  // carry nothing (renewed ones are born touching, with no force) has a zero secant, and the
  // elastic one then compresses it back into contact.
  const ElasticModuli& moduli = model.elastic_moduli();
  const double lambda = moduli.bulk - 2.0 / 3.0 * moduli.shear;
  Matrix& jacobian = jacobian_;
  const auto elastic_jacobian = [&] {
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        const int a = unknown[static_cast<std::size_t>(i)],
                  b = unknown[static_cast<std::size_t>(j)];
        if (a < 3 && b < 3) {
          jacobian[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
              (a == b ? 2.0 * moduli.shear : 0.0) + lambda;
        } else {
          jacobian[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
              a == b ? 2.0 * moduli.shear : 0.0;
        }
      }
    }
  };
  if (!primed_) elastic_jacobian();

  primed_ = true;
  int iteration = 0;
  Vector best_residual = r;
  while (best.residual > control.tolerance && iteration < control.max_iterations) {
    ++iteration;
    if (iteration == control.max_iterations / 2) {
      // Broyden stalls where the response jumps: restart from the best trial with a
      // finite-difference Jacobian.
      strain = best.strain_increment;
      r = best_residual;
      const double h = 1e-7;
      for (int j = 0; j < k; ++j) {
        std::array<double, 6> probe = strain;
        probe[static_cast<std::size_t>(unknown[static_cast<std::size_t>(j)])] += h;
        const Vector r_probe = residual_of(evaluate(probe, trial));
        for (int i = 0; i < k; ++i) {
          jacobian[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
              (r_probe[static_cast<std::size_t>(i)] - r[static_cast<std::size_t>(i)]) / h;
        }
      }
    }
    Vector dx{};
    if (!solve_small(jacobian, r, k, dx)) {
      elastic_jacobian();
      if (!solve_small(jacobian, r, k, dx)) break;
    }
    for (int i = 0; i < k; ++i) dx[static_cast<std::size_t>(i)] = -dx[static_cast<std::size_t>(i)];
    const double largest = max_abs(dx, k);
    if (!(largest <= control.max_unknown_step)) {
      for (int i = 0; i < k; ++i)
        dx[static_cast<std::size_t>(i)] *= control.max_unknown_step / largest;
    }
    for (int i = 0; i < k; ++i) {
      strain[static_cast<std::size_t>(unknown[static_cast<std::size_t>(i)])] +=
          dx[static_cast<std::size_t>(i)];
    }
    stress = evaluate(strain, trial);
    const Vector r_new = residual_of(stress);
    // Broyden's rank-one update of the secant Jacobian: J += (dr - J dx) dx^T / |dx|^2.
    double dx2 = 0.0;
    for (int i = 0; i < k; ++i)
      dx2 += dx[static_cast<std::size_t>(i)] * dx[static_cast<std::size_t>(i)];
    if (dx2 > 0.0) {
      for (int i = 0; i < k; ++i) {
        double j_dx = 0.0;
        for (int j = 0; j < k; ++j) {
          j_dx += jacobian[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] *
                  dx[static_cast<std::size_t>(j)];
        }
        const double mismatch =
            (r_new[static_cast<std::size_t>(i)] - r[static_cast<std::size_t>(i)]) - j_dx;
        for (int j = 0; j < k; ++j) {
          jacobian[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] +=
              mismatch * dx[static_cast<std::size_t>(j)] / dx2;
        }
      }
    }
    r = r_new;
    const double size = max_abs(r, k);
    if (size < best.residual) {
      best.residual = size;
      best_residual = r;
      best.strain_increment = strain;
      best.stress = stress;
      best_state = trial;
    }
  }
  best.iterations = iteration;
  best.converged = best.residual <= control.tolerance;
  std::swap(state, best_state);
  return best;
}

}  // namespace mesosph::micro
