#include "app/cmd_bench_cases.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/command_status.hpp"
#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "solver/material/rve_material.hpp"
#include "solver/scenario/atomic_write.hpp"
#include "solver/scenario/case_config.hpp"
#include "solver/scenario/case_error.hpp"
#include "solver/scenario/case_run.hpp"
#include "solver/scenario/column_lattice.hpp"
#include "solver/scenario/scene_builder.hpp"
#ifdef MESOSPH_HAVE_VIZ
#include "viz/power_laws.hpp"
#endif

namespace mesosph::app {
namespace {

struct BenchCasesOptions {
  std::vector<std::string> cases;  // empty: every *-plane-strain.toml of cases_dir
  std::string cases_dir = "cases/collapse";
  std::string out_dir = "bench/cases";
  std::vector<std::string> overrides;
  int threads = 1;
};

// One case as run: its cost, split between the SPH loop and the 3D-H stress update, and its
// deposit against Lube et al. 2005's laws.
struct CaseRow {
  std::string name;
  int dimension = 2;
  double aspect_ratio = 0.0;
  std::size_t particles = 0;
  int mesostructures = 0;  // per RVE; 0 for a continuum material
  double end_t_norm = 0.0;
  scenario::RunResult result;
  double rve_share = 0.0;       // stress update / the whole step loop
  double deferred_share = 0.0;  // RVE updates the lazy rules deferred
  double lube_L = NAN, lube_H = NAN;
};

std::string csv_field(std::string s) {
  for (auto& c : s)
    if (c == '"') c = '\'';
  return "\"" + s + "\"";
}

std::string number(double value, const char* format) {
  if (!std::isfinite(value)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

// Signed deviation from the law in per cent, blank without a law.
std::string deviation(double value, double law) {
  if (!(std::isfinite(law) && law > 0.0 && std::isfinite(value))) return "";
  const double percent = std::round(100.0 * (value / law - 1.0));
  return percent == 0.0 ? "0" : number(percent, "%+.0f");
}

template <int Dim>
void run_one(const scenario::CaseConfig& config, CaseRow& row) {
  auto built = scenario::build_scene<Dim>(config);
  sph::Simulation<Dim> sim(std::move(built.scene));
  row.result = scenario::run_case<Dim>(config, sim, built, {});
  const sph::StepTimings& t = row.result.timings;
  const double loop = t.neighbour_search + t.interactions + t.stress_update + t.integration;
  row.rve_share = loop > 0.0 ? t.stress_update / loop : 0.0;
  if (const auto* rve = dynamic_cast<const material::RveMaterial*>(sim.scene().material.get())) {
    row.mesostructures = rve->model().orientations().size();
    const double all = static_cast<double>(rve->updates() + rve->deferred_updates());
    row.deferred_share = all > 0.0 ? static_cast<double>(rve->deferred_updates()) / all : 0.0;
  }
}

std::vector<std::filesystem::path> case_files(const BenchCasesOptions& o) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  if (!o.cases.empty()) {
    for (const auto& c : o.cases) files.emplace_back(c);
    return files;
  }
  if (!fs::is_directory(o.cases_dir))
    throw scenario::CaseError(o.cases_dir, "", "not a directory of case files (--cases-dir)");
  for (const auto& entry : fs::directory_iterator(o.cases_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 18 && name.ends_with("-plane-strain.toml")) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw scenario::CaseError(o.cases_dir, "", "holds no *-plane-strain.toml case file");
  return files;
}

std::string cases_csv(const std::vector<CaseRow>& rows) {
  std::ostringstream csv;
  csv << "case,dimension,aspect_ratio,particles,mesostructures,end_t_norm,steps,wall_time_s,"
         "particle_steps_per_s,rve_share,deferred_share,L_norm,L_bulk_norm,lube_L,H_norm,lube_H,"
         "time_to_rest_s,status\n";
  for (const CaseRow& r : rows) {
    const auto& m = r.result.final_metrics;
    csv << r.name << ',' << r.dimension << ',' << number(r.aspect_ratio, "%.4g") << ','
        << r.particles << ',' << r.mesostructures << ',' << number(r.end_t_norm, "%.4g") << ','
        << r.result.steps << ',' << number(r.result.wall_time_s, "%.3f") << ','
        << number(r.result.particle_steps_per_s, "%.4g") << ',' << number(r.rve_share, "%.4f")
        << ',' << number(r.deferred_share, "%.4f") << ',' << number(m.L_norm, "%.5g") << ','
        << number(m.L_bulk_norm, "%.5g") << ',' << number(r.lube_L, "%.4g") << ','
        << number(m.H_norm, "%.5g") << ',' << number(r.lube_H, "%.4g") << ','
        << (r.result.time_to_rest >= 0.0 ? number(r.result.time_to_rest, "%.4g") : "") << ','
        << csv_field(r.result.status + (r.result.ended_at_rest ? " at rest" : "")) << '\n';
  }
  return csv.str();
}

std::string cases_markdown(const std::vector<CaseRow>& rows, int threads,
                           const std::vector<std::string>& overrides) {
  std::ostringstream md;
  md << "# Collapse cases\n\n" << threads << (threads == 1 ? " thread" : " threads");
  if (!overrides.empty()) {
    md << "; set on every case:";
    for (const auto& o : overrides) md << " `" << o << "`";
  }
  md << ". Cost split: the share of the step loop spent in the 3D-H stress update (RVE), the rest "
        "in neighbour search, interactions and integration (SPH). Deviation from Lube et al. "
        "2005 in per cent.\n\n"
        "| case | particles | meso-structures | steps | wall | particle-steps/s | RVE / SPH | "
        "deferred | [L] | Lube [L] | dev | [L] 99 % | dev | [H] | Lube [H] | dev | at rest "
        "from | status |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | "
        "--- | --- | --- | --- |\n";
  for (const CaseRow& r : rows) {
    const auto& m = r.result.final_metrics;
    const std::string split = r.mesostructures > 0
                                  ? number(100.0 * r.rve_share, "%.0f") + " / " +
                                        number(100.0 * (1.0 - r.rve_share), "%.0f") + " %"
                                  : "";
    const std::string rest =
        r.result.time_to_rest >= 0.0 ? number(r.result.time_to_rest, "%.3g s") : "not at rest";
    md << "| " << r.name << " | " << r.particles << " | " << r.mesostructures << " | "
       << r.result.steps << " | " << format_duration(r.result.wall_time_s) << " | "
       << number(r.result.particle_steps_per_s, "%.3g") << " | " << split << " | "
       << (r.mesostructures > 0 ? number(100.0 * r.deferred_share, "%.1f %%") : "") << " | "
       << number(m.L_norm, "%.3f") << " | " << number(r.lube_L, "%.2f") << " | "
       << deviation(m.L_norm, r.lube_L) << " | " << number(m.L_bulk_norm, "%.3f") << " | "
       << deviation(m.L_bulk_norm, r.lube_L) << " | " << number(m.H_norm, "%.3f") << " | "
       << number(r.lube_H, "%.2f") << " | " << deviation(m.H_norm, r.lube_H) << " | " << rest
       << " | " << r.result.status << (r.result.ended_at_rest ? " at rest" : "") << " |\n";
  }
  return md.str();
}

void run(const BenchCasesOptions& o) {
  namespace fs = std::filesystem;
  // Every case is read before the first run: bad input exits 2 with nothing written.
  std::vector<scenario::CaseConfig> configs;
  try {
    std::vector<std::string> overrides = o.overrides;
    overrides.push_back("output.particles=false");
    for (const auto& file : case_files(o)) {
      configs.push_back(scenario::read_case_file(file, overrides));
      if (configs.back().kind != scenario::CaseKind::column)
        throw scenario::CaseError(file.string(), "", "not a column collapse");
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    set_exit_code(kExitBadInput);
    return;
  }
#ifdef MESOSPH_HAVE_VIZ
  const auto laws = viz::read_power_laws(MESOSPH_REFERENCE_DIR "/lube2005_runout_height_laws.csv");
  const auto law_at = [&](const std::string& quantity, double a) {
    for (const auto& piece : viz::pieces_of(laws, quantity))
      if (a >= piece.a_min && a < piece.a_max) return piece.value(a);
    return static_cast<double>(NAN);  // between Lube's regimes (1.8 <= a < 2.8 for [L])
  };
#endif
  omp_set_num_threads(o.threads);
  Console console;
  std::vector<CaseRow> rows;
  const auto start = std::chrono::steady_clock::now();
  try {
    for (std::size_t k = 0; k < configs.size(); ++k) {
      const scenario::CaseConfig& c = configs[k];
      CaseRow row;
      row.name = c.name;
      row.dimension = c.dimension;
      const scenario::ColumnLattice column = scenario::column_lattice(c, c.dimension);
      row.aspect_ratio = column.height / column.length;
      row.end_t_norm = c.end_time / std::sqrt(column.height / c.gravity);
#ifdef MESOSPH_HAVE_VIZ
      row.lube_L = law_at("L", row.aspect_ratio);
      row.lube_H = law_at("H", row.aspect_ratio);
#endif
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      console.line("[" + std::to_string(k + 1) + "/" + std::to_string(configs.size()) + "] " +
                   c.name + " (" + c.file.string() + ")" +
                   (k > 0 ? ", elapsed " + format_duration(elapsed) : ""));
      try {
        if (c.dimension == 2)
          run_one<2>(c, row);
        else
          run_one<3>(c, row);
      } catch (const scenario::CaseError&) {
        throw;
      } catch (const std::exception& e) {  // the table keeps the row; the next case runs
        row.result.status = std::string("failed: ") + e.what();
      }
      row.particles = row.result.particles;
      char line[320];
      std::snprintf(
          line, sizeof line, "    %s: [L] %.3f, [H] %.3f, %llu steps in %s, %.3g particle-steps/s",
          row.result.status.c_str(), row.result.final_metrics.L_norm,
          row.result.final_metrics.H_norm, static_cast<unsigned long long>(row.result.steps),
          format_duration(row.result.wall_time_s).c_str(), row.result.particle_steps_per_s);
      console.line(line);
      rows.push_back(std::move(row));
    }
  } catch (const scenario::CaseError& e) {  // found while building a scene
    std::cerr << "error: " << e.what() << "\n";
    set_exit_code(kExitBadInput);
    return;
  }
  const fs::path out(o.out_dir);
  fs::create_directories(out);
  scenario::write_file_atomically(out / "cases.csv", cases_csv(rows));
  scenario::write_file_atomically(out / "cases.md", cases_markdown(rows, o.threads, o.overrides));
  console.line("results in " + (out / "cases.csv").string() + " and cases.md");
  // As mesosph run: 3 if a case went unstable, 1 if one failed otherwise, 0 if all completed.
  int code = kExitOk;
  for (const CaseRow& r : rows) {
    if (r.result.unstable) code = kExitUnstable;
    if (r.result.status.starts_with("failed") && code == kExitOk) code = kExitFailure;
  }
  set_exit_code(code);
}

}  // namespace

void register_bench_cases(CLI::App& bench) {
  auto options = std::make_shared<BenchCasesOptions>();
  CLI::App* sub = bench.add_subcommand(
      "cases",
      "Run collapse cases one after the other: cost (steps, particle-steps/s, RVE against SPH "
      "time) and deposit ([L], [H] against Lube 2005) in one table");
  sub->add_option("cases", options->cases,
                  "case files (default: every *-plane-strain.toml of --cases-dir)");
  sub->add_option("--cases-dir", options->cases_dir, "where the default cases are")
      ->capture_default_str();
  sub->add_option("--out", options->out_dir, "output directory (cases.csv, cases.md)")
      ->capture_default_str();
  sub->add_option("--threads", options->threads, "OpenMP threads")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  sub->add_option("--set", options->overrides,
                  "override a value in every case, e.g. --set micro.orientations=24 (repeatable)");
  sub->callback([options] { run(*options); });
}

}  // namespace mesosph::app
