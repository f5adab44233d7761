#include "solver/scenario/stability_suite.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "solver/micro/capillary.hpp"
#include "solver/micro/parameters.hpp"
#include "solver/scenario/case_run.hpp"

namespace mesosph::scenario {
namespace {

// End time (s) of a column of height hi at the normalised time [t] = t / sqrt(Hi / g).
std::string end_at(double t_norm, double hi) {
  char s[64];
  std::snprintf(s, sizeof s, "case.end_time=%.6g", t_norm * std::sqrt(hi / 9.81));
  return s;
}

std::string text(double value) {
  char s[64];
  std::snprintf(s, sizeof s, "%.6g", value);
  return s;
}

std::string number(const std::string& key, double value) {
  return key + "=" + text(value);
}

struct Collector final : RunObserver<2> {
  StabilityOutcome* out;
  double energy_scale = 1.0;
  std::vector<double> t_norm, front;
  void on_output(const sph::Simulation<2>&, const ColumnMetrics& m) override {
    const double values[] = {m.t,           m.front_x,        m.height,          m.L_norm,
                             m.H_norm,      m.kinetic_energy, m.active_fraction, m.dt,
                             m.closest_pair};
    for (double v : values) out->finite_outputs = out->finite_outputs && std::isfinite(v);
    out->max_kinetic = std::max(out->max_kinetic, m.kinetic_energy / energy_scale);
    out->final_kinetic = m.kinetic_energy / energy_scale;
    t_norm.push_back(m.t_norm);
    front.push_back(m.front_x);
  }
};

}  // namespace

double coalescence_water_content(double e0) {
  const double alpha = micro::initial_opening_angle(e0);
  auto overflows = [&](double wc) {
    const auto split = micro::split_capillary_water(micro::mesostructure_water_volume_star(wc),
                                                    alpha, micro::CapillaryFit::clamp_at_minimum);
    return split.inclined_limited && split.vertical_limited;
  };
  double lo = 0.0, hi = 0.5;  // the range of micro.water_content
  if (!overflows(hi)) return hi;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (overflows(mid) ? hi : lo) = mid;
  }
  return hi;
}

std::vector<StabilityScene> stability_scenes(bool quick, int orientations) {
  const std::filesystem::path column = "collapse/cell500-plane-strain.toml";
  const double hi = 0.1;  // that column's height
  const std::vector<std::string> base = {"micro.orientations=" + std::to_string(orientations),
                                         "output.particles=false"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> o = base;
    o.insert(o.end(), extra.begin(), extra.end());
    return o;
  };
  const double run = quick ? 2.0 : 6.2;  // [t] of the ordinary scenes
  const double wc = coalescence_water_content(micro::MicroParameters{}.e0);
  std::vector<StabilityScene> s;
  // The CFL sweep; the shipped 0.3 is the reference the other scenes compare to, and half of it
  // the reference without the time step's own error.
  for (double cfl : quick ? std::vector<double>{0.3, 0.15, 3.0}
                          : std::vector<double>{0.3, 0.15, 0.5, 0.7, 1.0, 1.4, 2.0, 3.0})
    s.push_back({"cfl-" + text(cfl), "time step: CFL number " + text(cfl), column,
                 with({number("sph.cfl", cfl), end_at(run, hi)}), cfl});
  s.push_back({"jitter-0.2", "irregular start: lattice offsets up to 0.2 dx", column,
               with({"geometry.lattice_jitter=0.2", end_at(run, hi)})});
  // Pairs of the irregular lattice start as close as 0.65 dx, where the shipped CFL number is
  // not yet converged: its effect on the run-out is measured at half of it.
  s.push_back({"jitter-0.2-cfl-0.15",
               "irregular start at CFL number 0.15: lattice offsets up to 0.2 dx", column,
               with({"geometry.lattice_jitter=0.2", number("sph.cfl", 0.15), end_at(run, hi)})});
  s.push_back({"gate-removed", "instant release: the gate removed at t = 0", column,
               with({"geometry.gate=\"remove\"", end_at(run, hi)})});
  s.push_back({"frictionless-floor", "no floor friction (mu = 0): the longest run-out", column,
               with({"floor.friction=0", end_at(run, hi)})});
  s.push_back({"wet-coalescence", "water content at the coalescence limit (w_c = " + text(wc) + ")",
               column, with({number("micro.water_content", wc), end_at(quick ? 1.0 : run, hi)})});
  if (!quick) {
    s.push_back({"wet-tension", "capillary cohesion (w_c = 0.1): tension at the free surface",
                 column, with({"micro.water_content=0.1", end_at(run, hi)})});
    // a = 9 on a 5 mm lattice: 5 x 45 particles, with each form of the continuity equation (the
    // paper's mass form lets a dilating particle's density run away; sph_parameters.hpp).
    for (const char* form : {"mass", "volume"})
      s.push_back(
          {std::string("aspect-9-") + form,
           std::string("a tall column: a = 9 (Li 25 mm, Hi 225 mm, 5 mm lattice), ") + form +
               "-form continuity",
           column,
           with({"geometry.column_length=0.025", "geometry.column_height=0.225",
                 "geometry.tank_length=0.9", "geometry.tank_height=0.25", "sph.spacing=0.005",
                 std::string("sph.continuity=\"") + form + "\"", end_at(6.2, 0.225)})});
    s.push_back({"long-rest", "a long rest: to [t] = 30", column,
                 with({end_at(30.0, hi), "output.interval=0.02"}), 0.0, true});
    s.push_back({"water-no-slip",
                 "water on a no-slip floor: the pairing the check detects",
                 "validation/dam_break.toml",
                 {"output.particles=false"}});
  }
  return s;
}

StabilityOutcome run_stability_scene(const StabilityScene& scene,
                                     const std::filesystem::path& cases_dir) {
  StabilityOutcome out;
  out.scene = scene;
  const auto start = std::chrono::steady_clock::now();
  const CaseConfig config = read_case_file(cases_dir / scene.case_file, scene.overrides);
  auto built = build_scene<2>(config);
  sph::Simulation<2> sim(built.scene);
  Collector collector;
  collector.out = &out;
  double mass = 0.0;
  for (double m : sim.scene().particles.mass) mass += m;
  collector.energy_scale = mass * config.gravity * config.geometry.column_height;
  const RunResult r = run_case<2>(config, sim, built, {&collector});
  out.completed = !r.unstable;
  out.status = r.status;
  out.end_t_norm = r.final_metrics.t_norm;
  out.L_norm = r.final_metrics.L_norm;
  out.H_norm = r.final_metrics.H_norm;
  out.closest_pair = r.closest_pair;
  out.clumping = r.clumping;
  out.steps = r.steps;
  if (scene.long_rest && collector.t_norm.size() > 3) {
    // Front advance from a third of the run to its end: creep of a deposit that should be at rest.
    const double third = collector.t_norm.back() / 3.0;
    std::size_t k = 0;
    while (k + 1 < collector.t_norm.size() && collector.t_norm[k] < third) ++k;
    out.creep_dx = (collector.front.back() - collector.front[k]) / config.sph.spacing;
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace mesosph::scenario
