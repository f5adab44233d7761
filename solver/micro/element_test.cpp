#include "solver/micro/element_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "solver/micro/mixed_control.hpp"
#include "solver/micro/rve.hpp"

namespace mesosph::micro {
namespace {

void require(bool ok, const char* key, double value, const char* range) {
  if (!ok) {
    std::ostringstream message;
    message << key << " = " << value << " is out of range: allowed " << range;
    throw std::invalid_argument(message.str());
  }
}

ElementRecord make_record(const Eigen::Matrix3d& strain, const Eigen::Matrix3d& stress,
                          double active, double residual, double axial) {
  ElementRecord r;
  r.axial_strain = axial;
  r.volumetric_strain = -strain.trace();
  r.stress = stress;
  const Eigen::Matrix3d compression = -stress;
  r.p = compression.trace() / 3.0;
  const Eigen::Matrix3d deviator = compression - r.p * Eigen::Matrix3d::Identity();
  r.q = std::sqrt(1.5 * deviator.squaredNorm());
  r.q_over_p = r.p > 0.0 ? r.q / r.p : 0.0;
  r.active_fraction = active;
  r.control_residual = residual;
  return r;
}

// Why a stress-controlled step cannot be recorded, or empty. Once no meso-structure is in
// contact the RVE carries no stress, and no strain increment short of closing the opened gaps
// brings the held stress back; a residual above p0 means the control has lost the stress path
// (the steps after it jump to many times p0 as gaps close all at once). Both are the sample
// disintegrating at this confinement, not a result.
std::string control_lost(ElementTestKind kind, const MixedResult& step, double active, double p0) {
  const char* held = kind == ElementTestKind::shear ? "normal stress" : "lateral stress";
  std::ostringstream why;
  if (active <= 0.0) {
    why << "every meso-structure has opened: the RVE carries no stress and cannot hold the " << held
        << " p0 = " << p0 << " Pa";
  } else if (step.residual > p0) {
    why << "the " << held << " can no longer be held: off by " << step.residual
        << " Pa, more than p0 = " << p0 << " Pa, with " << 100.0 * active
        << " % of the meso-structures active";
  }
  return why.str();
}

}  // namespace

ElementTestKind parse_element_test(const std::string& name) {
  if (name == "isotropic") return ElementTestKind::isotropic;
  if (name == "triaxial") return ElementTestKind::triaxial;
  if (name == "biaxial") return ElementTestKind::biaxial;
  if (name == "oedometer") return ElementTestKind::oedometer;
  if (name == "shear") return ElementTestKind::shear;
  throw std::invalid_argument(
      "element test '" + name +
      "' is unknown: allowed isotropic, triaxial, biaxial, oedometer, shear");
}

const char* to_string(ElementTestKind kind) {
  switch (kind) {
    case ElementTestKind::isotropic:
      return "isotropic";
    case ElementTestKind::triaxial:
      return "triaxial";
    case ElementTestKind::biaxial:
      return "biaxial";
    case ElementTestKind::oedometer:
      return "oedometer";
    case ElementTestKind::shear:
      return "shear";
  }
  return "?";
}

double default_strain_step(double p0) {
  return 1e-4 * std::min(1.0, p0 / 1e5);
}

void validate(const ElementTestOptions& o) {
  validate(o.micro);
  require(std::isfinite(o.p0) && o.p0 > 0.0 && o.p0 <= 1e8, "element.p0", o.p0, "(0, 1e8] Pa");
  // Simple shear reaches its critical state at shear strains of order one; the axial tests
  // stop at half their length.
  const double largest_strain = o.kind == ElementTestKind::shear ? 2.0 : 0.5;
  require(std::isfinite(o.final_strain) && o.final_strain > 0.0 && o.final_strain <= largest_strain,
          "element.strain", o.final_strain,
          o.kind == ElementTestKind::shear ? "(0, 2] (shear strain)" : "(0, 0.5]");
  require(std::isfinite(o.strain_step) && o.strain_step >= 0.0 && o.strain_step <= 1e-2 &&
              o.strain_step <= o.final_strain,
          "element.strain_step", o.strain_step,
          "0 (scaled with element.p0) or (0, min(1e-2, element.strain)]");
  require(o.orientations >= 12 && o.orientations <= 200000, "element.orientations", o.orientations,
          "[12, 200000]");
  require(
      std::isfinite(o.stress_tolerance) && o.stress_tolerance > 0.0 && o.stress_tolerance <= 0.1,
      "element.stress_tolerance", o.stress_tolerance, "(0, 0.1]");
}

ElementResult run_element_test(const ElementTestOptions& options) {
  validate(options);
  ElementTestOptions o = options;
  if (o.strain_step == 0.0) o.strain_step = std::min(default_strain_step(o.p0), o.final_strain);
  const auto start = std::chrono::steady_clock::now();
  auto orientations =
      std::make_shared<const OrientationSet>(OrientationSet::quadrature(o.orientations, o.seed));
  const RveModel model(o.micro, orientations);
  ElementResult result;
  result.orientations = orientations->size();
  result.strain_step = o.strain_step;

  // Isotropic confinement: strain of the single-meso-structure compression gives K = p0 / eps_v.
  RveState state = model.isotropic_state(o.p0);
  {
    // eps_v of the confinement: measured by repeating it on the recorded path below for the
    // isotropic test; here from the lengths (l_t = 4 sin(alpha0) (1 - eps) under isotropic strain).
    const double l_t0 = 4.0 * std::sin(model.initial_opening_angle());
    const double linear = 1.0 - state.value(MesoField::l_t, 0) / l_t0;
    const double eps_v = 1.0 - std::pow(1.0 - linear, 3.0);
    result.bulk_modulus = eps_v > 0.0 ? o.p0 / eps_v : 0.0;
  }

  std::vector<ElementRecord>& rows = result.records;
  Eigen::Matrix3d strain = Eigen::Matrix3d::Zero();  // tension-positive, from the confined state
  const int steps = static_cast<int>(std::ceil(o.final_strain / o.strain_step - 1e-9));
  const double step = o.final_strain / steps;

  if (o.kind == ElementTestKind::isotropic) {
    // Virgin -> p0 -> extension until every meso-structure is open -> recompression to p0.
    state = model.virgin_state();
    const double d = o.strain_step / 3.0;  // per normal component
    const Eigen::Matrix3d compress = -d * Eigen::Matrix3d::Identity();
    rows.push_back(make_record(strain, model.stress(state), state.active_fraction, 0.0, 0.0));
    const auto advance = [&](const Eigen::Matrix3d& increment) {
      const Eigen::Matrix3d stress = model.update(state, increment);
      strain += increment;
      rows.push_back(make_record(strain, stress, state.active_fraction, 0.0, -strain(2, 2)));
      ++result.rve_updates;
    };
    int guard = 0;
    while (rows.back().p < o.p0 && ++guard < 1000000) advance(compress);
    guard = 0;
    while ((rows.back().p > 0.0 || state.active_fraction > 0.0) && ++guard < 1000000) {
      advance(-compress);
    }
    for (int i = 0; i < 5; ++i) advance(-compress);  // a little beyond opening
    guard = 0;
    while (rows.back().p < o.p0 && ++guard < 1000000) advance(compress);
  } else {
    rows.push_back(make_record(strain, model.stress(state), state.active_fraction, 0.0, 0.0));
    MixedControl control;
    control.tolerance = o.stress_tolerance * o.p0;
    std::array<double, 6> guess{};
    std::array<double, 6> target{};
    if (o.kind == ElementTestKind::triaxial) {
      control.stress_controlled = {true, true, false, false, false, false};
      target[0] = target[1] = -o.p0;
      guess = {0.3 * step, 0.3 * step, -step, 0, 0, 0};
    } else if (o.kind == ElementTestKind::biaxial) {
      // Plane strain: eps_yy stays zero (prescribed), sigma_xx is held at p0.
      control.stress_controlled = {true, false, false, false, false, false};
      target[0] = -o.p0;
      guess = {0.4 * step, 0, -step, 0, 0, 0};
    } else if (o.kind == ElementTestKind::oedometer) {
      guess = {0, 0, -step, 0, 0, 0};
    } else {  // simple shear in x-z, normal stress on z held, gamma = 2 eps_xz
      control.stress_controlled = {false, false, true, false, false, false};
      target[2] = -o.p0;
      guess = {0, 0, 0, 0, 0.5 * step, 0};
    }
    control.max_unknown_step = 10.0 * step;
    MixedController controller(control);
    for (int i = 1; i <= steps; ++i) {
      const MixedResult r = controller.step(model, state, guess, target);
      guess = r.strain_increment;  // previous increment: the guess for the next one
      strain += from_voigt(r.strain_increment);
      const double axial = o.kind == ElementTestKind::shear ? 2.0 * strain(0, 2) : -strain(2, 2);
      if (o.kind != ElementTestKind::oedometer) {
        const std::string lost = control_lost(o.kind, r, state.active_fraction, o.p0);
        if (!lost.empty()) {
          std::ostringstream where;
          where << "stopped at " << (o.kind == ElementTestKind::shear ? "shear" : "axial")
                << " strain " << 100.0 * axial << " %: " << lost;
          result.stopped = where.str();
          break;
        }
      }
      rows.push_back(make_record(strain, r.stress, state.active_fraction, r.residual, axial));
    }
    result.rve_updates = controller.evaluations();
  }

  for (const ElementRecord& r : rows) {
    result.max_control_residual = std::max(result.max_control_residual, r.control_residual);
    if (r.q_over_p > result.peak_q_over_p) {
      result.peak_q_over_p = r.q_over_p;
      result.axial_strain_at_peak = r.axial_strain;
    }
  }
  const double m = result.peak_q_over_p;
  result.phi_peak_deg = std::asin(std::min(1.0, 3.0 * m / (6.0 + m))) * 180.0 / std::numbers::pi;
  if (o.kind == ElementTestKind::biaxial) {
    for (const ElementRecord& r : rows) {
      const double s3 = -r.stress(0, 0);
      if (s3 > 0.0)
        result.peak_principal_ratio = std::max(result.peak_principal_ratio, -r.stress(2, 2) / s3);
    }
    const double k = result.peak_principal_ratio;
    result.phi_peak_deg =
        k > 0.0 ? std::asin((k - 1.0) / (k + 1.0)) * 180.0 / std::numbers::pi : 0.0;
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace mesosph::micro
