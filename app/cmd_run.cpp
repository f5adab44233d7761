#include "app/cmd_run.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <system_error>

#include "app/command_status.hpp"
#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "app/particle_output.hpp"
#include "app/stop_signal.hpp"
#include "solver/material/rve_material.hpp"
#include "solver/scenario/atomic_write.hpp"
#include "solver/scenario/case_error.hpp"
#include "solver/scenario/checkpoint_directory.hpp"
#include "solver/scenario/checkpoint_error.hpp"
#include "solver/scenario/checkpoint_state.hpp"
#include "solver/scenario/column_lattice.hpp"
#include "solver/scenario/json_writer.hpp"
#include "solver/scenario/meso_probes.hpp"
#include "solver/scenario/scene_description.hpp"
#include "solver/scenario/series_writer.hpp"
#include "solver/scenario/spreading_stages.hpp"

#ifdef MESOSPH_HAVE_VIZ
#include "viz/meso_plots.hpp"
#include "viz/render_frames.hpp"
#endif

namespace mesosph::app {
namespace {

struct RunOptions {
  std::string case_file;
  std::string out_dir;
  std::string resume;  // a run directory, or one checkpoint file of it
  int threads = 0;
  std::vector<std::string> overrides;
  double checkpoint_every = 0.0;  // 0: the case's output.checkpoint_interval (or the checkpoint's)
  int keep_checkpoints = 0;       // 0: 3 (or the checkpoint's)
  bool frames = false;            // render DIR/frames after the run
  bool video = false;             // and DIR/collapse.mp4
  double progress_every = 600.0;  // s of wall time between plain progress lines, off a terminal
};

constexpr int kDefaultKeptCheckpoints = 3;

// What the command adds to a checkpoint besides the solver's state (its "session" section): how
// the run was started and what it has cost and said so far.
struct Session {
  std::string case_file;  // the file the run was started from (summary.json's "file")
  double checkpoint_interval = 0.0;
  int keep_checkpoints = kDefaultKeptCheckpoints;
  double wall_time_s = 0.0;  // of the runs before this one
  std::string log;           // log.txt so far
};

std::string encode_session(const Session& s) {
  scenario::BinaryWriter w;
  w.text(s.case_file);
  w.f64(s.checkpoint_interval);
  w.u32(static_cast<std::uint32_t>(s.keep_checkpoints));
  w.f64(s.wall_time_s);
  w.text(s.log);
  return w.take();
}

Session decode_session(const scenario::Checkpoint& c) {
  scenario::BinaryReader r(c.section("session"), c.file, "section session");
  Session s;
  s.case_file = r.text();
  s.checkpoint_interval = r.f64();
  s.keep_checkpoints = static_cast<int>(r.u32());
  s.wall_time_s = r.f64();
  s.log = r.text();
  r.finish();
  return s;
}

std::string hex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

struct RveCounts {
  int mesostructures = 0;
  std::uint64_t updates = 0, deferred = 0;
  std::uint64_t block_updates = 0, block_waits = 0;  // blocks of meso-structures in the updates
};

#ifdef MESOSPH_HAVE_VIZ
// The pictures of the finished run (also of one that went unstable: they show where). Returns
// the exit code: the run's own, or kExitFailure when the run was fine but the pictures failed.
int render_after_run(const std::filesystem::path& out, bool video, int run_code) {
  viz::FrameOptions options;
  options.dir = out;
  options.video = video;
  try {
    const viz::FrameSummary s = viz::render_frames(options);
    std::printf("%zu frames in %s%s%s\n", s.rendered.size(), (out / "frames").string().c_str(),
                video ? ", video " : "", video ? s.video.string().c_str() : "");
    // A multi-scale run also has its tracked particles: their polar plots (Figs. 19-20).
    if (std::filesystem::exists(out / "meso" / "probes.csv")) {
      const viz::MesoPlotSummary m = viz::write_meso_plots(out);
      std::printf("meso-scale polar plots of %zu particles at %zu times in %s\n", m.probes, m.times,
                  (out / "meso").string().c_str());
    }
    return run_code;
  } catch (const std::exception& e) {
    std::cerr << "error: pictures of the run: " << e.what() << "\n";
    return run_code != kExitOk ? run_code : kExitFailure;
  }
}
#endif

// `r` carries the wall time and speed of all runs of the case (a resumed one adds its earlier
// sessions').
// `stages`: the spreading stages of a collapse (null for the other kinds of case).
std::string summary_json(const scenario::CaseConfig& c, const scenario::RunResult& r, int threads,
                         const RveCounts& rve, const scenario::SpreadingStages* stages) {
  scenario::JsonObject timings;
  timings.add("neighbour_search_s", r.timings.neighbour_search)
      .add("interactions_s", r.timings.interactions)
      .add("stress_update_s", r.timings.stress_update)
      .add("integration_s", r.timings.integration);
  scenario::JsonObject j;
  const auto& m = r.final_metrics;
  j.add("case", c.name)
      .add("file", c.file.string())
      .add("dimension", c.dimension)
      .add("particles", static_cast<std::uint64_t>(r.particles))
      .add("mesostructures_per_particle", rve.mesostructures)
      .add("rve_updates", rve.updates)
      .add("rve_deferred_updates", rve.deferred)
      .add("rve_block_updates", rve.block_updates)
      .add("rve_block_waits", rve.block_waits)
      .add("threads", threads)
      .add("steps", r.steps)
      .add("settling_steps", r.settling_steps)
      .add("settling_residual", r.settling_residual)
      .add("end_time_s", m.t)
      .add("wall_time_s", r.wall_time_s)
      .add("particle_steps_per_s", r.particle_steps_per_s)
      .add("front_x", m.front_x)
      .add("run_out_m", m.front_x - c.geometry.column_offset)
      .add("height_m", m.height)
      .add("L_norm", m.L_norm)
      .add("H_norm", m.H_norm)
      .add("bulk_front_x", m.bulk_front_x)
      .add("L_bulk_norm", m.L_bulk_norm)
      .add("stress_free_fraction", m.stress_free_fraction)
      .add("time_to_rest_s", r.time_to_rest)
      .add("ended_at_rest", r.ended_at_rest)
      .add("failure_surface_angle_deg", r.failure_surface_angle_deg);
  if (stages) {
    // Paper Sec. 3.3: accelerating for [t] < 1, constant speed to 2, decelerating to 3, at rest.
    scenario::JsonObject s;
    s.add("L_norm_at_t_norm_1", stages->L_norm_at[0])
        .add("L_norm_at_t_norm_2", stages->L_norm_at[1])
        .add("L_norm_at_t_norm_3", stages->L_norm_at[2])
        .add("speed_t_norm_0_1", stages->speed[0])
        .add("speed_t_norm_1_2", stages->speed[1])
        .add("speed_t_norm_2_3", stages->speed[2])
        .add("speed_t_norm_3_end", stages->speed[3]);
    j.add("spreading_stages", s);
  }
  j.add("closest_pair", r.closest_pair)
      .add("clumping", r.clumping)
      .add("timings", timings)
      .add("status", r.status);
  return j.str() + "\n";
}

template <int Dim>
int run(const scenario::CaseConfig& config, const std::filesystem::path& out, int threads,
        Session session, const scenario::Checkpoint* resume, const StopOnSignal& stop,
        double progress_every) {
  Console console(progress_every);
  const double settle = config.settling.duration;
  auto fraction_at = [&](double time) { return (time + settle) / (config.end_time + settle); };
  char buf[512];
  if (resume) {
    console.continue_from(session.log, fraction_at(resume->header.time));
    std::snprintf(buf, sizeof buf,
                  "mesosph " MESOSPH_VERSION
                  ": resuming case %s from %s (step %llu, t = %.6g s), %d %s",
                  config.name.c_str(), resume->file.c_str(),
                  static_cast<unsigned long long>(resume->header.step), resume->header.time,
                  threads, threads == 1 ? "thread" : "threads");
    console.line(buf);
    if (threads != resume->header.threads)
      console.line("note: the checkpoint was written on " + std::to_string(resume->header.threads) +
                   (resume->header.threads == 1 ? " thread" : " threads") + ": on " +
                   std::to_string(threads) +
                   " the continuation agrees with an uninterrupted run to round-off, not bit for "
                   "bit");
  } else {
    console.line("mesosph " MESOSPH_VERSION ": case " + config.name + " (" + config.file.string() +
                 ")");
  }
  // What a run killed in the middle of a write left in DIR goes before anything is written.
  // Only the directories a run writes: DIR may be a user's own directory with more in it.
  for (const auto& dir : {out, out / "meso", scenario::checkpoint_directory(out)})
    for (const auto& file : scenario::remove_abandoned_temporaries(dir))
      console.line("removed " + file.string() + ", a file a killed run had half written");
  auto built = scenario::build_scene<Dim>(config);
  if (!resume) {
    std::snprintf(buf, sizeof buf,
                  "%dD %s, %zu particles, %zu wall particles, spacing %.4g m, material %s, %d %s",
                  Dim, Dim == 2 ? "plane strain" : "slab", built.scene.particles.size(),
                  built.scene.wall_particles.size(), config.sph.spacing,
                  built.scene.material->name().c_str(), threads,
                  threads == 1 ? "thread" : "threads");
    console.line(buf);
    const scenario::ColumnLattice column = scenario::column_lattice(config, Dim);
    if (config.kind == scenario::CaseKind::column &&
        !column.fills(config.geometry, config.sph.spacing)) {
      std::snprintf(buf, sizeof buf,
                    "note: %d x %d particles of %.4g m make the column %.4g m long and %.4g m "
                    "high, not the case's %.4g x %.4g m; [L], [H] and [t] are measured on the "
                    "column as built",
                    column.nx, column.ny, config.sph.spacing, column.length, column.height,
                    config.geometry.column_length, config.geometry.column_height);
      console.line(buf);
    }
  }
  const auto* rve = dynamic_cast<const material::RveMaterial*>(built.scene.material.get());
  if (rve && !resume) {
    std::snprintf(
        buf, sizeof buf,
        "3D-H RVE: %d meso-structures per particle, water content %.3g, lazy tolerance "
        "%.3g (stress-free RVEs: %s; open blocks of meso-structures: %s), initial lateral ratio "
        "%.3f (oedometric K0 of the elastic RVE %.3f), wave speed %.0f m/s",
        rve->model().orientations().size(), rve->parameters().micro.water_content,
        rve->parameters().lazy_tolerance,
        rve->parameters().lazy_open ? "wait for contact" : "every step",
        rve->model().blocks_wait() ? "wait for contact" : "every update", built.lateral_ratio,
        rve->oedometric_lateral_ratio(), rve->wave_speed(rve->reference_density()));
    console.line(buf);
  }
  if (!resume) {
    scenario::write_file_atomically(out / "scene.json",
                                    scenario::scene_description_json<Dim>(config, built));
    // The case as run: what --resume reads. Checkpoints of an earlier run in DIR go with it, and
    // so does its summary: until this run ends, DIR has none, and a new run will not overwrite
    // this one's checkpoints by mistake (refuse_unfinished_run).
    scenario::write_file_atomically(out / "case.toml", config.resolved_text);
    std::error_code ignored;
    std::filesystem::remove(out / "summary.json", ignored);
    for (const auto& old : scenario::list_checkpoints(out)) std::filesystem::remove(old, ignored);
  }
  sph::Simulation<Dim> sim(std::move(built.scene));
  scenario::SeriesWriter<Dim> series(out / "series.csv", config.kind);
  std::vector<scenario::RunObserver<Dim>*> observers{&series};
  scenario::SpreadingRecorder<Dim> spreading;
  const bool collapse = config.kind == scenario::CaseKind::column;
  if (collapse) observers.push_back(&spreading);
  std::unique_ptr<scenario::RunObserver<Dim>> particles;
  if (config.output.particles) {
    particles = make_particle_writer<Dim>(out);
    if (particles) observers.push_back(particles.get());
  }
  std::unique_ptr<scenario::MesoProbeRecorder<Dim>> probes;
  if (rve && !config.probes.labels.empty()) {
    probes = std::make_unique<scenario::MesoProbeRecorder<Dim>>(config, sim, out / "meso");
    observers.push_back(probes.get());
  }

  std::optional<scenario::RunLoopState> resumed_loop;
  if (resume) {
    // The solver's state first (memory only), then the observers, which put their files back
    // as they were at the checkpoint.
    scenario::restore_simulation(sim, resume->section("simulation"), resume->file);
    scenario::restore_material(*sim.mutable_scene().material, resume->section("material"),
                               resume->file, resume->header.version);
    resumed_loop = scenario::decode_loop_state(resume->section("run_loop"), resume->file);
    for (auto* o : observers) {
      const std::string key = o->state_key();
      if (key.empty()) continue;
      scenario::BinaryReader r(resume->section("observer/" + key), resume->file,
                               "section observer/" + key);
      o->restore_state(r);
      r.finish();
    }
  }

  const std::uint64_t case_hash = scenario::fnv1a64(config.resolved_text);
  const auto session_start = std::chrono::steady_clock::now();
  auto session_wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start).count();
  };
  std::filesystem::path last_checkpoint;
  scenario::RunControl<Dim> control;
  control.checkpoint_interval = session.checkpoint_interval;
  control.stop = &stop.requested();
  control.resume = resumed_loop ? &*resumed_loop : nullptr;
  control.checkpoint = [&](const sph::Simulation<Dim>& s, const scenario::RunLoopState& loop) {
    const auto t0 = std::chrono::steady_clock::now();
    scenario::Checkpoint c;
    c.header.dimension = Dim;
    c.header.case_name = config.name;
    c.header.case_hash = case_hash;
    c.header.step = s.steps();
    c.header.time = s.time();
    c.header.threads = threads;
    c.sections["simulation"] = scenario::encode_simulation(s);
    c.sections["material"] = scenario::encode_material(*s.scene().material);
    c.sections["run_loop"] = scenario::encode_loop_state(loop);
    for (auto* o : observers) {
      if (o->state_key().empty()) continue;
      scenario::BinaryWriter w;
      o->save_state(w);
      c.sections["observer/" + o->state_key()] = w.take();
    }
    Session now = session;
    now.wall_time_s += session_wall();
    now.log = console.log();
    c.sections["session"] = encode_session(now);
    const auto file = scenario::checkpoint_path(out, s.steps());
    std::filesystem::create_directories(file.parent_path());
    scenario::write_checkpoint(file, c);
    scenario::prune_checkpoints(out, session.keep_checkpoints);
    last_checkpoint = file;
    std::snprintf(buf, sizeof buf, "checkpoint %s: t = %.6g s, step %llu, %.3g MB in %.3g s",
                  file.string().c_str(), s.time(), static_cast<unsigned long long>(s.steps()),
                  static_cast<double>(std::filesystem::file_size(file)) / 1e6,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    console.line(buf);
  };

  auto progress = [&](const scenario::RunProgress& p) {
    char label[160];
    std::snprintf(label, sizeof label, "%s t = %.4f / %.4f s  step %llu  dt %.2e s",
                  p.settling ? "settling" : "collapse", p.time, config.end_time,
                  static_cast<unsigned long long>(p.steps), p.dt);
    console.progress(fraction_at(p.time), label);
  };
  scenario::RunResult result =
      scenario::run_case<Dim>(config, sim, built, observers, progress, control);
  console.end_progress();
  series.finish();
  if (probes) probes->finish();
  // The whole case's cost, earlier sessions included.
  result.wall_time_s += session.wall_time_s;
  result.particle_steps_per_s = result.wall_time_s > 0.0
                                    ? static_cast<double>(result.steps) *
                                          static_cast<double>(result.particles) / result.wall_time_s
                                    : 0.0;
  RveCounts counts;
  if (rve) {
    counts.mesostructures = rve->model().orientations().size();
    counts.updates = rve->updates();
    counts.deferred = rve->deferred_updates();
    counts.block_updates = rve->block_updates();
    counts.block_waits = rve->block_waits();
  }
  const auto& m = result.final_metrics;
  const scenario::SpreadingStages stages = spreading.stages();
  if (result.interrupted) {
    const char* name = stop.signal_number() == SIGINT ? "SIGINT" : "SIGTERM";
    result.status = std::string("interrupted by ") + name + ": checkpoint " +
                    last_checkpoint.string() + "; continue with mesosph run --resume " +
                    out.string();
    std::snprintf(buf, sizeof buf, "stopped by %s at t = %.6g s, step %llu, after %s", name,
                  sim.time(), static_cast<unsigned long long>(sim.steps()),
                  format_duration(result.wall_time_s).c_str());
    console.line(buf);
    console.line("continue with: mesosph run --resume " + out.string());
  } else {
    if (config.settling.duration > 0.0) {
      std::snprintf(buf, sizeof buf, "settling: %llu steps, residual kinetic energy %.3e M g Hi",
                    static_cast<unsigned long long>(result.settling_steps),
                    result.settling_residual);
      console.line(buf);
    }
    std::snprintf(buf, sizeof buf,
                  "%s: t = %.4g s ([t] = %.3g), %llu steps in %s, %.3g particle-steps/s",
                  result.unstable ? "stopped" : "done", m.t, m.t_norm,
                  static_cast<unsigned long long>(result.steps),
                  format_duration(result.wall_time_s).c_str(), result.particle_steps_per_s);
    console.line(buf);
    std::snprintf(
        buf, sizeof buf,
        "run-out %.4g m, [L] = %.4g, [H] = %.4g, [L] of 99 %% of the mass %.4g, at rest %s",
        m.front_x - config.geometry.column_offset, m.L_norm, m.H_norm, m.L_bulk_norm,
        result.time_to_rest >= 0
            ? ("from t = " + std::to_string(result.time_to_rest) + " s").c_str()
            : "not reached");
    console.line(buf);
    std::snprintf(buf, sizeof buf, "stress-free: %.3g %% of the mass carries no stress at the end",
                  100.0 * m.stress_free_fraction);
    console.line(buf);
    if (result.ended_at_rest) {
      std::snprintf(buf, sizeof buf,
                    "ended at rest: still for case.stop_at_rest = %.4g s, before case.end_time = "
                    "%.4g s",
                    config.stop_at_rest, config.end_time);
      console.line(buf);
      if (probes) {
        // The probes' times after the end are not in meso/: say which.
        std::string missed;
        for (const double t : config.probes.times) {
          if (t <= m.t + 1e-12) continue;
          char time[32];
          std::snprintf(time, sizeof time, "%.4g", t);
          missed += (missed.empty() ? "" : ", ") + std::string(time);
        }
        if (!missed.empty()) console.line("meso probes: t = " + missed + " s not reached");
      }
    }
    if (collapse && m.t_norm >= 1.0) {
      // A stage the run did not reach is "-".
      const auto value = [](double v) {
        char text[32] = "-";
        if (std::isfinite(v)) std::snprintf(text, sizeof text, "%.3g", v);
        return std::string(text);
      };
      const auto& l = stages.L_norm_at;
      const auto& v = stages.speed;
      console.line("spreading: [L] = " + value(l[0]) + ", " + value(l[1]) + ", " + value(l[2]) +
                   " at [t] = 1, 2, 3; mean d[L]/d[t] " + value(v[0]) + ", " + value(v[1]) + ", " +
                   value(v[2]) + ", " + value(v[3]) + " over [t] 0-1, 1-2, 2-3, 3-end");
    }
    if (config.kind == scenario::CaseKind::dam_break) {
      std::snprintf(buf, sizeof buf, "dam break: T = %.3g, Z = %.3g, eta = %.3g", m.T, m.Z, m.eta);
      console.line(buf);
    }
    if (rve) {
      const double all = static_cast<double>(counts.updates + counts.deferred);
      const double blocks = static_cast<double>(counts.block_updates + counts.block_waits);
      std::snprintf(buf, sizeof buf,
                    "3D-H: %.3g RVE updates, %.1f %% deferred by the lazy rules, %.1f %% of the "
                    "updates' blocks of meso-structures waiting; stress update %s of %s",
                    static_cast<double>(counts.updates),
                    all > 0 ? 100.0 * static_cast<double>(counts.deferred) / all : 0.0,
                    blocks > 0 ? 100.0 * static_cast<double>(counts.block_waits) / blocks : 0.0,
                    format_duration(result.timings.stress_update).c_str(),
                    format_duration(result.wall_time_s).c_str());
      console.line(buf);
    }
    if (!result.clumping.empty()) console.line("warning: " + result.clumping);
    if (result.unstable) console.line(result.status);
  }
  console.line("outputs in " + out.string());
  scenario::write_file_atomically(
      out / "summary.json",
      summary_json(config, result, threads, counts, collapse ? &stages : nullptr));
  scenario::write_file_atomically(out / "log.txt", console.log());
  if (result.interrupted) return kExitInterrupted;
  return result.unstable ? kExitUnstable : kExitOk;
}

// A new run replaces what DIR holds, checkpoints included; one that was stopped or killed is
// kept from being overwritten by mistake.
void refuse_unfinished_run(const std::filesystem::path& out) {
  const auto found = scenario::list_checkpoints(out);
  if (found.empty()) return;
  std::ifstream summary(out / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  if (summary && text.str().find("\"status\": \"interrupted") == std::string::npos) return;
  throw scenario::CheckpointError(
      out.string(), "holds an unfinished run (" + found.front().filename().string() +
                        " and no finished summary.json): continue it with mesosph run --resume " +
                        out.string() + ", or remove the directory to start afresh");
}

// The run directory and checkpoint --resume names, with the case it was written for; the case
// is read from DIR/case.toml, and a CASE given as well must be the same case. Throws CaseError
// or CheckpointError (bad input).
struct ResumePoint {
  std::filesystem::path dir;
  scenario::Checkpoint checkpoint;
  scenario::CaseConfig config;
  Session session;
};

ResumePoint find_resume_point(const RunOptions& options) {
  ResumePoint point;
  const std::filesystem::path target(options.resume);
  std::error_code error;
  if (std::filesystem::is_regular_file(target, error)) {
    // One checkpoint, named: DIR/checkpoints/<step>.ckpt. It is used or refused, never skipped.
    point.dir = target.parent_path().parent_path();
    point.checkpoint = scenario::read_checkpoint(target);
  } else if (std::filesystem::is_directory(target, error)) {
    point.dir = target;
    scenario::NewestCheckpoint newest = scenario::newest_valid_checkpoint(target);
    for (const auto& s : newest.skipped) std::cerr << "warning: skipped " << s << "\n";
    point.checkpoint = std::move(newest.checkpoint);
  } else {
    throw scenario::CheckpointError(options.resume,
                                    "does not exist: --resume takes a run directory (the --out "
                                    "of the run) or one of its checkpoints");
  }
  if (point.dir.empty()) point.dir = ".";
  if (!options.out_dir.empty() && std::filesystem::weakly_canonical(options.out_dir, error) !=
                                      std::filesystem::weakly_canonical(point.dir, error))
    throw scenario::CheckpointError(options.resume, "belongs to the run in " + point.dir.string() +
                                                        ", not to --out " + options.out_dir +
                                                        ": leave --out away when resuming");
  const scenario::Checkpoint& c = point.checkpoint;
  point.session = decode_session(c);
  const auto stored = point.dir / "case.toml";
  point.config = scenario::read_case_file(stored);
  auto refuse_other_case = [&](const std::string& what, const scenario::CaseConfig& other) {
    const std::uint64_t hash = scenario::fnv1a64(other.resolved_text);
    if (hash != c.header.case_hash || other.dimension != c.header.dimension)
      throw scenario::CheckpointError(
          c.file, "was written for case " + c.header.case_name + " (case hash " +
                      hex(c.header.case_hash) + "), but " + what + " is case " + other.name +
                      " (hash " + hex(hash) +
                      "): a checkpoint continues only the case it was written with");
  };
  refuse_other_case(stored.string(), point.config);
  if (!options.case_file.empty())
    refuse_other_case(options.case_file + (options.overrides.empty() ? "" : " with --set"),
                      scenario::read_case_file(options.case_file, options.overrides));
  point.config.file = point.session.case_file;
  return point;
}

}  // namespace

void register_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a case file: settle, release, write outputs");
  cmd->add_option("case", options->case_file,
                  "TOML case file (see cases/); with --resume only checked against the run's");
  cmd->add_option("--out", options->out_dir, "Output directory (default: out/<case name>)");
  cmd->add_option("--threads", options->threads,
                  "OpenMP threads (default: all cores; when resuming, the checkpoint's count. "
                  "Another count than the checkpoint's continues identically to round-off only)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--set", options->overrides,
                  "Override a case value, e.g. --set sph.cfl=0.3 (repeatable)");
  cmd->add_option("--checkpoint-every", options->checkpoint_every,
                  "Write DIR/checkpoints/<step>.ckpt every T s of simulated time (settling "
                  "included; default: the case's output.checkpoint_interval, 0 = none). "
                  "SIGTERM or SIGINT always writes one and exits with 4")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--keep-checkpoints", options->keep_checkpoints,
                  "Checkpoints kept, the newest (default 3)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--progress-every", options->progress_every,
                  "Off a terminal (a log file), a progress line at every 10 % and at least every "
                  "S seconds of wall time (default 600)")
      ->type_name("S")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--resume", options->resume,
                  "Continue the run in DIR from its newest readable checkpoint (or from the "
                  "checkpoint file given), with the case stored in DIR/case.toml; the outputs "
                  "end as an uninterrupted run's")
      ->type_name("DIR");
#ifdef MESOSPH_HAVE_VIZ
  cmd->add_flag("--frames", options->frames,
                "After the run, render DIR/frames/frame_NNNN.png (as `mesosph render DIR`)");
  cmd->add_flag("--video", options->video, "After the run, also write DIR/collapse.mp4");
#endif
  cmd->callback([options] {
    scenario::CaseConfig config;
    std::optional<ResumePoint> resume;
    Session session;
    try {
      if (options->resume.empty()) {
        if (options->case_file.empty())
          throw scenario::CaseError("run", "case", "give a case file, or --resume DIR");
        config = scenario::read_case_file(options->case_file, options->overrides);
        session.case_file = config.file.string();
        session.checkpoint_interval = config.output.checkpoint_interval;
        refuse_unfinished_run(options->out_dir.empty() ? std::filesystem::path("out") / config.name
                                                       : std::filesystem::path(options->out_dir));
      } else {
        if (!options->overrides.empty() && options->case_file.empty())
          throw scenario::CaseError("run", "--set",
                                    "with --resume, --set only goes with the CASE it modifies "
                                    "(a resume cannot change the case)");
        resume = find_resume_point(*options);
        config = resume->config;
        session = resume->session;
      }
#ifdef MESOSPH_HAVE_VIZ
      // The pictures are drawn from the particle files: refused before the run, not after it.
      if ((options->frames || options->video) && !config.output.particles)
        throw scenario::CaseError(config.file.string(), "output.particles",
                                  "false, but --frames and --video draw the particle files: set it "
                                  "with --set output.particles=true, or leave the flags out");
#endif
    } catch (const std::exception& e) {
      // CaseError and CheckpointError: bad input, nothing written.
      std::cerr << "error: " << e.what() << "\n";
      set_exit_code(kExitBadInput);
      return;
    }
    if (options->checkpoint_every > 0.0) session.checkpoint_interval = options->checkpoint_every;
    if (options->keep_checkpoints > 0) session.keep_checkpoints = options->keep_checkpoints;
    if (options->threads > 0)
      omp_set_num_threads(options->threads);
    else if (resume)
      omp_set_num_threads(resume->checkpoint.header.threads);
    const int threads = omp_get_max_threads();
    const std::filesystem::path out = resume ? resume->dir
                                      : options->out_dir.empty()
                                          ? std::filesystem::path("out") / config.name
                                          : std::filesystem::path(options->out_dir);
    const scenario::Checkpoint* from = resume ? &resume->checkpoint : nullptr;
    const bool out_existed = std::filesystem::exists(out);
    try {
      std::filesystem::create_directories(out);
      int code;
      {
        const StopOnSignal stop;
        code = config.dimension == 2
                   ? run<2>(config, out, threads, session, from, stop, options->progress_every)
                   : run<3>(config, out, threads, session, from, stop, options->progress_every);
      }
#ifdef MESOSPH_HAVE_VIZ
      if ((options->frames || options->video) && code != kExitInterrupted)
        code = render_after_run(out, options->video, code);
#endif
      set_exit_code(code);
    } catch (const scenario::CheckpointError& e) {
      std::cerr << "error: " << e.what() << "\n";
      set_exit_code(kExitBadInput);
    } catch (const scenario::CaseError& e) {
      // Found while building the scene (an initial stress the material cannot carry): bad input.
      // Nothing has been written yet; remove the output directory if this call made it.
      std::cerr << "error: " << e.what() << "\n";
      std::error_code ignored;
      if (!out_existed && std::filesystem::is_empty(out, ignored))
        std::filesystem::remove(out, ignored);
      set_exit_code(kExitBadInput);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      set_exit_code(kExitFailure);
    }
  });
}

}  // namespace mesosph::app
