// The paper's comparison figures drawn from small synthetic run directories and read back: points
// and law lines where their values put them, one colour per run, the phase lines, a shared colour
// range across the velocity panels, and errors that name the file with nothing written.
#include "viz/paper_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "png_image.hpp"
#include "synthetic_output.hpp"
#include "viz/colour_map.hpp"
#include "viz/deposit_profile.hpp"
#include "viz/input_error.hpp"
#include "viz/particle_series.hpp"
#include "viz/polar_plot.hpp"

namespace mesosph::viz {
namespace {

namespace fs = std::filesystem;
using testing::Colour;
using testing::colour_distance;
using testing::PngImage;
using testing::read_png;
using testing::SyntheticRun;

const fs::path kLaws = fs::path(MESOSPH_REFERENCE_DIR) / "lube2005_runout_height_laws.csv";

Colour colour(const std::array<unsigned char, 3>& rgb) {
  return {rgb[0], rgb[1], rgb[2]};
}

// The deposit's front at 3/4 of the farthest particle's [L].
constexpr double kFrontShare = 0.75;

void write_summary(const fs::path& dir, const std::string& name, double l_norm, double h_norm) {
  std::ofstream out(dir / "summary.json");
  out << "{\n  \"case\": \"" << name << "\",\n  \"dimension\": 2,\n  \"particles\": 256,\n"
      << "  \"L_norm\": " << l_norm << ",\n  \"L_bulk_norm\": " << kFrontShare * l_norm
      << ",\n  \"H_norm\": " << h_norm << ",\n"
      << "  \"time_to_rest_s\": -1,\n  \"timings\": {\"interactions_s\": 1.5}\n}\n";
}

// series.csv with mesosph's header; [L] = slope * [t] at the farthest particle, kFrontShare of
// it at the deposit's front.
void write_series(const fs::path& dir, double slope) {
  std::ofstream out(dir / "series.csv");
  out << "t,t_norm,front_x,height,L_norm,H_norm,kinetic_energy,active_fraction,step,dt,"
         "closest_pair,bulk_front_x,L_bulk_norm\n";
  for (int k = 0; k <= 50; ++k) {
    const double t_norm = 0.1 * k;
    out << 0.01 * k << ',' << t_norm << ",0.1,0.1," << slope * t_norm << ",1,0,1," << k
        << ",1e-6,1,0.1," << kFrontShare * slope * t_norm << "\n";
  }
}

// A synthetic run of columns x rows particles (spacing 0.00625 m) with summary.json and
// series.csv.
SyntheticRun finished_run(const std::string& name, int columns, int rows, double l_norm,
                          double h_norm) {
  SyntheticRun run;
  run.dir = testing::scratch_directory("figure_" + name);
  run.columns = columns;
  run.rows = rows;
  write_synthetic_run(run);
  write_summary(run.dir, name, l_norm, h_norm);
  write_series(run.dir, l_norm / 5.0);
  return run;
}

// Whether a pixel within `radius` of the continuous point p has colour c (within tolerance).
bool colour_near(const PngImage& image, std::array<double, 2> p, const Colour& c, int radius = 3,
                 int tolerance = 40) {
  const int x0 = static_cast<int>(std::floor(p[0])), y0 = static_cast<int>(std::floor(p[1]));
  for (int y = y0 - radius; y <= y0 + radius; ++y)
    for (int x = x0 - radius; x <= x0 + radius; ++x)
      if (x >= 0 && y >= 0 && x < image.width && y < image.height &&
          colour_distance(image.at(x, y), c) <= tolerance)
        return true;
  return false;
}

// Pixels of colour c in columns [x_min, x_max) and rows [y_min, y_max) (-1: to the edge).
int count_colour(const PngImage& image, const Colour& c, int tolerance, int x_min = 0,
                 int x_max = -1, int y_min = 0, int y_max = -1) {
  if (x_max < 0) x_max = image.width;
  if (y_max < 0) y_max = image.height;
  int n = 0;
  for (int y = y_min; y < y_max; ++y)
    for (int x = x_min; x < x_max; ++x) n += colour_distance(image.at(x, y), c) <= tolerance;
  return n;
}

FigureRequest request_for(int number, const std::vector<SyntheticRun>& runs, const fs::path& out) {
  FigureRequest request;
  request.number = number;
  for (const auto& run : runs) request.dirs.push_back(run.dir);
  request.out = out;
  request.power_laws = kLaws;
  return request;
}

TEST(DepositProfile, TopOfTheHighestParticlePerBin) {
  SyntheticRun run;
  run.dir = testing::scratch_directory("profile");
  run.columns = 4;
  run.rows = 3;
  run.spacing = 1.0;
  run.times = {0.0};
  write_synthetic_run(run);
  const auto frame = read_vtp_frame(read_pvd_file(run.dir / "particles.pvd").front().file, {});
  const SurfaceProfile profile = free_surface_profile(frame, 1.0);
  EXPECT_EQ(profile.x, (std::vector<double>{0.0, 0.5, 1.5, 2.5, 3.5, 4.0, 4.0}));
  EXPECT_EQ(profile.y, (std::vector<double>{3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 0.0}));
  fs::remove_all(run.dir);
}

TEST(PaperFigures, AspectRatioPutsRunsAndLubeLawsWhereTheirValuesAre) {
  const auto tall = finished_run("tall", 16, 16, 2.0, 0.9);  // a = 1
  const auto flat = finished_run("flat", 16, 8, 0.8, 0.45);  // a = 0.5
  const fs::path out = tall.dir / "fig16.png";
  const FigureSummary s = write_paper_figure(request_for(16, {tall, flat}, out));
  ASSERT_EQ(s.plot_areas.size(), 2u);
  const PngImage image = read_png(out);
  EXPECT_EQ(image.width, 1600);
  EXPECT_EQ(image.height, 700);

  const Colour red{214, 39, 40}, pale{240, 160, 160}, black{0, 0, 0};
  const ChartPlotArea& l = s.plot_areas[0];
  const ChartPlotArea& h = s.plot_areas[1];
  EXPECT_LT(l.right, h.left) << "panels side by side";
  // [L] at the deposit's front in red, the farthest particle's pale.
  EXPECT_TRUE(colour_near(image, l.to_pixel(1.0, kFrontShare * 2.0), red));
  EXPECT_TRUE(colour_near(image, l.to_pixel(0.5, kFrontShare * 0.8), red));
  EXPECT_TRUE(colour_near(image, l.to_pixel(1.0, 2.0), pale));
  EXPECT_FALSE(colour_near(image, l.to_pixel(1.0, 2.0), red, 2));
  EXPECT_TRUE(colour_near(image, h.to_pixel(1.0, 0.9), red));
  EXPECT_TRUE(colour_near(image, h.to_pixel(0.5, 0.45), red));
  EXPECT_FALSE(colour_near(image, l.to_pixel(1.0, 0.9), red, 2)) << "no [H] point in the [L] panel";
  // Lube: [L] = 1.2 a below a = 1.8, 1.9 a^(2/3) from 2.8; [H] = a below 1.15, a^0.4 above.
  EXPECT_TRUE(colour_near(image, l.to_pixel(1.2, 1.44), black, 2, 60));
  EXPECT_TRUE(colour_near(image, l.to_pixel(3.5, 1.9 * std::pow(3.5, 0.6667)), black, 2, 60));
  EXPECT_TRUE(colour_near(image, h.to_pixel(0.6, 0.6), black, 2, 60));
  EXPECT_TRUE(colour_near(image, h.to_pixel(3.0, std::pow(3.0, 0.4)), black, 2, 60));
  // No law between a = 1.8 and 2.8: the column at a = 2.3 holds no dark pixel inside the plot.
  const int x = static_cast<int>(l.to_pixel(2.3, 0.0)[0]);
  int dark = 0;
  // (Below the legend, in the top right corner.)
  for (int y = static_cast<int>(l.bottom) + 3;
       y < static_cast<int>(l.bottom + 0.75 * (l.top - l.bottom)); ++y)
    dark += colour_distance(image.at(x, y), black) <= 100;
  EXPECT_EQ(dark, 0);
  fs::remove_all(tall.dir);
  fs::remove_all(flat.dir);
}

TEST(PaperFigures, SpreadingDrawsEachRunAndThePhaseLines) {
  const auto one = finished_run("one", 16, 16, 2.0, 0.9);
  const auto two = finished_run("two", 16, 8, 1.0, 0.45);
  const fs::path out = one.dir / "fig17.png";
  const FigureSummary s = write_paper_figure(request_for(17, {one, two}, out));
  const PngImage image = read_png(out);
  const ChartPlotArea& area = s.plot_areas.at(0);
  // The runs' lines: [L] = 0.4 [t] and 0.2 [t] at the farthest particle (dashed), 3/4 of that at
  // the deposit's front (solid).
  EXPECT_TRUE(colour_near(image, area.to_pixel(4.0, 0.75 * 1.6), colour(curve_colour(0, 2))));
  EXPECT_TRUE(colour_near(image, area.to_pixel(4.0, 0.75 * 0.8), colour(curve_colour(1, 2))));
  int dashed = 0;  // pixels of the first run's colour along its dashed line
  for (double t = 3.0; t < 4.5; t += 0.05)
    dashed += colour_near(image, area.to_pixel(t, 0.4 * t), colour(curve_colour(0, 2)), 1);
  EXPECT_GT(dashed, 5);
  EXPECT_LT(dashed, 30);
  // Dotted lines at [t] = 1, 2, 3 from bottom to top: grey on a good part of their column.
  const int bottom = static_cast<int>(area.bottom) + 2, top = static_cast<int>(area.top) - 2;
  const int height = top - bottom;
  for (const double phase : {1.0, 2.0, 3.0}) {
    const int x = static_cast<int>(area.to_pixel(phase, 0.0)[0]);
    const int grey = count_colour(image, {70, 70, 70}, 60, x - 1, x + 2, bottom, top);
    EXPECT_GT(grey, height / 10) << "[t] = " << phase;
  }
  const int x = static_cast<int>(area.to_pixel(1.5, 0.0)[0]);
  EXPECT_LT(count_colour(image, {70, 70, 70}, 60, x - 1, x + 2, bottom, top), height / 40)
      << "none between";
  fs::remove_all(one.dir);
  fs::remove_all(two.dir);
}

// SVG and PDF through GL2PS on the OSMesa context: vector lines, a complete file.
TEST(PaperFigures, ChartsAsSvgAndPdf) {
  const auto run = finished_run("vector", 16, 16, 2.0, 0.9);
  for (const char* name : {"fig17.svg", "fig17.pdf"}) {
    FigureRequest request = request_for(17, {run}, run.dir / name);
    request.width = 600;
    request.height = 400;
    write_paper_figure(request);
    std::ifstream in(request.out, std::ios::binary);
    const std::string text(std::istreambuf_iterator<char>(in), {});
    if (request.out.extension() == ".svg") {
      EXPECT_EQ(text.rfind("<?xml", 0), 0u);
      EXPECT_NE(text.find("<polyline"), std::string::npos);
      EXPECT_NE(text.find("</svg>"), std::string::npos);
    } else {
      EXPECT_EQ(text.rfind("%PDF", 0), 0u);
      EXPECT_NE(text.find("%%EOF"), std::string::npos);
    }
  }
  EXPECT_THROW(write_paper_figure(request_for(17, {run}, run.dir / "fig17.eps")),
               std::invalid_argument);
  fs::remove_all(run.dir);
}

TEST(PaperFigures, DepositProfilesOneColourPerRunOverTheDashedColumn) {
  const auto fine = finished_run("fine", 16, 16, 0.0, 1.0);  // profile at y / Li = 1
  const auto low = finished_run("low", 16, 8, 0.0, 0.5);     // at y / Li = 0.5
  // The fine run's column started 1.5 Li high, so its dashed outline shows above the deposit.
  std::string scene;
  {
    std::ifstream in(fine.dir / "scene.json");
    scene.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string height = "\"column_height_m\": 0.1,";
  ASSERT_NE(scene.find(height), std::string::npos) << scene;
  scene.replace(scene.find(height), height.size(), "\"column_height_m\": 0.15,");
  std::ofstream(fine.dir / "scene.json") << scene;

  const fs::path out = fine.dir / "fig15.png";
  const FigureSummary s = write_paper_figure(request_for(15, {fine, low}, out));
  const PngImage image = read_png(out);
  const ChartPlotArea& area = s.plot_areas.at(0);
  const Colour first = colour(curve_colour(0, 2)), second = colour(curve_colour(1, 2));
  EXPECT_TRUE(colour_near(image, area.to_pixel(0.5, 1.0), first, 2, 30));
  EXPECT_TRUE(colour_near(image, area.to_pixel(0.5, 0.5), second, 2, 30));
  EXPECT_FALSE(colour_near(image, area.to_pixel(0.5, 0.5), first, 2, 30));
  EXPECT_FALSE(colour_near(image, area.to_pixel(0.5, 0.75), first, 2, 30));
  EXPECT_GT(count_colour(image, first, 30), 200);
  EXPECT_GT(count_colour(image, second, 30), 200);
  int dashes = 0;
  for (const double x : {0.2, 0.35, 0.5, 0.65, 0.8})
    dashes += colour_near(image, area.to_pixel(x, 1.5), {110, 110, 110}, 6, 40);
  EXPECT_GE(dashes, 3) << "the initial column's top, dashed";
  fs::remove_all(fine.dir);
  fs::remove_all(low.dir);
}

TEST(PaperFigures, VelocityGridSharesOneColourRange) {
  SyntheticRun slow, fast;
  slow.dir = testing::scratch_directory("figure_slow");
  fast.dir = testing::scratch_directory("figure_fast");
  testing::SyntheticFields slow_fields, fast_fields;
  slow_fields.speed_x = [](int, const testing::SyntheticParticle&) { return 1.0; };
  fast_fields.speed_x = [](int, const testing::SyntheticParticle&) { return 2.0; };
  write_synthetic_run(slow, slow_fields);
  write_synthetic_run(fast, fast_fields);
  FigureRequest request = request_for(18, {slow, fast}, slow.dir / "fig18.png");
  request.times = {0.05, 0.1};
  request.width = 808;
  request.height = 458;
  write_paper_figure(request);
  const PngImage image = read_png(request.out);
  ASSERT_EQ(image.width, 808);
  ASSERT_EQ(image.height, 458);
  // Panels of 400 x 225 with an 8-pixel white gutter between them.
  EXPECT_EQ(count_colour(image, {255, 255, 255}, 0, 401, 407), 6 * 458);
  // One range 0 ... 2 m/s: the slow run in the middle colour, the fast one at the top colour.
  const Colour middle = colour(colour_of_value(1.0, 0.0, 2.0));
  const Colour top = colour(colour_of_value(2.0, 0.0, 2.0));
  // (Left of the colour bars, which show every colour.)
  EXPECT_GT(count_colour(image, middle, 12, 0, 320), 200);
  EXPECT_LT(count_colour(image, middle, 12, 408, 728), 20);
  EXPECT_GT(count_colour(image, top, 12, 408, 728), 200);
  EXPECT_LT(count_colour(image, top, 12, 0, 320), 20);
  fs::remove_all(slow.dir);
  fs::remove_all(fast.dir);
}

TEST(PaperFigures, MesoPolarFiguresAndAMissingParticle) {
  const auto run = finished_run("meso", 16, 16, 1.0, 1.0);
  write_synthetic_meso(run);
  FigureRequest request = request_for(19, {run}, run.dir / "fig19.png");
  request.width = 550;
  request.height = 750;
  EXPECT_EQ(write_paper_figure(request).panels, 6u);
  const PngImage image = read_png(request.out);
  EXPECT_EQ(image.width, 550);
  // Every time draws the same circle here; the last one lies on top.
  EXPECT_GT(count_colour(image, colour(curve_colour(2, 3)), 40), 100);

  // Only A-C tracked: figure 20 names probes.csv and writes nothing.
  std::ofstream(run.dir / "meso" / "probes.csv")
      << "label,particle_id,x,y,z\nA,0,0.01,0.08,0\nB,1,0.05,0.08,0\nC,2,0.09,0.08,0\n";
  request.number = 20;
  request.out = run.dir / "fig20.png";
  try {
    write_paper_figure(request);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("probes.csv"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("D"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(request.out));
  fs::remove_all(run.dir);
}

TEST(PaperFigures, BadInputNamesTheFileAndWritesNothing) {
  const auto run = finished_run("bad", 16, 16, 1.0, 1.0);
  const fs::path out = run.dir / "figure.png";
  const auto expect_input_error = [&](int number, const std::string& named) {
    try {
      write_paper_figure(request_for(number, {run}, out));
      ADD_FAILURE() << "figure " << number << ": expected InputError naming " << named;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(named), std::string::npos) << error.what();
    }
    EXPECT_FALSE(fs::exists(out));
  };
  fs::remove(run.dir / "series.csv");
  expect_input_error(17, "series.csv");
  fs::remove(run.dir / "summary.json");
  expect_input_error(16, "summary.json");
  expect_input_error(15, "summary.json");
  expect_input_error(19, "meso");

  FigureRequest request = request_for(14, {run}, out);
  EXPECT_THROW(write_paper_figure(request), std::invalid_argument);
  request.number = 18;
  request.out = run.dir / "figure.svg";
  EXPECT_THROW(write_paper_figure(request), std::invalid_argument);
  request.dirs = {run.dir / "absent"};
  request.out = out;
  try {
    write_paper_figure(request);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("absent"), std::string::npos) << error.what();
  }
  fs::remove_all(run.dir);
}

}  // namespace
}  // namespace mesosph::viz
