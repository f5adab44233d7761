// `mesosph meso` on a synthetic run: three pictures, a panel per particle with a curve per probe
// time in its own colour, the probes marked on the column map, and bad input named with nothing
// written.
#include "viz/meso_plots.hpp"

#include <gtest/gtest.h>
#include <vtkPolyData.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "png_image.hpp"
#include "synthetic_output.hpp"
#include "viz/initial_column.hpp"
#include "viz/input_error.hpp"
#include "viz/meso_probes.hpp"
#include "viz/particle_series.hpp"
#include "viz/polar_plot.hpp"
#include "viz/probe_map.hpp"
#include "viz/scene_file.hpp"

namespace mesosph::viz {
namespace {

namespace fs = std::filesystem;
using testing::Colour;
using testing::colour_distance;
using testing::read_png;

int pixels_of(const testing::PngImage& image, const Rgb& rgb, int x0, int x1, int y0, int y1) {
  int count = 0;
  const Colour wanted{rgb[0], rgb[1], rgb[2]};
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x)
      count += colour_distance(image.at(x, y), wanted) <= 30 ? 1 : 0;
  return count;
}

// The probe map of the synthetic run: a red cross on each probe's starting point, grey
// particles elsewhere (a lattice point away from every probe).
void expect_crosses_on_grey_particles(const testing::PngImage& map, vtkPolyData* column,
                                      const SceneDescription& scene,
                                      const std::vector<ProbeParticle>& probes, double spacing) {
  const FrameView view = probe_map_view(column, scene, probes, map.width, map.height);
  for (const ProbeParticle& probe : probes) {
    const auto p = view.to_pixel(probe.x, probe.y);
    EXPECT_LE(colour_distance(map.at(static_cast<int>(p[0]), static_cast<int>(p[1])), {220, 0, 0}),
              30)
        << "cross of " << probe.label;
  }
  const auto between = view.to_pixel(5.5 * spacing, 8.5 * spacing);
  EXPECT_LE(colour_distance(map.at(static_cast<int>(between[0]), static_cast<int>(between[1])),
                            {175, 175, 175}),
            12)
      << "a grey particle";
}

TEST(MesoPlots, PanelsPerParticleCurvesPerTimeAndTheProbeMap) {
  testing::SyntheticRun run;
  run.dir = testing::scratch_directory("meso");
  write_synthetic_run(run);
  testing::SyntheticMeso meso;
  // Grows with time, so that every time's curve has its own radius.
  meso.sigma_n_pa = [](int, double t, double) { return -(20e3 + 400e3 * t); };
  write_synthetic_meso(run, meso);
  constexpr int kWidth = 1050, kHeight = 770;
  const MesoPlotSummary s = write_meso_plots(run.dir, kWidth, kHeight);
  EXPECT_EQ(s.probes, 6u);
  EXPECT_EQ(s.times, 3u);
  ASSERT_EQ(s.files.size(), 3u);
  EXPECT_EQ(s.files[0], run.dir / "meso" / "sigma_n.png");
  EXPECT_EQ(s.files[1], run.dir / "meso" / "sigma_t.png");
  EXPECT_EQ(s.files[2], run.dir / "meso" / "probes.png");

  // Every panel of sigma_n shows all three times' colours.
  PolarFigure layout_only;
  for (int k = 0; k < 6; ++k) layout_only.panels.push_back({"", {}});
  const auto frames = polar_layout(layout_only, kWidth, kHeight);
  const auto sigma_n = read_png(s.files[0]);
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& f = frames[k];
    const int x0 = static_cast<int>(f.centre_x - f.radius),
              x1 = static_cast<int>(f.centre_x + f.radius);
    const int y0 = static_cast<int>(f.centre_y - f.radius),
              y1 = static_cast<int>(f.centre_y + f.radius);
    for (std::size_t t = 0; t < 3; ++t)
      EXPECT_GT(pixels_of(sigma_n, curve_colour(t, 3), x0, x1, y0, y1), 40)
          << "panel " << k << ", time " << t;
  }

  const auto map = read_png(s.files[2]);
  const SceneDescription scene = read_scene_file(run.dir / "scene.json");
  const auto column = read_vtp_frame(read_pvd_file(run.dir / "particles.pvd").front().file, {});
  const auto probes = read_probes(run.dir / "meso");
  expect_crosses_on_grey_particles(map, column, scene, probes, run.spacing);
  fs::remove_all(run.dir);
}

// A run with output.particles = false has no particles.pvd: the map takes the starting lattice
// from scene.json, the same points the first frame holds.
TEST(MesoPlots, TheProbeMapOfARunWithoutParticleFilesShowsTheStartingLattice) {
  testing::SyntheticRun run;
  run.dir = testing::scratch_directory("meso_no_pvd");
  write_synthetic_run(run);
  write_synthetic_meso(run);
  const SceneDescription scene = read_scene_file(run.dir / "scene.json");
  const auto first_frame =
      read_vtp_frame(read_pvd_file(run.dir / "particles.pvd").front().file, {});
  const auto rebuilt = initial_column(scene);
  ASSERT_EQ(rebuilt->GetNumberOfPoints(), first_frame->GetNumberOfPoints());
  for (vtkIdType i = 0; i < rebuilt->GetNumberOfPoints(); ++i) {
    double a[3], b[3];
    rebuilt->GetPoint(i, a);
    first_frame->GetPoint(i, b);
    EXPECT_NEAR(a[0], b[0], 1e-12) << "particle " << i;
    EXPECT_NEAR(a[1], b[1], 1e-12) << "particle " << i;
  }

  // The particle files lie beside scene.json; they are listed first, then removed.
  std::vector<fs::path> particle_files;
  for (const auto& entry : fs::directory_iterator(run.dir))
    if (entry.path().extension() == ".pvd" || entry.path().extension() == ".vtp")
      particle_files.push_back(entry.path());
  ASSERT_FALSE(particle_files.empty());
  for (const fs::path& file : particle_files) fs::remove(file);
  ASSERT_FALSE(fs::exists(run.dir / "particles.pvd"));
  const MesoPlotSummary s = write_meso_plots(run.dir, 600, 440);
  ASSERT_EQ(s.files.size(), 3u);
  const auto map = read_png(s.files[2]);
  const auto probes = read_probes(run.dir / "meso");
  expect_crosses_on_grey_particles(map, rebuilt, scene, probes, run.spacing);
  fs::remove_all(run.dir);
}

std::string input_error_of(const fs::path& dir) {
  try {
    write_meso_plots(dir, 600, 440);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no InputError";
}

TEST(MesoPlots, BadInputIsNamedAndNothingIsWritten) {
  testing::SyntheticRun run;
  run.dir = testing::scratch_directory("meso_bad");
  write_synthetic_run(run);
  write_synthetic_meso(run);
  const fs::path meso = run.dir / "meso";

  fs::remove(meso / "C.csv");
  std::string message = input_error_of(run.dir);
  EXPECT_NE(message.find("C.csv"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(meso / "sigma_n.png"));
  EXPECT_FALSE(fs::exists(meso / "probes.png"));

  write_synthetic_meso(run);
  std::ofstream(meso / "B.csv") << "t,phi_deg,sigma_t_pa\n0,0,1\n0,180,1\n";
  message = input_error_of(run.dir);
  EXPECT_NE(message.find("B.csv"), std::string::npos) << message;
  EXPECT_NE(message.find("'sigma_n_pa'"), std::string::npos) << message;

  write_synthetic_meso(run);
  std::ofstream(meso / "A.csv") << "t,phi_deg,sigma_n_pa,sigma_t_pa\n0,0,1,1\n0,190,x,1\n";
  message = input_error_of(run.dir);
  EXPECT_NE(message.find("A.csv: line 3"), std::string::npos) << message;

  fs::remove(meso / "probes.csv");
  message = input_error_of(run.dir);
  EXPECT_NE(message.find("probes.csv"), std::string::npos) << message;

  fs::remove_all(meso);
  message = input_error_of(run.dir);
  EXPECT_NE(message.find("meso"), std::string::npos) << message;
  fs::remove_all(run.dir);
}

}  // namespace
}  // namespace mesosph::viz
