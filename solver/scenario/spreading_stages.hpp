#pragma once
// The four stages of a collapse's spreading (paper Sec. 3.3, Fig. 17): the onset, accelerating,
// for [t] < 1; a near-constant speed for 1 <= [t] < 2; a deceleration for 2 <= [t] < 3; the
// deposit at rest from [t] = 3. Measured on the run's own curve [L]([t]) at its output times:
// [L] at the stage boundaries and the mean spreading speed d[L]/d[t] over each stage.
#include <array>
#include <span>
#include <vector>

#include "solver/scenario/case_run.hpp"

namespace mesosph::scenario {

struct SpreadingStages {
  // [L] at [t] = 1, 2 and 3, interpolated linearly between outputs; NaN past the run's end.
  std::array<double, 3> L_norm_at{};
  // Mean d[L]/d[t] over [0, 1], [1, 2], [2, 3] and [3, end]; NaN where the run ends before
  // the stage does (the last one needs an end beyond [t] = 3).
  std::array<double, 4> speed{};
};

// From the curve [L]([t]) (t_norm increasing, starting at the release).
SpreadingStages spreading_stages(std::span<const double> t_norm, std::span<const double> L_norm);

// Keeps the curve of a collapse at its outputs, through checkpoints.
template <int Dim>
class SpreadingRecorder final : public RunObserver<Dim> {
 public:
  void on_output(const sph::Simulation<Dim>&, const ColumnMetrics& m) override { record(m); }
  void record(const ColumnMetrics& m);
  SpreadingStages stages() const { return spreading_stages(t_norm_, L_norm_); }
  std::string state_key() const override { return "spreading"; }
  void save_state(BinaryWriter& out) const override;
  void restore_state(BinaryReader& in) override;

 private:
  std::vector<double> t_norm_, L_norm_;
};

}  // namespace mesosph::scenario
