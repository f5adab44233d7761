#pragma once
// Runs a shipped validation case through the library (no output files) and returns the series.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "solver/scenario/case_run.hpp"

namespace mesosph::validation {

template <int Dim>
struct Recorder final : scenario::RunObserver<Dim> {
  std::vector<scenario::ColumnMetrics> rows;
  void on_output(const sph::Simulation<Dim>&, const scenario::ColumnMetrics& m) override {
    rows.push_back(m);
  }
};

template <int Dim>
struct Outcome {
  scenario::RunResult result;
  std::vector<scenario::ColumnMetrics> rows;
  sph::ParticleSet<Dim> particles;
};

template <int Dim>
Outcome<Dim> run_case_file(const std::string& name,
                           const std::vector<std::string>& overrides = {}) {
  const auto config =
      scenario::read_case_file(std::filesystem::path(MESOSPH_CASES_DIR) / name, overrides);
  auto built = scenario::build_scene<Dim>(config);
  sph::Simulation<Dim> sim(built.scene);
  Recorder<Dim> recorder;
  Outcome<Dim> out;
  out.result = scenario::run_case<Dim>(config, sim, built, {&recorder});
  out.rows = recorder.rows;
  out.particles = sim.scene().particles;
  return out;
}

// Reference tables: a CSV with '#' comment lines and a header row.
inline std::vector<std::vector<double>> read_reference_csv(const std::string& name) {
  std::ifstream in(std::filesystem::path(MESOSPH_REFERENCE_DIR) / name);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// Linear interpolation of y(x) in a series sorted by x.
inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  for (std::size_t k = 1; k < x.size(); ++k)
    if (x[k] >= at) {
      const double w = (at - x[k - 1]) / (x[k] - x[k - 1]);
      return (1 - w) * y[k - 1] + w * y[k];
    }
  return y.back();
}

}  // namespace mesosph::validation
