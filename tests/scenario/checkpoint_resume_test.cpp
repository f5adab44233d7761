// A run stopped at a checkpoint and continued from it in fresh objects ends bit for bit where the
// uninterrupted run ends: series rows, every particle field, every RVE's state and the lazy
// rule's counters. Also checks that taking checkpoints does not change the run at all.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "solver/material/rve_material.hpp"
#include "solver/scenario/binary_stream.hpp"
#include "solver/scenario/case_run.hpp"
#include "solver/scenario/checkpoint_error.hpp"
#include "solver/scenario/checkpoint_state.hpp"
#include "solver/scenario/meso_probes.hpp"
#include "solver/scenario/series_writer.hpp"

namespace mesosph::scenario {
namespace {

namespace fs = std::filesystem;
using Sections = std::map<std::string, std::string>;

template <int Dim>
struct Outcome {
  RunResult result;
  std::string series;
  std::vector<std::string> meso;  // meso/<label>.csv
  sph::ParticleSet<Dim> particles;
  std::string material;  // the material's encoded state: RVEs, deferred strain, counters
  std::uint64_t deferred_updates = 0;
  std::uint64_t block_waits = 0;
  int checkpoints = 0;
  Sections last;  // the last checkpoint's sections
};

struct Plan {
  double checkpoint_interval = 0.0;
  std::uint64_t stop_at_step = 0;  // ask for a stop at the first report at or after this step
  const Sections* resume = nullptr;
};

template <class V>
bool same_bits(const V& a, const V& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(typename V::value_type)) == 0;
}

template <int Dim>
void expect_same_particles(const sph::ParticleSet<Dim>& a, const sph::ParticleSet<Dim>& b) {
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.acceleration, b.acceleration));
  EXPECT_TRUE(same_bits(a.density, b.density));
  EXPECT_TRUE(same_bits(a.stress, b.stress));
  EXPECT_TRUE(same_bits(a.deformation_gradient, b.deformation_gradient));
  EXPECT_TRUE(same_bits(a.material_frame, b.material_frame));
  EXPECT_TRUE(same_bits(a.wall_normal_acceleration, b.wall_normal_acceleration));
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

template <int Dim>
Outcome<Dim> run(const CaseConfig& config, const fs::path& dir, const Plan& plan) {
  fs::create_directories(dir);
  auto built = build_scene<Dim>(config);
  sph::Simulation<Dim> sim(built.scene);
  SeriesWriter<Dim> series(dir / "series.csv", config.kind);
  std::vector<RunObserver<Dim>*> observers{&series};
  std::unique_ptr<MesoProbeRecorder<Dim>> probes;
  if (config.material.model == MaterialModel::rve) {
    probes = std::make_unique<MesoProbeRecorder<Dim>>(config, sim, dir / "meso");
    observers.push_back(probes.get());
  }
  Outcome<Dim> out;
  std::atomic<bool> stop{false};
  RunControl<Dim> control;
  control.checkpoint_interval = plan.checkpoint_interval;
  control.stop = &stop;
  control.checkpoint = [&](const sph::Simulation<Dim>& s, const RunLoopState& loop) {
    ++out.checkpoints;
    out.last.clear();
    out.last["simulation"] = encode_simulation(s);
    out.last["material"] = encode_material(*s.scene().material);
    out.last["run_loop"] = encode_loop_state(loop);
    for (auto* o : observers) {
      BinaryWriter w;
      o->save_state(w);
      out.last["observer/" + o->state_key()] = w.take();
    }
  };
  std::optional<RunLoopState> loop;
  if (plan.resume) {
    const Sections& s = *plan.resume;
    restore_simulation(sim, s.at("simulation"), "test");
    restore_material(*sim.mutable_scene().material, s.at("material"), "test");
    loop = decode_loop_state(s.at("run_loop"), "test");
    for (auto* o : observers) {
      BinaryReader r(s.at("observer/" + o->state_key()), "test", o->state_key());
      o->restore_state(r);
      r.finish();
    }
    control.resume = &*loop;
  }
  auto progress = [&](const RunProgress& p) {
    if (plan.stop_at_step > 0 && p.steps >= plan.stop_at_step) stop = true;
  };
  out.result = run_case<Dim>(config, sim, built, observers, progress, control);
  series.finish();
  if (probes) {
    probes->finish();
    for (const auto& label : config.probes.labels)
      out.meso.push_back(read_file(dir / "meso" / (label + ".csv")));
  }
  out.series = series.text();
  out.particles = sim.scene().particles;
  out.material = encode_material(*sim.scene().material);
  if (const auto* rve = dynamic_cast<const material::RveMaterial*>(sim.scene().material.get())) {
    out.deferred_updates = rve->deferred_updates();
    out.block_waits = rve->block_waits();
  }
  return out;
}

template <int Dim>
void expect_same_end(const Outcome<Dim>& a, const Outcome<Dim>& b) {
  EXPECT_EQ(a.result.status, b.result.status);
  EXPECT_EQ(a.result.steps, b.result.steps);
  EXPECT_EQ(a.result.settling_steps, b.result.settling_steps);
  EXPECT_EQ(a.result.settling_residual, b.result.settling_residual);
  EXPECT_EQ(a.result.time_to_rest, b.result.time_to_rest);
  EXPECT_EQ(a.result.failure_surface_angle_deg, b.result.failure_surface_angle_deg);
  EXPECT_EQ(a.result.final_metrics.front_x, b.result.final_metrics.front_x);
  EXPECT_EQ(a.series, b.series);
  EXPECT_EQ(a.meso, b.meso);
  EXPECT_TRUE(a.material == b.material) << "RVE states differ";
  EXPECT_EQ(a.deferred_updates, b.deferred_updates);
  EXPECT_EQ(a.block_waits, b.block_waits);
  expect_same_particles(a.particles, b.particles);
}

// A 3D-H collapse small enough for a unit test: 100 particles of 12 meso-structures, settling
// for 0.004 s, released for 0.02 s (about 5000 steps).
CaseConfig small_rve_case(std::vector<std::string> extra = {}) {
  std::vector<std::string> overrides{"micro.orientations=12", "case.end_time=0.02",
                                     "settling.duration=0.004", "output.interval=0.002",
                                     "probes.times=[0.0, 0.01]"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return read_case_file(fs::path(MESOSPH_CASES_DIR) / "collapse/cell500-plane-strain.toml",
                        overrides);
}

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("mesosph_resume_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(CheckpointResume, RveCollapseContinuesBitForBitFromSettlingAndFromTheFreeStage) {
  // Under the default rule, whose RVEs must bring back their void ratio (where meso-structures
  // are born), and under the paper's, whose stress-free RVEs and open blocks wait for contact.
  for (const bool papers_rule : {false, true}) {
    SCOPED_TRACE(papers_rule ? "paper" : "renew_at_void_ratio");
    const CaseConfig config =
        papers_rule ? small_rve_case({"micro.reactivation=\"paper\""}) : small_rve_case();
    const auto base = scratch("rve");
    const Outcome<2> whole = run<2>(config, base / "whole", {});
    ASSERT_EQ(whole.result.status, "completed");
    ASSERT_GT(whole.result.steps, 3000u);
    // The lazy rules are at work, so their deferred strains are part of what must come back:
    // the RVEs' and, under the paper's rule, those of their open blocks.
    EXPECT_GT(whole.deferred_updates, 0u);
    if (papers_rule) {
      EXPECT_GT(whole.block_waits, 0u);
    }

    // Step 320 is inside the settling stage, 2560 well after the release.
    ASSERT_GT(whole.result.settling_steps, 320u);
    ASSERT_LT(whole.result.settling_steps, 2560u);
    for (std::uint64_t stop_at : {320u, 2560u}) {
      SCOPED_TRACE(stop_at);
      const auto dir = base / std::to_string(stop_at);
      const Outcome<2> first = run<2>(config, dir, {0.0, stop_at, nullptr});
      ASSERT_TRUE(first.result.interrupted);
      ASSERT_EQ(first.checkpoints, 1);
      EXPECT_EQ(first.result.steps, stop_at);
      EXPECT_EQ(decode_loop_state(first.last.at("run_loop"), "test").stage,
                stop_at < whole.result.settling_steps ? RunStage::settling : RunStage::released);
      const Outcome<2> second = run<2>(config, dir, {0.0, 0, &first.last});
      expect_same_end(whole, second);
    }
    fs::remove_all(base);
  }
}

TEST(CheckpointResume, TakingCheckpointsDoesNotChangeTheRun) {
  const CaseConfig config = small_rve_case();
  const auto base = scratch("cadence");
  const Outcome<2> whole = run<2>(config, base / "whole", {});
  // Every 0.0013 s of simulated time: 18 checkpoints over 0.024 s, settling included.
  const Outcome<2> checkpointed = run<2>(config, base / "checkpointed", {0.0013, 0, nullptr});
  EXPECT_EQ(checkpointed.checkpoints, 18);
  expect_same_end(whole, checkpointed);
  // And continuing from the last of them reproduces the end again.
  const Outcome<2> resumed = run<2>(config, base / "checkpointed", {0.0013, 0, &checkpointed.last});
  EXPECT_EQ(resumed.checkpoints, 0);
  expect_same_end(whole, resumed);
  fs::remove_all(base);
}

TEST(CheckpointResume, JaumannFrameAndARemovedGateComeBack) {
  // The Jaumann rate tracks a frame per particle for the RVE; remove takes the gate out of the
  // scene at the release: both must be in the checkpoint.
  const CaseConfig config = small_rve_case({"sph.stress_rate=jaumann", "geometry.gate=remove"});
  const auto base = scratch("jaumann");
  const Outcome<2> whole = run<2>(config, base / "whole", {});
  const Outcome<2> first = run<2>(config, base / "part", {0.0, 1600, nullptr});
  ASSERT_TRUE(first.result.interrupted);
  const Outcome<2> second = run<2>(config, base / "part", {0.0, 0, &first.last});
  expect_same_end(whole, second);
  // The frames did turn: otherwise the test would not see a missing frame.
  double largest = 0.0;
  for (const auto& q : whole.particles.material_frame)
    largest = std::max(largest, (q - sph::Mat3::Identity()).cwiseAbs().maxCoeff());
  EXPECT_GT(largest, 1e-6);
  fs::remove_all(base);
}

// Bui et al.'s Drucker-Prager column, coarse: a material without state of its own, a no-slip
// floor, the gate removed at the release.
CaseConfig drucker_prager_case(std::vector<std::string> extra = {}) {
  std::vector<std::string> overrides{"sph.spacing=0.01", "case.end_time=0.1",
                                     "settling.duration=0.02", "output.interval=0.01"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return read_case_file(fs::path(MESOSPH_CASES_DIR) / "validation/bui2008.toml", overrides);
}

// Stopped half way and continued from the checkpoint, the run ends where the whole one does.
template <int Dim>
void expect_resume_from_half_way(const CaseConfig& config, const fs::path& base,
                                 const Outcome<Dim>& whole) {
  const std::uint64_t half = whole.result.steps / 2;
  const Outcome<Dim> first = run<Dim>(config, base / "part", {0.0, half, nullptr});
  ASSERT_TRUE(first.result.interrupted);
  const Outcome<Dim> second = run<Dim>(config, base / "part", {0.0, 0, &first.last});
  expect_same_end(whole, second);
}

TEST(CheckpointResume, DruckerPragerCollapse) {
  const CaseConfig config = drucker_prager_case();
  const auto base = scratch("dp");
  const Outcome<2> whole = run<2>(config, base / "whole", {});
  expect_resume_from_half_way(config, base, whole);
  fs::remove_all(base);
}

TEST(CheckpointResume, VerletCandidatesComeBack) {
  // With a Verlet skin the candidates of the last search serve the steps after the checkpoint:
  // the resumed run must rebuild them from the positions that search saw, not from its own.
  // The gate is removed at the release, so the walls stand still and the flowing column is
  // searched again every few tens of steps.
  const CaseConfig config = drucker_prager_case({"sph.neighbour_skin=0.1"});
  const auto base = scratch("verlet");
  const Outcome<2> whole = run<2>(config, base / "whole", {});
  expect_resume_from_half_way(config, base, whole);
  // And taking checkpoints along the way does not change the run either.
  const Outcome<2> checkpointed = run<2>(config, base / "checkpointed", {0.013, 0, nullptr});
  EXPECT_GT(checkpointed.checkpoints, 5);
  expect_same_end(whole, checkpointed);
  fs::remove_all(base);
}

TEST(CheckpointResume, RveSlabIn3D) {
  const CaseConfig config = read_case_file(
      fs::path(MESOSPH_CASES_DIR) / "collapse/cell500.toml",
      {"micro.orientations=12", "sph.spacing=0.0125", "case.end_time=0.004",
       "settling.duration=0.002", "output.interval=0.001", "probes.times=[0.0, 0.002]"});
  const auto base = scratch("3d");
  const Outcome<3> whole = run<3>(config, base / "whole", {});
  const Outcome<3> first = run<3>(config, base / "part", {0.0, 512, nullptr});
  ASSERT_TRUE(first.result.interrupted);
  const Outcome<3> second = run<3>(config, base / "part", {0.0, 0, &first.last});
  expect_same_end(whole, second);
  fs::remove_all(base);
}

TEST(CheckpointResume, RefusesTheStateOfAnotherScene) {
  const auto base = scratch("other");
  const Outcome<2> first = run<2>(small_rve_case(), base / "a", {0.0, 128, nullptr});
  const CaseConfig finer = small_rve_case({"sph.spacing=0.0125"});
  auto built = build_scene<2>(finer);
  sph::Simulation<2> sim(built.scene);
  try {
    restore_simulation(sim, first.last.at("simulation"), "a.ckpt");
    FAIL() << "restored 100 particles into a scene of 64";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("a.ckpt: section simulation: position has 100 entries"),
              std::string::npos)
        << e.what();
  }
  const CaseConfig more = small_rve_case({"micro.orientations=24"});
  auto other = build_scene<2>(more);
  try {
    restore_material(*other.scene.material, first.last.at("material"), "a.ckpt");
    FAIL() << "restored 12 meso-structures into RVEs of 24";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("meso-structures per RVE"), std::string::npos) << e.what();
  }
  fs::remove_all(base);
}

}  // namespace
}  // namespace mesosph::scenario
