#include "app/accuracy_runs.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>

#include "solver/material/rve_material.hpp"
#include "solver/scenario/case_run.hpp"
#include "solver/scenario/scene_builder.hpp"
#include "solver/sph/simulation.hpp"

namespace mesosph::app::accuracy {
namespace {

// Wall and process CPU time since construction.
class Stopwatch {
 public:
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
  }
  double cpu() const { return static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC; }

 private:
  std::chrono::steady_clock::time_point wall_ = std::chrono::steady_clock::now();
  std::clock_t cpu_ = std::clock();
};

// The front [L] at every output time.
template <int Dim>
class FrontRecorder final : public scenario::RunObserver<Dim> {
 public:
  explicit FrontRecorder(scenario::SampledCurve& curve) : curve_(curve) {}
  void on_output(const sph::Simulation<Dim>&, const scenario::ColumnMetrics& m) override {
    curve_.x.push_back(m.t_norm);
    curve_.y.push_back(m.L_norm);
  }

 private:
  scenario::SampledCurve& curve_;
};

void run_element(const micro::ElementTestOptions& options, Outcome& out) {
  const micro::ElementResult r = micro::run_element_test(options);
  out.steps = r.records.empty() ? 0 : r.records.size() - 1;
  out.rve_updates = static_cast<std::uint64_t>(r.rve_updates);
  out.mesostructures = r.orientations;
  out.particles = 1;
  out.peak_q_over_p = r.peak_q_over_p;
  for (const micro::ElementRecord& row : r.records) {
    out.curve.x.push_back(row.axial_strain);
    out.curve.y.push_back(row.q_over_p);
  }
  if (!std::isfinite(r.peak_q_over_p)) out.status = "failed: q/p is not finite";
  if (!r.stopped.empty()) out.status = r.stopped;
}

template <int Dim>
void run_collapse(const scenario::CaseConfig& config, Outcome& out) {
  auto built = scenario::build_scene<Dim>(config);
  sph::Simulation<Dim> sim(std::move(built.scene));
  FrontRecorder<Dim> front(out.curve);
  const scenario::RunResult r = scenario::run_case<Dim>(config, sim, built, {&front});
  out.status = r.status;
  out.steps = r.steps;
  out.particles = r.particles;
  out.L_norm = r.final_metrics.L_norm;
  out.H_norm = r.final_metrics.H_norm;
  if (const auto* rve = dynamic_cast<const material::RveMaterial*>(sim.scene().material.get())) {
    out.mesostructures = rve->model().orientations().size();
    out.rve_updates = rve->updates();
  }
  if (out.completed() && !(std::isfinite(out.L_norm) && std::isfinite(out.H_norm)))
    out.status = "failed: [L] or [H] is not finite";
}

}  // namespace

Outcome run_configuration(const Configuration& c) {
  Outcome out;
  const Stopwatch clock;
  try {
    if (c.test == Test::element) {
      run_element(c.element, out);
    } else if (c.collapse.dimension == 2) {
      run_collapse<2>(c.collapse, out);
    } else {
      run_collapse<3>(c.collapse, out);
    }
  } catch (const std::exception& error) {
    out.status = std::string("failed: ") + error.what();
  }
  out.wall_time_s = clock.wall();
  out.cpu_time_s = clock.cpu();
  return out;
}

}  // namespace mesosph::app::accuracy
