#include "app/cmd_bench_stability.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/command_status.hpp"
#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "solver/scenario/atomic_write.hpp"
#include "solver/scenario/case_error.hpp"
#include "solver/scenario/stability_suite.hpp"

namespace mesosph::app {
namespace {

struct BenchStabilityOptions {
  std::string out_dir = "bench/stability";
  std::string cases_dir = "cases";
  bool quick = false;
  int orientations = 24;
  int threads = 1;
};

std::string csv_field(std::string s) {
  for (auto& c : s)
    if (c == '"') c = '\'';
  return "\"" + s + "\"";
}

void run(const BenchStabilityOptions& o) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(o.cases_dir)) {
    std::cerr << "error: --cases " << o.cases_dir << ": not a directory of case files\n";
    set_exit_code(kExitBadInput);
    return;
  }
  omp_set_num_threads(o.threads);
  const auto scenes = scenario::stability_scenes(o.quick, o.orientations);
  Console console;
  std::vector<scenario::StabilityOutcome> results;
  const auto start = std::chrono::steady_clock::now();
  try {
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double done = static_cast<double>(k), left = static_cast<double>(scenes.size() - k);
      const std::string eta = k > 0 ? ", ETA " + format_duration(elapsed / done * left) : "";
      char line[320];
      std::snprintf(line, sizeof line, "[%zu/%zu] %s: %s%s", k + 1, scenes.size(),
                    scenes[k].name.c_str(), scenes[k].what.c_str(), eta.c_str());
      console.line(line);
      results.push_back(scenario::run_stability_scene(scenes[k], o.cases_dir));
      const auto& r = results.back();
      std::snprintf(line, sizeof line,
                    "    %s at [t] = %.2f after %llu steps in %s; [L] %.3f, [H] %.3f, max KE %.2e "
                    "M g Hi, closest pair %.3f dx",
                    r.completed ? "completed" : "stopped", r.end_t_norm,
                    static_cast<unsigned long long>(r.steps),
                    format_duration(r.wall_time_s).c_str(), r.L_norm, r.H_norm, r.max_kinetic,
                    r.closest_pair);
      console.line(line);
      if (!r.completed) console.line("    " + r.status);
      if (!r.clumping.empty()) console.line("    " + r.clumping);
    }
  } catch (const scenario::CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    set_exit_code(kExitBadInput);
    return;
  }

  std::ostringstream csv, md;
  csv << "scene,cfl,completed,end_t_norm,L_norm,H_norm,max_kinetic_MgHi,final_kinetic_MgHi,"
         "closest_pair_dx,creep_dx,finite_outputs,steps,wall_time_s,status,clumping\n";
  md << "| scene | what | outcome | [t] | [L] | [H] | max KE (M g Hi) | final KE | closest pair "
        "(dx) | creep (dx) | steps | wall |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  double largest_stable_cfl = 0.0, first_unstable_cfl = 0.0;
  for (const auto& r : results) {
    char row[512];
    std::snprintf(row, sizeof row, "%s,%.3g,%d,%.4g,%.5g,%.5g,%.4g,%.4g,%.4g,%.4g,%d,%llu,%.3f,",
                  r.scene.name.c_str(), r.scene.cfl, r.completed ? 1 : 0, r.end_t_norm, r.L_norm,
                  r.H_norm, r.max_kinetic, r.final_kinetic, r.closest_pair, r.creep_dx,
                  r.finite_outputs ? 1 : 0, static_cast<unsigned long long>(r.steps),
                  r.wall_time_s);
    csv << row << csv_field(r.status) << "," << csv_field(r.clumping) << "\n";
    const std::string creep = r.scene.long_rest ? std::to_string(r.creep_dx).substr(0, 6) : "";
    std::snprintf(row, sizeof row,
                  "| %s | %s | %s | %.2f | %.3f | %.3f | %.2e | %.2e | %.3f | %s | %llu | %s |\n",
                  r.scene.name.c_str(), r.scene.what.c_str(),
                  r.completed ? (r.clumping.empty() ? "completed" : "completed, clumping reported")
                              : "stopped (exit 3)",
                  r.end_t_norm, r.L_norm, r.H_norm, r.max_kinetic, r.final_kinetic, r.closest_pair,
                  creep.c_str(), static_cast<unsigned long long>(r.steps),
                  format_duration(r.wall_time_s).c_str());
    md << row;
    if (r.scene.cfl > 0.0) {
      if (r.completed && first_unstable_cfl == 0.0)
        largest_stable_cfl = std::max(largest_stable_cfl, r.scene.cfl);
      if (!r.completed && first_unstable_cfl == 0.0) first_unstable_cfl = r.scene.cfl;
    }
  }
  char tail[256];
  std::snprintf(tail, sizeof tail,
                "\nLargest stable CFL number of the sweep: %.3g; the first unstable one: %.3g.\n",
                largest_stable_cfl, first_unstable_cfl);
  md << tail;
  for (const auto& r : results) {
    if (!r.scene.long_rest) continue;
    char rest[320];
    std::snprintf(rest, sizeof rest,
                  "Long rest: creep %.3g dx (bound %.3g), final kinetic energy %.2e M g Hi (bound "
                  "%.0e): %s.\n",
                  r.creep_dx, scenario::kRestCreepBoundDx, r.final_kinetic,
                  scenario::kRestKineticBound,
                  scenario::rest_within_bounds(r) ? "within the bounds" : "BEYOND the bounds");
    md << rest;
    console.line(std::string(rest, std::strlen(rest) - 1));
  }
  const fs::path out(o.out_dir);
  fs::create_directories(out);
  scenario::write_file_atomically(out / "stability.csv", csv.str());
  scenario::write_file_atomically(out / "stability.md", md.str());
  console.line(tail + 1);
  console.line("results in " + (out / "stability.csv").string() + " and stability.md");
}

}  // namespace

void register_bench_stability(CLI::App& bench) {
  auto options = std::make_shared<BenchStabilityOptions>();
  CLI::App* sub = bench.add_subcommand(
      "stability",
      "Stability stress tests of the multi-scale collapse: CFL sweep, irregular lattice, a = 9, a "
      "long rest, instant release, frictionless floor, wet limits, clumping detection");
  sub->add_option("--out", options->out_dir, "output directory (stability.csv, stability.md)")
      ->capture_default_str();
  sub->add_option("--cases", options->cases_dir, "directory of the shipped case files")
      ->capture_default_str();
  sub->add_flag("--quick", options->quick, "the reduced set of the test suite (about a minute)");
  sub->add_option("--orientations", options->orientations, "meso-structures per particle")
      ->capture_default_str()
      ->check(CLI::Range(12, 2000));
  sub->add_option("--threads", options->threads, "OpenMP threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->callback([options] { run(*options); });
}

}  // namespace mesosph::app
