#pragma once
// series.csv: one row per output time, snake_case header (units in docs/running.md).
#include <chrono>
#include <filesystem>
#include <string>

#include "solver/scenario/case_run.hpp"

namespace mesosph::scenario {

template <int Dim>
class SeriesWriter final : public RunObserver<Dim> {
 public:
  // The rows are published (the file rewritten whole, atomically) at an output once
  // `publish_every_s` of wall time have passed since the last publication, at each checkpoint
  // and at the end: a long run's series.csv can be read while it goes, at a cost that does not
  // grow with the number of outputs per second.
  SeriesWriter(std::filesystem::path file, CaseKind kind, double publish_every_s = 10.0);
  void on_output(const sph::Simulation<Dim>& sim, const ColumnMetrics& m) override;
  // Publishes the rows written so far under the final name.
  void finish();
  // The rows so far are the state; restoring rewrites the file with the checkpoint's rows.
  std::string state_key() const override { return "series"; }
  void save_state(BinaryWriter& out) const override;
  void restore_state(BinaryReader& in) override;
  void publish() override { finish(); }
  const std::string& text() const { return text_; }

 private:
  std::filesystem::path file_;
  CaseKind kind_;
  double publish_every_s_;
  std::chrono::steady_clock::time_point last_publish_;
  std::string text_;
};

}  // namespace mesosph::scenario
