#include "app/cmd_bench_sph.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command_status.hpp"
#include "app/exit_codes.hpp"
#include "app/particle_output.hpp"
#include "solver/scenario/atomic_write.hpp"
#include "solver/scenario/case_run.hpp"
#include "solver/scenario/json_writer.hpp"

namespace mesosph::app {
namespace {

struct BenchOptions {
  std::string out_dir = "out/bench";
  std::string case_file = MESOSPH_SOURCE_DIR "/cases/validation/dam_break.toml";
  int steps = 100;
  int repeats = 3;
};

struct BenchRow {
  int dimension;
  std::size_t particles;
  int threads;
  double particle_steps_per_s;
  sph::StepTimings split;  // seconds per step
  double output_s;         // one .vtp frame
};

template <int Dim>
BenchRow measure_throughput(const scenario::CaseConfig& base, double target_particles, int threads,
                            int steps, int repeats, const std::filesystem::path& scratch) {
  scenario::CaseConfig c = base;
  c.dimension = Dim;
  const auto& g = c.geometry;
  const double volume = Dim == 2 ? g.column_length * g.column_height
                                 : g.column_length * g.column_height * g.column_width;
  c.sph.spacing = std::pow(volume / target_particles, 1.0 / Dim);
  omp_set_num_threads(threads);
  std::vector<double> rates;
  BenchRow row{Dim, 0, threads, 0.0, {}, 0.0};
  for (int r = 0; r < repeats; ++r) {
    auto built = scenario::build_scene<Dim>(c);
    sph::Simulation<Dim> sim(std::move(built.scene));
    for (int s = 0; s < 5; ++s) sim.step();  // warm-up: caches, first-touch pages
    const sph::StepTimings before = sim.timings();
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) sim.step();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.particles = sim.scene().particles.size();
    rates.push_back(static_cast<double>(steps) * static_cast<double>(row.particles) / wall);
    const sph::StepTimings& after = sim.timings();
    if (r == repeats - 1) {
      row.split = {(after.neighbour_search - before.neighbour_search) / steps,
                   (after.interactions - before.interactions) / steps,
                   (after.stress_update - before.stress_update) / steps,
                   (after.integration - before.integration) / steps};
      auto writer = make_particle_writer<Dim>(scratch);
      if (writer) {
        scenario::ColumnMetrics m;
        const auto w0 = std::chrono::steady_clock::now();
        writer->on_output(sim, m);
        row.output_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      }
    }
  }
  std::sort(rates.begin(), rates.end());
  row.particle_steps_per_s = rates[rates.size() / 2];
  return row;
}

}  // namespace

void register_bench_sph(CLI::App& bench) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "sph",
      "Dam-break throughput (particle-steps/s) at 1e4 and 1e5 particles in 2D and 1e5 in "
      "3D, on 1 and 2 threads, split into neighbour search, interactions, stress update, "
      "integration and output");
  cmd->add_option("--out", o->out_dir, "Directory for sph.json");
  cmd->add_option("--case", o->case_file, "Dam-break case to scale");
  cmd->add_option("--steps", o->steps, "Timed steps per configuration")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--repeats", o->repeats, "Repeats (the median is reported)")
      ->check(CLI::Range(1, 99));
  cmd->callback([o] {
    try {
      const auto base = scenario::read_case_file(o->case_file);
      const std::filesystem::path out = o->out_dir;
      std::filesystem::create_directories(out);
      const std::filesystem::path scratch = out / "scratch";
      std::vector<BenchRow> rows;
      const int max_threads = omp_get_num_procs();
      for (int threads : {1, 2}) {
        if (threads > max_threads) continue;
        rows.push_back(measure_throughput<2>(base, 1e4, threads, o->steps, o->repeats, scratch));
        rows.push_back(measure_throughput<2>(base, 1e5, threads, o->steps, o->repeats, scratch));
        rows.push_back(measure_throughput<3>(base, 1e5, threads, o->steps, o->repeats, scratch));
      }
      std::filesystem::remove_all(scratch);
      std::printf("%-4s %9s %7s %14s %11s %11s %11s %11s %11s\n", "dim", "particles", "threads",
                  "part-steps/s", "search ms", "interact ms", "stress ms", "integr. ms",
                  "output ms");
      std::string json = "[\n";
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto& r = rows[k];
        std::printf("%-4d %9zu %7d %14.3e %11.3f %11.3f %11.3f %11.3f %11.2f\n", r.dimension,
                    r.particles, r.threads, r.particle_steps_per_s, 1e3 * r.split.neighbour_search,
                    1e3 * r.split.interactions, 1e3 * r.split.stress_update,
                    1e3 * r.split.integration, 1e3 * r.output_s);
        scenario::JsonObject j;
        j.add("dimension", r.dimension)
            .add("particles", static_cast<std::uint64_t>(r.particles))
            .add("threads", r.threads)
            .add("particle_steps_per_s", r.particle_steps_per_s)
            .add("neighbour_search_s_per_step", r.split.neighbour_search)
            .add("interactions_s_per_step", r.split.interactions)
            .add("stress_update_s_per_step", r.split.stress_update)
            .add("integration_s_per_step", r.split.integration)
            .add("output_s_per_frame", r.output_s);
        json += "  " + j.str(2) + (k + 1 < rows.size() ? ",\n" : "\n");
      }
      json += "]\n";
      scenario::write_file_atomically(out / "sph.json", json);
      std::printf("written %s\n", (out / "sph.json").c_str());
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      set_exit_code(kExitBadInput);
    }
  });
}

}  // namespace mesosph::app
