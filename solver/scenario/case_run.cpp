#include "solver/scenario/case_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/material/rve_material.hpp"
#include "solver/sph/closest_pair.hpp"
#include "solver/sph/instability.hpp"

namespace mesosph::scenario {

double critical_settling_damping(const CaseConfig& config, double wave_speed) {
  const double omega = std::numbers::pi * wave_speed / (2.0 * config.geometry.column_height);
  return 2.0 * omega;
}

template <int Dim>
double mean_active_fraction(const sph::Simulation<Dim>& sim) {
  const auto* rve = dynamic_cast<const material::RveMaterial*>(sim.scene().material.get());
  if (!rve || rve->particles() == 0) return 1.0;
  const auto& p = sim.scene().particles;
  double active = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < rve->particles(); ++i) {
    active += p.mass[i] * rve->state(i).active_fraction;
    mass += p.mass[i];
  }
  return active / mass;
}

template <int Dim>
double stress_free_fraction(const sph::Simulation<Dim>& sim) {
  const auto& p = sim.scene().particles;
  double free = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.stress[i].isZero(0.0)) free += p.mass[i];
    mass += p.mass[i];
  }
  return mass > 0.0 ? free / mass : 0.0;
}

// Smallest particle distance / dx (at most 1). Below sph.clumping_limit the first occurrence is
// kept in `clumping`; with sph.on_clumping = "stop" the run stops there.
template <int Dim>
double closest_pair_check(const CaseConfig& config, const sph::Simulation<Dim>& sim,
                          std::string& clumping) {
  const auto& p = sim.scene().particles;
  const double dx = config.sph.spacing;
  const sph::ClosestPair c = sph::closest_pair<Dim>(p.position, dx);
  const double ratio = std::min(c.distance / dx, 1.0);  // 1: no pair closer than dx
  if (ratio < config.sph.clumping_limit && clumping.empty()) {
    const auto& x = p.position[c.first];
    char detail[320];
    std::snprintf(detail, sizeof detail,
                  "particles %lld and %lld are %.3g dx apart at (%.4g, %.4g%s) m "
                  "(sph.clumping_limit = %.3g): the tensile or pairing instability has clumped "
                  "them",
                  static_cast<long long>(p.id[c.first]), static_cast<long long>(p.id[c.second]),
                  ratio, x[0], x[1], Dim == 3 ? (", " + std::to_string(x[Dim - 1])).c_str() : "",
                  config.sph.clumping_limit);
    if (config.sph.stop_on_clumping)
      throw sph::InstabilityError(sim.time(), sim.steps(), p.id[c.first], "clumping", detail);
    clumping = "clumping at t = " + std::to_string(sim.time()) + " s (step " +
               std::to_string(sim.steps()) + "): " + detail;
  }
  return ratio;
}

double gate_clear_time(const CaseConfig& config, bool has_gate) {
  const GeometryConfig& g = config.geometry;
  return has_gate && g.gate == GateMode::lift ? g.column_height / g.gate_speed : 0.0;
}

bool rest_held(double time, double last_moving, double gate_clear, double hold) {
  return hold > 0.0 && time - std::max(last_moving, gate_clear) >= hold - 1e-12;
}

template <int Dim>
RunResult run_case(const CaseConfig& config, sph::Simulation<Dim>& sim,
                   const BuiltScene<Dim>& built, const std::vector<RunObserver<Dim>*>& observers,
                   const std::function<void(const RunProgress&)>& progress,
                   const RunControl<Dim>& control) {
  RunResult result;
  const auto start = std::chrono::steady_clock::now();
  const auto& p = sim.scene().particles;
  result.particles = p.size();
  double total_mass = 0.0;
  for (double m : p.mass) total_mass += m;
  const double energy_scale = total_mass * config.gravity * config.geometry.column_height;
  const double rest_energy = config.output.rest_kinetic_energy * energy_scale;
  auto report = [&](bool settling) {
    if (progress) progress({sim.time(), config.end_time, sim.steps(), sim.last_dt(), settling});
  };

  RunLoopState state = control.resume ? *control.resume : RunLoopState{};
  const double settle = config.settling.duration;
  // Checkpoints fall on multiples of the interval in simulated time since the start, so that the
  // next one follows from the time alone (also after a resume with another interval).
  const double interval = control.checkpoint ? control.checkpoint_interval : 0.0;
  auto elapsed = [&] { return sim.time() + settle; };
  auto following_checkpoint = [&] {
    return interval > 0.0 ? (std::floor(elapsed() / interval + 1e-9) + 1.0) * interval : 0.0;
  };
  double next_checkpoint = 0.0;  // set once the clock is where the run starts
  // After every step, once its outputs are done: a checkpoint when one is due or a stop was
  // asked for. Returns whether to stop.
  auto after_step = [&] {
    const bool stop = control.checkpoint && control.stop && control.stop->load();
    if (stop || (interval > 0.0 && elapsed() >= next_checkpoint - 1e-12)) {
      for (auto* o : observers) o->publish();
      control.checkpoint(sim, state);
      sim.rebuild_neighbour_lists_next_step();
      next_checkpoint = following_checkpoint();
    }
    return stop;
  };
  auto output = [&] {
    ColumnMetrics m = measure_column<Dim>(config, sim.scene().particles, sim.time());
    m.step = sim.steps();
    m.dt = sim.last_dt();
    m.active_fraction = mean_active_fraction(sim);
    m.stress_free_fraction = stress_free_fraction(sim);
    m.closest_pair = closest_pair_check(config, sim, state.clumping);
    state.closest_pair = std::min(state.closest_pair, m.closest_pair);
    for (auto* o : observers) o->on_output(sim, m);
    state.last_output = m;
    state.next_output += config.output.interval;
  };

  try {
    // Stage 1: geostatic settling, gate closed.
    if (!control.resume && settle > 0.0) {
      const double c = sim.scene().material->wave_speed(sim.scene().material->reference_density());
      sim.set_damping(config.settling.damping >= 0.0 ? config.settling.damping
                                                     : critical_settling_damping(config, c));
      sim.set_time(-settle);
    }
    next_checkpoint = following_checkpoint();
    bool stopped = false;
    if (state.stage == RunStage::settling) {
      if (settle > 0.0) {
        while (!stopped && sim.time() < 0.0) {
          sim.step();
          if (sim.steps() % 64 == 0) report(true);
          stopped = after_step();
        }
        if (!stopped) {
          state.settling_steps = sim.steps();
          state.settling_residual = sim.energy().kinetic / energy_scale;
          sim.set_damping(0.0);
          // The free stage starts from rest: what settling left is its residual.
          for (auto& v : sim.mutable_scene().particles.velocity) v.setZero();
        }
      }
      if (!stopped) {
        sim.set_time(0.0);
        // Stage 2: release.
        if (built.gate_wall >= 0) {
          if (config.geometry.gate == GateMode::lift) {
            sph::Vec<Dim> up = sph::Vec<Dim>::Zero();
            up[1] = config.geometry.gate_speed;
            sim.set_wall_velocity(built.gate_wall, up);
          } else {
            sim.remove_wall(built.gate_wall);
          }
        }
        state.stage = RunStage::released;
        state.next_output = 0.0;
        state.last_moving = 0.0;
        output();
        for (auto* o : observers) o->on_step(sim);
      }
    }
    // case.stop_at_rest. The times it compares are in the checkpointed state or the case: a
    // resumed run ends where the uninterrupted one does.
    const double gate_clear = gate_clear_time(config, built.gate_wall >= 0);
    while (!stopped && sim.time() < config.end_time - 1e-12) {
      sim.step();
      for (auto* o : observers) o->on_step(sim);
      if (sim.last_energy().kinetic > rest_energy) state.last_moving = sim.time();
      if (sim.time() >= state.next_output - 1e-12) output();
      if (sim.steps() % 64 == 0) report(false);
      stopped = after_step();
      if (!stopped && rest_held(sim.time(), state.last_moving, gate_clear, config.stop_at_rest)) {
        result.ended_at_rest = true;
        break;
      }
    }
    if (stopped) {
      result.status = "interrupted";
      result.interrupted = true;
    } else {
      if (state.last_output.t < sim.time()) output();
      result.time_to_rest = sim.energy().kinetic <= rest_energy ? state.last_moving : -1.0;
    }
  } catch (const sph::InstabilityError& e) {
    result.status = std::string("unstable: ") + e.what();
    result.unstable = true;
  }
  report(state.stage == RunStage::settling);
  result.final_metrics = state.last_output;
  result.settling_steps = state.settling_steps;
  result.settling_residual = state.settling_residual;
  result.closest_pair = state.closest_pair;
  result.clumping = state.clumping;
  result.steps = sim.steps();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.particle_steps_per_s =
      result.wall_time_s > 0.0
          ? static_cast<double>(result.steps) * static_cast<double>(p.size()) / result.wall_time_s
          : 0.0;
  result.failure_surface_angle_deg =
      failure_surface_angle_deg<Dim>(config, sim.scene().particles, 0.5 * config.sph.spacing);
  result.timings = sim.timings();
  return result;
}

template double mean_active_fraction<2>(const sph::Simulation<2>&);
template double mean_active_fraction<3>(const sph::Simulation<3>&);
template RunResult run_case<2>(const CaseConfig&, sph::Simulation<2>&, const BuiltScene<2>&,
                               const std::vector<RunObserver<2>*>&,
                               const std::function<void(const RunProgress&)>&,
                               const RunControl<2>&);
template RunResult run_case<3>(const CaseConfig&, sph::Simulation<3>&, const BuiltScene<3>&,
                               const std::vector<RunObserver<3>*>&,
                               const std::function<void(const RunProgress&)>&,
                               const RunControl<3>&);

}  // namespace mesosph::scenario
