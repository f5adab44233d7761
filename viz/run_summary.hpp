#pragma once
// DIR/summary.json, written by `mesosph run` once a run has ended: the parts the figures use.
#include <filesystem>
#include <string>

namespace mesosph::viz {

struct RunSummary {
  std::string case_name;
  double run_out_norm = 0.0;        // [L] = (Lf - Li) / Li at the farthest particle
  double deposit_front_norm = 0.0;  // [L] at the deposit's front: 99 % of the mass behind it
  double height_norm = 0.0;         // [H] = Hf / Li
};

// Throws InputError naming the file (and key) when it is missing, malformed or lacks a key.
RunSummary read_run_summary(const std::filesystem::path& file);

}  // namespace mesosph::viz
