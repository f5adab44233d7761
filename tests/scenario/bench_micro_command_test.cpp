// `mesosph bench micro` times the meso-structure update, dry or with the capillary bridges of a
// water content; a water content outside the model's range is bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/mesosph_binary.hpp"

namespace {

using mesosph::testing::read_text;
using mesosph::testing::run_mesosph;

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mesosph_bench_micro_" + name);
  fs::remove_all(dir);
  return dir;
}

// The number after "key": in micro.json.
double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return -1.0;
  return std::stod(json.substr(at + key.size() + 4));
}

TEST(BenchMicroCommand, AWaterContentOutOfRangeExitsTwoAndWritesNothing) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  const int code = run_mesosph("bench micro --water-content 0.7 --out " + (dir / "out").string(),
                               dir / "stdout.log", dir / "stderr.log");
  const std::string err = read_text(dir / "stderr.log");
  EXPECT_EQ(code, 2) << err;
  EXPECT_NE(err.find("--water-content = 0.7 is out of range: allowed [0, 0.5]"), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// Dry, the capillary assembly returns at once; wet, it runs after the kernel in every pass.
TEST(BenchMicroCommand, TimesTheDryAndTheWetUpdate) {
  const fs::path dir = scratch("runs");
  fs::create_directories(dir);
  for (const double water_content : {0.0, 0.1}) {
    const fs::path out = dir / std::to_string(water_content);
    const int code = run_mesosph(
        "bench micro --orientations 50 --state-mb 0.2 --repeats 3 "
        "--water-content " +
            std::to_string(water_content) + " --out " + out.string(),
        dir / "log.txt");
    ASSERT_EQ(code, 0) << read_text(dir / "log.txt");
    const std::string json = read_text(out / "micro.json");
    EXPECT_DOUBLE_EQ(json_number(json, "water_content"), water_content) << json;
    EXPECT_EQ(json_number(json, "orientations_per_particle"), 52.0) << json;
    EXPECT_GT(json_number(json, "ns_per_mesostructure_update_1thread"), 0.0) << json;
  }
  fs::remove_all(dir);
}

}  // namespace
