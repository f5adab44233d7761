// `mesosph bench accuracy --quick` on the command line: a row per configuration, each sweep's
// finest configuration at error zero, the element test converging and getting dearer with the
// orientation count, a Pareto plot that shows points; bad input exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "png_image.hpp"
#include "tests/support/csv_rows.hpp"
#include "tests/support/mesosph_binary.hpp"

namespace mesosph::viz {
namespace {

namespace fs = std::filesystem;

using Outcome = mesosph::testing::MesosphOutcome;

Outcome mesosph(const std::string& arguments, const fs::path& log) {
  return mesosph::testing::run_mesosph_captured(arguments, log);
}

using mesosph::testing::number;
using mesosph::testing::read_csv;
using mesosph::testing::Row;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mesosph_bench_accuracy_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(BenchAccuracy, QuickSweepConvergesAndIsPlotted) {
  const fs::path dir = scratch("quick");
  const Outcome run =
      mesosph("bench accuracy --quick --threads 1 --out " + dir.string(), dir.string() + ".log");
  ASSERT_EQ(run.code, 0) << run.output;
  // A progress line with an ETA per run.
  EXPECT_NE(run.output.find("eta"), std::string::npos) << run.output;

  const std::vector<Row> rows = read_csv(dir / "accuracy.csv");
  // The quick sweep: element orientations (3), sub-step (2), strain step (2); collapse
  // orientations, spacing, CFL, sub-step, lazy tolerance (2 each).
  ASSERT_EQ(rows.size(), 17u);
  std::map<std::string, int> per_sweep;
  for (const Row& row : rows) {
    ++per_sweep[row.at("test") + "." + row.at("parameter")];
    EXPECT_EQ(row.at("status"), "completed") << row.at("test") << " " << row.at("parameter");
    for (const auto& [column, text] : row) {
      EXPECT_EQ(text.find("nan"), std::string::npos) << column;
      EXPECT_EQ(text.find("inf"), std::string::npos) << column;
    }
    EXPECT_GT(number(row, "wall_time_s"), 0.0);
    EXPECT_GT(number(row, "steps"), 0.0);
    // The finest value of each sweep is its own reference.
    const double error = number(row, "err_curve");
    EXPECT_GE(error, 0.0);
    if (row.at("value") == row.at("finest_value")) {
      EXPECT_EQ(error, 0.0) << row.at("test") << " " << row.at("parameter");
      if (row.at("test") == "element") {
        EXPECT_EQ(number(row, "err_peak_q_over_p"), 0.0);
      } else {
        EXPECT_EQ(number(row, "err_L_norm"), 0.0);
        EXPECT_EQ(number(row, "err_H_norm"), 0.0);
      }
    }
  }
  EXPECT_EQ(per_sweep["element.orientations"], 3);
  EXPECT_EQ(per_sweep["collapse.lazy_tolerance"], 2);

  // Element test, orientations 200 < 1000 < 5000: the q/p curve's error shrinks (its peak alone
  // does not converge monotonically: the quadrature's nodes move with the count), the work grows
  // (meso-structure updates, mixed-control trials included), and the run time from the coarsest
  // to the finest. Between neighbours the wall times can be within a few per cent: the fewer the
  // meso-structures, the more trials the control needs where renewals make the stress jump.
  std::vector<const Row*> orientations;
  for (const Row& row : rows)
    if (row.at("test") == "element" && row.at("parameter") == "orientations")
      orientations.push_back(&row);
  ASSERT_EQ(orientations.size(), 3u);
  for (std::size_t k = 1; k < orientations.size(); ++k) {
    const Row& coarse = *orientations[k - 1];
    const Row& fine = *orientations[k];
    ASSERT_LT(number(coarse, "value"), number(fine, "value"));
    EXPECT_LT(number(coarse, "mesostructures"), number(fine, "mesostructures"));
    EXPECT_LE(number(fine, "err_curve"), number(coarse, "err_curve") + 1e-12);
    EXPECT_GT(number(fine, "rve_updates") * number(fine, "mesostructures"),
              number(coarse, "rve_updates") * number(coarse, "mesostructures"));
  }
  EXPECT_GT(number(*orientations[2], "wall_time_s"), 2.0 * number(*orientations[0], "wall_time_s"));
  // The coarsest is measurably off: the errors are not all round-off.
  EXPECT_GT(number(*orientations[0], "err_curve"), 0.05);

  // The table repeats the rows.
  std::ifstream md(dir / "accuracy.md");
  std::stringstream table;
  table << md.rdbuf();
  EXPECT_NE(table.str().find("| orientations | 200 |"), std::string::npos) << table.str();

  // The picture: white with the axes, the series' markers and the front.
  const testing::PngImage png = testing::read_png(dir / "pareto.png");
  ASSERT_GT(png.width, 0);
  int white = 0, dark = 0, red = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) {
      const testing::Colour c = png.at(x, y);
      white += testing::colour_distance(c, {255, 255, 255}) <= 2 ? 1 : 0;
      dark += testing::colour_distance(c, {0, 0, 0}) <= 60 ? 1 : 0;
      red += testing::colour_distance(c, {200, 30, 30}) <= 40 ? 1 : 0;
    }
  const int pixels = png.width * png.height;
  EXPECT_GT(white, pixels / 2);
  EXPECT_LT(white, pixels - pixels / 100) << "blank picture";
  EXPECT_GT(dark, 2000) << "axes, labels and the front";
  EXPECT_GT(red, 100) << "the orientation sweep's markers";
  fs::remove_all(dir);
}

// Under the paper's rule and without artificial viscosity the opened column's particles fly
// apart: the run is a row with its status and blank numbers.
TEST(BenchAccuracy, UnstableRunIsARowWithItsStatusAndNoNumbers) {
  const fs::path dir = scratch("unstable");
  const Outcome run = mesosph(
      "bench accuracy --quick --threads 1 --tests collapse --end-time 3"
      " --set sph.viscosity_alpha=0 --set micro.reactivation='\"paper\"'"
      " --sweep collapse.orientations=12 --sweep collapse.spacing="
      " --sweep collapse.cfl= --sweep collapse.max_strain_increment="
      " --sweep collapse.lazy_tolerance= --out " +
          dir.string(),
      dir.string() + ".log");
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<Row> rows = read_csv(dir / "accuracy.csv");
  ASSERT_EQ(rows.size(), 1u);
  const Row& row = rows[0];
  EXPECT_EQ(row.at("status").rfind("unstable: ", 0), 0u) << row.at("status");
  // The stop's own message, whichever check caught the run first (a particle leaving the domain
  // or a stress that is no longer finite: the builds' rounding decides).
  EXPECT_NE(row.at("status").find("run went unstable at t = "), std::string::npos)
      << row.at("status");
  EXPECT_NE(row.at("status").find("particle "), std::string::npos) << row.at("status");
  for (const char* column : {"L_norm", "H_norm", "err_L_norm", "err_H_norm", "err_curve"})
    EXPECT_EQ(row.at(column), "") << column;
  EXPECT_EQ(row.at("pareto"), "0");
  EXPECT_GT(number(row, "steps"), 1000.0);
  EXPECT_GT(number(row, "wall_time_s"), 0.0);
  // Nothing to draw: no picture, and the command says so.
  EXPECT_FALSE(fs::exists(dir / "pareto.png"));
  EXPECT_NE(run.output.find("no pareto.png"), std::string::npos) << run.output;
  fs::remove_all(dir);
}

TEST(BenchAccuracy, BadInputExitsTwoNamingTheOptionAndWritesNothing) {
  const fs::path dir = scratch("bad");
  Outcome run = mesosph("bench accuracy --quick --sweep element.spacing=1 --out " + dir.string(),
                        dir.string() + ".log");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("--sweep"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("spacing"), std::string::npos) << run.output;

  run = mesosph("bench accuracy --quick --sweep collapse.cfl=5 --out " + dir.string(),
                dir.string() + ".log");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("sph.cfl"), std::string::npos) << run.output;

  run = mesosph("bench accuracy --quick --case no_such_case.toml --out " + dir.string(),
                dir.string() + ".log");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("no_such_case.toml"), std::string::npos) << run.output;

  run = mesosph("bench accuracy --quick --tests element,block --out " + dir.string(),
                dir.string() + ".log");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("--tests"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace mesosph::viz
