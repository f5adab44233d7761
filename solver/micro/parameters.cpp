#include "solver/micro/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mesosph::micro {
namespace {

void require_range(const char* key, double value, double low, double high, bool low_open,
                   bool high_open) {
  const bool ok = std::isfinite(value) && (low_open ? value > low : value >= low) &&
                  (high_open ? value < high : value <= high);
  if (!ok) {
    std::ostringstream message;
    message << key << " = " << value << " is out of range: allowed " << (low_open ? "(" : "[")
            << low << ", " << high << (high_open ? ")" : "]");
    throw std::invalid_argument(message.str());
  }
}

constexpr double pi = std::numbers::pi;

// Angle of the maximum of e0(alpha); found once by golden-section search.
double alpha_of_max_void_ratio() {
  double low = 60.0 * pi / 180.0, high = 85.0 * pi / 180.0;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 200; ++i) {
    const double a = high - golden * (high - low), b = low + golden * (high - low);
    if (void_ratio_of_opening_angle(a) < void_ratio_of_opening_angle(b)) {
      low = a;
    } else {
      high = b;
    }
  }
  return 0.5 * (low + high);
}

}  // namespace

double void_ratio_of_opening_angle(double alpha) {
  // Eq. 21: e0 = (2/pi) sin^2(alpha) (3 + 2 cos(alpha)) - 1 (polyhedron volume over 2 grains).
  const double s = std::sin(alpha);
  return 2.0 / pi * s * s * (3.0 + 2.0 * std::cos(alpha)) - 1.0;
}

double max_void_ratio() {
  return void_ratio_of_opening_angle(alpha_of_max_void_ratio());
}

double initial_opening_angle(double e0) {
  const double alpha_max = alpha_of_max_void_ratio();
  double low = 30.0 * pi / 180.0, high = alpha_max;
  if (!(e0 > void_ratio_of_opening_angle(low) && e0 < void_ratio_of_opening_angle(high))) {
    std::ostringstream message;
    message << "micro.e0 = " << e0 << " is out of range: allowed ("
            << void_ratio_of_opening_angle(low) << ", " << void_ratio_of_opening_angle(high) << ")";
    throw std::invalid_argument(message.str());
  }
  for (int i = 0; i < 200; ++i) {  // bisection on the monotonic branch
    const double mid = 0.5 * (low + high);
    (void_ratio_of_opening_angle(mid) < e0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double opening_angle_of_void_ratio(double e) {
  constexpr int nodes = 4096;
  struct Table {
    double e_max = 0.0, step = 0.0;
    std::vector<double> alpha;
    Table() : e_max(max_void_ratio()), step(e_max / (nodes - 1)), alpha(nodes) {
      alpha[0] = initial_opening_angle(1e-12);
      for (int i = 1; i < nodes - 1; ++i)
        alpha[static_cast<std::size_t>(i)] = initial_opening_angle(i * step);
      alpha[nodes - 1] = alpha_of_max_void_ratio();
    }
  };
  static const Table table;
  const double at = std::clamp(e / table.step, 0.0, nodes - 1.000001);
  const auto i = static_cast<std::size_t>(at);
  const double f = at - static_cast<double>(i);
  double alpha = (1.0 - f) * table.alpha[i] + f * table.alpha[i + 1];
  // Newton on Eq. 21; its slope vanishes only at the maximum, where the table is exact.
  const double s = std::sin(alpha), c = std::cos(alpha);
  const double slope = 2.0 / pi * (2.0 * s * c * (3.0 + 2.0 * c) - 2.0 * s * s * s);
  if (slope > 1e-6) alpha -= (void_ratio_of_opening_angle(alpha) - e) / slope;
  return alpha;
}

void validate(const MicroParameters& p) {
  require_range("micro.kn_over_r", p.kn_over_r, 0.0, 1e13, true, false);
  require_range("micro.kt_over_kn", p.kt_over_kn, 0.0, 10.0, false, false);
  // e0 range: alpha0 between 30 deg (lateral grains touch) and the maximum of Eq. 21.
  require_range("micro.e0", p.e0, std::max(0.0, void_ratio_of_opening_angle(30.0 * pi / 180.0)),
                max_void_ratio(), true, true);
  require_range("micro.phi_g_deg", p.phi_g_deg, 0.0, 89.0, false, false);
  require_range("micro.grain_radius_m", p.grain_radius_m, 0.0, 1.0, true, false);
  require_range("micro.water_content", p.water_content, 0.0, 0.5, false, false);
  require_range("micro.max_strain_increment", p.max_strain_increment, 0.0, 1e-2, true, false);
}

const char* to_string(LateralClosure closure) {
  return closure == LateralClosure::with_g2 ? "with_g2" : "without_g2";
}
const char* to_string(FailureLabel label) {
  return label == FailureLabel::per_mesostructure ? "per_mesostructure" : "per_hexagon";
}
const char* to_string(MesoVolume volume) {
  return volume == MesoVolume::polyhedron ? "polyhedron" : "box";
}
const char* to_string(Reactivation reactivation) {
  switch (reactivation) {
    case Reactivation::renew_at_void_ratio:
      return "renew_at_void_ratio";
    case Reactivation::paper:
      return "paper";
    case Reactivation::recreate_from_lengths:
      return "recreate_from_lengths";
  }
  return "unknown";
}
const char* to_string(CapillaryBridges bridges) {
  return bridges == CapillaryBridges::until_rupture ? "until_rupture" : "contributing_only";
}
const char* to_string(CapillaryFit fit) {
  return fit == CapillaryFit::clamp_at_minimum ? "clamp_at_minimum" : "raw_polynomial";
}

}  // namespace mesosph::micro
