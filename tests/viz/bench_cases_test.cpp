// `mesosph bench cases` on the command line: its table repeats what `mesosph run` measures of the
// same case (steps and [L] alike to the digit), compares the deposit with Lube 2005's laws and
// splits the cost; bad input exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "tests/support/csv_rows.hpp"
#include "tests/support/mesosph_binary.hpp"

namespace mesosph::viz {
namespace {

namespace fs = std::filesystem;
using mesosph::testing::number;
using mesosph::testing::read_csv;
using mesosph::testing::read_text;
using mesosph::testing::Row;
using mesosph::testing::run_mesosph;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mesosph_bench_cases_" + name);
  fs::remove_all(dir);
  return dir;
}

// A number of summary.json, found by its key.
double summary_number(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": ([-0-9.eE+]+)");
  std::smatch match;
  EXPECT_TRUE(std::regex_search(json, match, pattern)) << key;
  return match.empty() ? -1.0 : std::stod(match[1]);
}

TEST(BenchCases, RepeatsTheRunAndComparesWithLube) {
  const fs::path dir = scratch("table");
  const std::string the_case = MESOSPH_CASES_DIR "/collapse/cell500-plane-strain.toml";
  const std::string settings = " --set micro.orientations=12 --set case.end_time=0.03";
  ASSERT_EQ(run_mesosph("run " + the_case + settings + " --set output.particles=false --out " +
                            (dir / "run").string(),
                        dir.string() + ".run.log"),
            0);
  const std::string summary = read_text(dir / "run" / "summary.json");
  ASSERT_EQ(run_mesosph("bench cases " + the_case + " " + MESOSPH_CASES_DIR +
                            "/collapse/a0.5-plane-strain.toml" + settings + " --out " +
                            (dir / "bench").string(),
                        dir.string() + ".bench.log"),
            0)
      << read_text(dir.string() + ".bench.log");
  const std::vector<Row> rows = read_csv(dir / "bench" / "cases.csv");
  ASSERT_EQ(rows.size(), 2u);
  const Row& cell = rows[0];
  EXPECT_EQ(cell.at("case"), "cell500-plane-strain");
  EXPECT_EQ(number(cell, "particles"), 100.0);
  EXPECT_EQ(number(cell, "mesostructures"), 12.0);
  // The same run: the loop is deterministic, so steps and [L] agree to the printed digits.
  EXPECT_EQ(number(cell, "steps"), summary_number(summary, "steps"));
  EXPECT_NEAR(number(cell, "L_norm"), summary_number(summary, "L_norm"),
              1e-4 * summary_number(summary, "L_norm") + 1e-12);
  EXPECT_NEAR(number(cell, "end_t_norm"), 0.03 / std::sqrt(0.1 / 9.81), 1e-3);
  // Lube 2005 at a = 1 and a = 0.5: [L] = 1.2 a, [H] = a.
  EXPECT_DOUBLE_EQ(number(cell, "lube_L"), 1.2);
  EXPECT_DOUBLE_EQ(number(cell, "lube_H"), 1.0);
  EXPECT_DOUBLE_EQ(number(rows[1], "aspect_ratio"), 0.5);
  EXPECT_DOUBLE_EQ(number(rows[1], "lube_L"), 0.6);
  EXPECT_DOUBLE_EQ(number(rows[1], "lube_H"), 0.5);
  // The cost split is a share of the step loop, and the lazy rule defers some updates.
  for (const Row& row : rows) {
    EXPECT_GT(number(row, "rve_share"), 0.0);
    EXPECT_LT(number(row, "rve_share"), 1.0);
    EXPECT_GE(number(row, "deferred_share"), 0.0);
    EXPECT_LT(number(row, "deferred_share"), 1.0);
    EXPECT_EQ(row.at("status"), "completed");
  }
  const std::string md = read_text(dir / "bench" / "cases.md");
  EXPECT_NE(md.find("| cell500-plane-strain | 100 | 12 |"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(BenchCases, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("bad");
  const fs::path log = dir.string() + ".log", err = dir.string() + ".err";
  EXPECT_EQ(run_mesosph("bench cases " MESOSPH_CASES_DIR
                        "/collapse/cell500-plane-strain.toml --set micro.orientatons=12 --out " +
                            dir.string(),
                        log, err),
            2);
  EXPECT_NE(read_text(err).find("micro.orientatons"), std::string::npos) << read_text(err);
  EXPECT_EQ(run_mesosph("bench cases " + (dir / "missing.toml").string() + " --out " + dir.string(),
                        log, err),
            2);
  EXPECT_NE(read_text(err).find("missing.toml"), std::string::npos) << read_text(err);
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace mesosph::viz
