#include "solver/scenario/spreading_stages.hpp"

#include <limits>

namespace mesosph::scenario {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// [L] at [t] = x by linear interpolation; NaN outside the curve.
double at(std::span<const double> t, std::span<const double> l, double x) {
  if (t.empty() || x < t.front() || x > t.back()) return kNaN;
  std::size_t k = 1;
  while (k < t.size() && t[k] < x) ++k;
  if (k == t.size()) return l.back();
  const double span = t[k] - t[k - 1];
  const double w = span > 0.0 ? (x - t[k - 1]) / span : 1.0;
  return l[k - 1] + w * (l[k] - l[k - 1]);
}

}  // namespace

SpreadingStages spreading_stages(std::span<const double> t_norm, std::span<const double> L_norm) {
  SpreadingStages s;
  const std::array<double, 4> boundary{0.0, 1.0, 2.0, 3.0};
  std::array<double, 4> l{};
  for (std::size_t k = 0; k < boundary.size(); ++k) l[k] = at(t_norm, L_norm, boundary[k]);
  for (std::size_t k = 0; k < 3; ++k) s.L_norm_at[k] = l[k + 1];
  for (std::size_t k = 0; k < 3; ++k) s.speed[k] = l[k + 1] - l[k];  // stages of unit length
  const double end = t_norm.empty() ? 0.0 : t_norm.back();
  s.speed[3] = end > 3.0 ? (L_norm.back() - l[3]) / (end - 3.0) : kNaN;
  return s;
}

template <int Dim>
void SpreadingRecorder<Dim>::record(const ColumnMetrics& m) {
  t_norm_.push_back(m.t_norm);
  L_norm_.push_back(m.L_norm);
}

template <int Dim>
void SpreadingRecorder<Dim>::save_state(BinaryWriter& out) const {
  out.numbers(t_norm_);
  out.numbers(L_norm_);
}

template <int Dim>
void SpreadingRecorder<Dim>::restore_state(BinaryReader& in) {
  std::vector<double> t, l;
  in.numbers(t);
  in.numbers(l);
  if (t.size() != l.size())
    in.fail("spreading curve with " + std::to_string(t.size()) + " times and " +
            std::to_string(l.size()) + " lengths");
  t_norm_ = std::move(t);
  L_norm_ = std::move(l);
}

template class SpreadingRecorder<2>;
template class SpreadingRecorder<3>;

}  // namespace mesosph::scenario
