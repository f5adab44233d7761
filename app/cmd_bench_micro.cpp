#include "app/cmd_bench_micro.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/command_status.hpp"
#include "app/exit_codes.hpp"
#include "app/micro_options.hpp"
#include "solver/micro/mesostructure.hpp"
#include "solver/micro/rve.hpp"
#include "solver/scenario/atomic_write.hpp"

namespace mesosph::app {
namespace {

// Machine floor used for the ratios (notes/meso-kernel-cost.md: 2 Zen 5 cores, AVX-512 FMA).
constexpr double peak_flops_per_core = 166e9;     // double, FMA = 2 flops
constexpr double triad_bytes_per_s_1core = 38e9;  // stream triad, one core
constexpr double triad_bytes_per_s_2cores = 72e9;

// Static counts of one meso-structure update with assembly (one sub-step), from the vectorised
// loop of mesostructure_kernel.cpp (objdump of the AVX-512 loop body, divided by the 8 lanes;
// FMA counted as 2 flops, division as 1; masked blends and compares not counted).
// 252 zmm FP instructions in the loop of advance_all<true, true, true, false>: 104 mul,
// 100 FMA, 40 add/sub, 2 div, 6 min (plus 116 register moves, compares and blends).
constexpr double flops_per_update = 352.0;
constexpr double mutable_state_bytes = 13 * 8;  // RveState fields per meso-structure
constexpr double shared_static_bytes = 19 * 8;  // 18 frame products + weight (shared, in L2)
constexpr double dram_bytes_per_update = 2 * mutable_state_bytes;  // read + write back

struct BenchMicroOptions {
  std::string out_dir = "out/bench";
  int orientations = 500;
  double state_megabytes = 300.0;
  int repeats = 11;
  double water_content = 0.0;  // > 0: the capillary bridges' virial is timed with the kernel
  micro::Reactivation reactivation = micro::Reactivation::renew_at_void_ratio;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Many particles' RVEs, each advanced by one sub-step with its own strain increment.
struct Population {
  std::vector<micro::RveState> states;
  std::vector<std::array<double, 6>> increments;
  long mesostructures = 0;
};

Population make_population(const micro::RveModel& model, const BenchMicroOptions& o) {
  // A realistic mix of elastic, sliding and open hexagons: random deviatoric loading with mean
  // reversion on a few seed RVEs (as in the kernel probe), then copied into every particle.
  std::mt19937_64 generator(12345);
  std::normal_distribution<double> normal(0.0, 1.0);
  constexpr int seeds = 8;
  std::vector<micro::RveState> seeded;
  for (int s = 0; s < seeds; ++s) {
    micro::RveState state = model.isotropic_state(1e5);
    Eigen::Matrix3d accumulated = Eigen::Matrix3d::Zero();
    for (int step = 0; step < 400; ++step) {
      Eigen::Matrix3d d;
      for (int i = 0; i < 3; ++i) {
        for (int j = i; j < 3; ++j) d(i, j) = d(j, i) = normal(generator);
      }
      d -= d.trace() / 3.0 * Eigen::Matrix3d::Identity();
      d *= 1e-5 / d.norm();
      d -= 0.01 * accumulated;
      accumulated += d;
      model.update(state, d);
    }
    seeded.push_back(std::move(state));
  }
  Population p;
  const double bytes_per_rve = mutable_state_bytes * model.orientations().stride();
  const long particles = std::max(2L, std::lround(o.state_megabytes * 1e6 / bytes_per_rve));
  p.states.reserve(static_cast<std::size_t>(particles));
  for (long i = 0; i < particles; ++i) {
    p.states.push_back(seeded[static_cast<std::size_t>(i % seeds)]);
    std::array<double, 6> e{};
    for (double& x : e) x = 2e-6 * normal(generator);
    p.increments.push_back(e);
  }
  p.mesostructures = particles * model.orientations().size();
  return p;
}

// One timed pass: every particle one sub-step with stress assembly. Returns seconds.
double pass(const micro::RveModel& model, Population& p, int threads, double sign) {
  const micro::OrientationSet& set = model.orientations();
  const micro::MesoConstants& constants = model.constants();
  const long n = static_cast<long>(p.states.size());
  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long i = 0; i < n; ++i) {
    std::array<double, 6> e = p.increments[static_cast<std::size_t>(i)];
    for (double& x : e) x *= sign;  // alternate signs: the population does not drift
    micro::MesoSums sums;
    micro::RveState& state = p.states[static_cast<std::size_t>(i)];
    micro::advance_mesostructures(set, state.fields.data(), state.stride, e, constants, &sums);
    model.add_capillary_virial(state, sums);
    state.stress_compression[0] = sums.virial[0] / sums.volume;  // keep the sums alive
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run(const BenchMicroOptions& o) {
  if (o.orientations < 50 || o.orientations > 10000) {
    std::cerr << "mesosph bench micro: --orientations = " << o.orientations
              << " is out of range: allowed [50, 10000]\n";
    set_exit_code(kExitBadInput);
    return;
  }
  // Down to 0.1 MB so that the state of all particles fits in one core's L2 (1 MB): the
  // in-cache figure separates the kernel's own cost from the memory traffic.
  if (!(o.state_megabytes >= 0.1 && o.state_megabytes <= 4000.0)) {
    std::cerr << "mesosph bench micro: --state-mb = " << o.state_megabytes
              << " is out of range: allowed [0.1, 4000]\n";
    set_exit_code(kExitBadInput);
    return;
  }
  if (o.repeats < 3 || o.repeats > 1000) {
    std::cerr << "mesosph bench micro: --repeats = " << o.repeats
              << " is out of range: allowed [3, 1000]\n";
    set_exit_code(kExitBadInput);
    return;
  }
  if (!(o.water_content >= 0.0 && o.water_content <= 0.5)) {
    std::cerr << "mesosph bench micro: --water-content = " << o.water_content
              << " is out of range: allowed [0, 0.5]\n";
    set_exit_code(kExitBadInput);
    return;
  }
  try {
    auto set = std::make_shared<const micro::OrientationSet>(
        micro::OrientationSet::quadrature(o.orientations, 1));
    micro::MicroParameters parameters;
    parameters.reactivation = o.reactivation;
    parameters.water_content = o.water_content;
    const micro::RveModel model(parameters, set);
    Population population = make_population(model, o);
    const double updates = static_cast<double>(population.mesostructures);
    const int max_threads = std::max(1, std::min(2, omp_get_num_procs()));
    double ns[3] = {0.0, 0.0, 0.0};
    double spread[3][2] = {};
    for (int threads = 1; threads <= 2; ++threads) {
      const int used = std::min(threads, max_threads);
      double sign = 1.0;
      for (int warm = 0; warm < 2; ++warm, sign = -sign) pass(model, population, used, sign);
      std::vector<double> samples;
      for (int r = 0; r < o.repeats; ++r, sign = -sign) {
        samples.push_back(pass(model, population, used, sign) / updates * 1e9);
      }
      ns[threads] = median(samples);
      spread[threads][0] = *std::min_element(samples.begin(), samples.end());
      spread[threads][1] = *std::max_element(samples.begin(), samples.end());
    }
    const double compute_floor_ns = flops_per_update / peak_flops_per_core * 1e9;
    const double memory_floor_1_ns = dram_bytes_per_update / triad_bytes_per_s_1core * 1e9;
    const double memory_floor_2_ns = dram_bytes_per_update / triad_bytes_per_s_2cores * 1e9;
    const double floor_1 = std::max(compute_floor_ns, memory_floor_1_ns);
    const double floor_2 = std::max(0.5 * compute_floor_ns, memory_floor_2_ns);
    std::ostringstream json;
    json << std::setprecision(6);
    json << "{\n"
         << "  \"what\": \"one sub-step per meso-structure: localisation (Eq. 7), hexagons A and B "
            "(elastic predictor, Coulomb test, plastic corrector, opening), Love-Weber, volume, "
            "stress accumulation, and with water the capillary bridges (Eqs. 33-34); many "
            "particles' RVEs, state out of cache\",\n"
         << "  \"reactivation\": \"" << micro::to_string(o.reactivation) << "\",\n"
         << "  \"water_content\": " << o.water_content << ",\n"
         << "  \"orientations_per_particle\": " << set->size() << ",\n"
         << "  \"particles\": " << population.states.size() << ",\n"
         << "  \"state_megabytes\": " << updates * mutable_state_bytes / 1e6 << ",\n"
         << "  \"repeats\": " << o.repeats << ",\n"
         << "  \"threads_available\": " << max_threads << ",\n"
         << "  \"ns_per_mesostructure_update_1thread\": " << ns[1] << ",\n"
         << "  \"ns_per_mesostructure_update_1thread_min_max\": [" << spread[1][0] << ", "
         << spread[1][1] << "],\n"
         << "  \"ns_per_mesostructure_update_2threads\": " << ns[2] << ",\n"
         << "  \"ns_per_mesostructure_update_2threads_min_max\": [" << spread[2][0] << ", "
         << spread[2][1] << "],\n"
         << "  \"ns_per_mesostructure_update_per_core_2threads\": " << 2.0 * ns[2] << ",\n"
         << "  \"bytes_per_mesostructure\": " << mutable_state_bytes << ",\n"
         << "  \"shared_static_bytes_per_orientation\": " << shared_static_bytes << ",\n"
         << "  \"dram_bytes_per_update\": " << dram_bytes_per_update << ",\n"
         << "  \"flops_per_update\": " << flops_per_update << ",\n"
         << "  \"gflops_1thread\": " << flops_per_update / ns[1] << ",\n"
         << "  \"gbytes_per_s_1thread\": " << dram_bytes_per_update / ns[1] << ",\n"
         << "  \"gbytes_per_s_2threads\": " << dram_bytes_per_update / ns[2] << ",\n"
         << "  \"floor_compute_ns_1core\": " << compute_floor_ns << ",\n"
         << "  \"floor_memory_ns_1core\": " << memory_floor_1_ns << ",\n"
         << "  \"floor_memory_ns_2cores\": " << memory_floor_2_ns << ",\n"
         << "  \"ratio_to_floor_1thread\": " << ns[1] / floor_1 << ",\n"
         << "  \"ratio_to_floor_2threads\": " << ns[2] / floor_2 << ",\n"
         << "  \"machine_floor\": \"166 GFLOP/s per core (AVX-512 FMA), stream triad 38 GB/s "
            "(1 core), 72 GB/s (2 cores)\"\n"
         << "}\n";
    const std::filesystem::path dir(o.out_dir);
    std::filesystem::create_directories(dir);
    scenario::write_file_atomically(dir / "micro.json", json.str());
    std::printf(
        "bench micro: %zu particles x %d orientations (%.0f MB), w_c %g: %.2f ns/update 1 "
        "thread, %.2f ns/update 2 threads (%.2f per core); floor of the dry kernel %.2f / %.2f ns "
        "-> %s\n",
        population.states.size(), set->size(), updates * mutable_state_bytes / 1e6, o.water_content,
        ns[1], ns[2], 2.0 * ns[2], floor_1, floor_2, (dir / "micro.json").string().c_str());
    set_exit_code(kExitOk);
  } catch (const std::exception& error) {
    std::cerr << "mesosph bench micro: " << error.what() << '\n';
    set_exit_code(kExitFailure);
  }
}

}  // namespace

void register_bench_micro(CLI::App& bench) {
  auto options = std::make_shared<BenchMicroOptions>();
  CLI::App* sub = bench.add_subcommand(
      "micro", "Cost of one 3D-H meso-structure update, state out of cache, 1 and 2 threads");
  sub->add_option("--out", options->out_dir, "output directory (micro.json)")
      ->capture_default_str();
  sub->add_option("--orientations", options->orientations, "meso-structures per particle")
      ->capture_default_str();
  sub->add_option("--state-mb", options->state_megabytes, "total RVE state (MB)")
      ->capture_default_str();
  sub->add_option("--repeats", options->repeats, "timed passes (median reported)")
      ->capture_default_str();
  sub->add_option("--water-content", options->water_content,
                  "w_c of the RVEs; above 0 the capillary bridges are timed too")
      ->capture_default_str();
  add_reactivation_option(sub, &options->reactivation);
  sub->callback([options] { run(*options); });
}

}  // namespace mesosph::app
