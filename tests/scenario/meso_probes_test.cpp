// Meso probes: the Eq. 37 profiles of the tracked particles, checked on an isotropic state, where
// every meso-structure carries the same local stress and the profile is flat in phi.
#include "solver/scenario/meso_probes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/scenario/case_config.hpp"
#include "solver/scenario/scene_builder.hpp"

namespace mesosph::scenario {
namespace {

const char* kColumn = R"(
[case]
end_time = 0.01
[geometry]
column_length = 0.05
column_height = 0.05
tank_length = 0.2
[material]
model = "3d-h"
[micro]
orientations = 52
[initial_stress]
lateral_ratio = 1.0
[sph]
spacing = 0.01
[probes]
labels = ["A", "B"]
x = [0.045, 0.005]
y = [0.045, 0.005]
z = [0.0, 0.0]
times = [0.0]
)";

std::vector<std::vector<double>> read_rows(const std::filesystem::path& file, std::string& header) {
  std::ifstream in(file);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(MesoProbes, IsotropicStateGivesAFlatEq37ProfileCarryingThePressure) {
  const CaseConfig config = parse_case(kColumn, "probe.toml");
  BuiltScene<2> built = build_scene<2>(config);
  const double rho = built.scene.material->reference_density();
  sph::Simulation<2> sim(std::move(built.scene));
  const auto dir = std::filesystem::temp_directory_path() / "mesosph_meso_probe_test";
  std::filesystem::remove_all(dir);
  MesoProbeRecorder<2> recorder(config, sim, dir);
  ASSERT_EQ(recorder.particles().size(), 2u);
  recorder.on_step(sim);  // t = 0
  EXPECT_EQ(recorder.recorded_times(), 1u);
  recorder.finish();

  // A is the top-right particle (centre 0.045, 0.045: depth 0.005), B the bottom-left (0.045).
  const double depth[2] = {0.005, 0.045};
  const char* labels[2] = {"A", "B"};
  for (int k = 0; k < 2; ++k) {
    std::string header;
    const auto rows = read_rows(dir / (std::string(labels[k]) + ".csv"), header);
    EXPECT_EQ(header,
              "t,phi_deg,sigma_n_pa,sigma_t_pa,mean_sigma_n_pa,mean_sigma_t_pa,active_fraction");
    ASSERT_GE(rows.size(), 4u);
    const double p = rho * 9.81 * depth[k];
    for (const auto& r : rows) {
      ASSERT_EQ(r.size(), 7u);
      EXPECT_GE(r[1], 0.0);
      EXPECT_LE(r[1], 180.0);
      // Eq. 37 with omega = 1 / (8 pi^2): the theta-psi integral is half the mean.
      EXPECT_NEAR(r[2], 0.5 * r[4], 1e-8 * p);
      EXPECT_NEAR(r[3], 0.5 * r[5], 1e-8 * p);
      // Isotropic: flat in phi, and the local stresses average to the pressure.
      EXPECT_NEAR(r[4], rows[0][4], 1e-8 * p);
      EXPECT_NEAR((r[4] + 2.0 * r[5]) / 3.0, p, 1e-6 * p);
      EXPECT_DOUBLE_EQ(r[6], 1.0);
    }
    // The profile is mirrored about phi = 90 deg.
    EXPECT_NEAR(rows.front()[1] + rows.back()[1], 180.0, 1e-6);
  }
  std::ifstream probes(dir / "probes.csv");
  std::string line;
  std::getline(probes, line);
  EXPECT_EQ(line, "label,particle_id,x,y,z");
  std::getline(probes, line);
  EXPECT_EQ(line.rfind("A,24,0.045,0.045,", 0), 0u) << line;  // the last of the 5 x 5 lattice
  std::getline(probes, line);
  EXPECT_EQ(line.rfind("B,0,0.005,0.005,", 0), 0u) << line;
  std::filesystem::remove_all(dir);
}

TEST(MesoProbes, EachProbeTimeIsOnDiskOnceItIsRecorded) {
  std::string text = kColumn;
  text.replace(text.find("times = [0.0]"), 13, "times = [0.0, 1.0]");
  const CaseConfig config = parse_case(text, "probe.toml");
  BuiltScene<2> built = build_scene<2>(config);
  sph::Simulation<2> sim(std::move(built.scene));
  const auto dir = std::filesystem::temp_directory_path() / "mesosph_meso_probe_publish_test";
  std::filesystem::remove_all(dir);
  MesoProbeRecorder<2> recorder(config, sim, dir);
  recorder.on_step(sim);  // t = 0: the first of the two times, no finish()
  ASSERT_EQ(recorder.recorded_times(), 1u);
  for (const char* label : {"A", "B"}) {
    std::string header;
    const auto rows = read_rows(dir / (std::string(label) + ".csv"), header);
    EXPECT_EQ(header,
              "t,phi_deg,sigma_n_pa,sigma_t_pa,mean_sigma_n_pa,mean_sigma_t_pa,active_fraction");
    ASSERT_GE(rows.size(), 4u) << label;
    for (const auto& r : rows) EXPECT_EQ(r[0], 0.0) << label;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "probes.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mesosph::scenario
