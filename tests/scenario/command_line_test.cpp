// The run command's contract: bad input exits 2 and writes nothing; a run that goes wrong exits 3,
// says where and when, and leaves no NaN in its outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/scenario/bad_case_files.hpp"
#include "tests/support/mesosph_binary.hpp"

namespace {

using mesosph::testing::read_text;
using mesosph::testing::run_mesosph;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mesosph_cli_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

// Quoted for the shell; the table's overrides hold no single quote.
std::string quoted(const std::string& word) {
  return "'" + word + "'";
}

bool is_empty_directory(const std::filesystem::path& dir) {
  return std::filesystem::is_directory(dir) && std::filesystem::is_empty(dir);
}

// Every malformed case of the shared table (bad_case_files.hpp): exit 2, a message on stderr that
// names the file and the key, and nothing written, whether the output directory is new (it must
// not appear) or already there and empty (it must stay empty).
class BadInput : public ::testing::TestWithParam<mesosph::scenario::bad_input::BadCase> {};

TEST_P(BadInput, ExitsTwoNamesTheKeyAndWritesNothing) {
  const auto& b = GetParam();
  ASSERT_TRUE(mesosph::scenario::bad_input::case_text(b)) << "\"" << b.from << "\" not in the base";
  const auto dir = scratch("bad_" + b.name);
  const auto file = mesosph::scenario::bad_input::place_case(b, dir / "case");
  const auto out = dir / "out";
  std::string arguments = "run " + quoted(file.string()) + " --out " + quoted(out.string());
  for (const auto& o : b.overrides) arguments += " --set " + quoted(o);
  const auto stdout_log = dir / "stdout.log", stderr_log = dir / "stderr.log";
  for (const bool existing : {false, true}) {
    SCOPED_TRACE(existing ? "output directory already there" : "no output directory");
    if (existing) std::filesystem::create_directories(out);
    const int code = run_mesosph(arguments, stdout_log, stderr_log);
    const std::string err = read_text(stderr_log);
    EXPECT_EQ(code, 2) << err;
    EXPECT_NE(err.find("error: " + file.string()), std::string::npos) << err;
    if (!b.key.empty()) {
      EXPECT_NE(err.find(": " + b.key + ": "), std::string::npos) << err;
    }
    EXPECT_NE(err.find(b.message), std::string::npos) << err;
    if (existing) {
      EXPECT_TRUE(is_empty_directory(out));
    } else {
      EXPECT_FALSE(std::filesystem::exists(out));
    }
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput,
                         ::testing::ValuesIn(mesosph::scenario::bad_input::bad_case_files()),
                         [](const auto& row) { return row.param.name; });

TEST(CommandLine, ParticleLeavingTheDomainExitsThreeAndSaysWhere) {
  // A frictionless block slides off the end of a short floor and falls out of the domain.
  const auto out = scratch("unstable");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_unstable.log";
  const int code =
      run_mesosph("run " MESOSPH_CASES_DIR "/validation/incline_block.toml --out " + out.string() +
                      " --set floor.friction=0 --set geometry.tank_length=0.08"
                      " --set case.end_time=0.6 --set output.interval=0.02",
                  log);
  EXPECT_EQ(code, 3) << read_text(log);
  const std::string text = read_text(log);
  EXPECT_NE(text.find("left the domain"), std::string::npos) << text;
  EXPECT_NE(text.find("of particle"), std::string::npos) << text;
  const std::string summary = read_text(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"unstable"), std::string::npos) << summary;
  const std::string series = read_text(out / "series.csv");
  EXPECT_GT(series.size(), 100u);
  EXPECT_EQ(series.find("nan"), std::string::npos);
  EXPECT_EQ(series.find("inf"), std::string::npos);
  std::filesystem::remove_all(out);
}

// The percentages of the plain progress lines a run writes off a terminal, in order.
std::vector<double> plain_progress_percentages(const std::string& log) {
  std::vector<double> percentages;
  std::size_t at = 0;
  while ((at = log.find("progress ", at)) != std::string::npos) {
    at += 9;
    percentages.push_back(std::stod(log.substr(at, log.find('%', at) - at)));
  }
  return percentages;
}

TEST(CommandLine, OffATerminalProgressComesAtEveryTenthAndAtTheGivenInterval) {
  const auto out = scratch("progress");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_progress.log";
  const std::string run = "run " MESOSPH_CASES_DIR "/validation/incline_block.toml --out " +
                          out.string() + " --threads 1";
  ASSERT_EQ(run_mesosph(run, log), 0) << read_text(log);
  const auto by_tenths = plain_progress_percentages(read_text(log));
  // One line in each tenth, the first report that reaches it (progress comes every 64 steps of
  // the 11 363), and one at 100 %: the run is far shorter than 600 s.
  ASSERT_EQ(by_tenths.size(), 11u) << read_text(log);
  for (std::size_t k = 0; k < by_tenths.size(); ++k)
    EXPECT_EQ(static_cast<std::size_t>(by_tenths[k] / 10.0), k) << read_text(log);

  std::filesystem::remove_all(out);
  ASSERT_EQ(run_mesosph(run + " --progress-every 1e-4", log), 0) << read_text(log);
  const auto by_time = plain_progress_percentages(read_text(log));
  // Lines within the tenths too, still in order and ending at 100 %.
  EXPECT_GT(by_time.size(), 2 * by_tenths.size()) << read_text(log);
  EXPECT_TRUE(std::is_sorted(by_time.begin(), by_time.end()));
  ASSERT_FALSE(by_time.empty());
  EXPECT_DOUBLE_EQ(by_time.back(), 100.0);

  std::filesystem::remove_all(out);
  EXPECT_EQ(run_mesosph(run + " --progress-every 0", log), 2) << read_text(log);
  EXPECT_NE(read_text(log).find("--progress-every"), std::string::npos) << read_text(log);
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(log);
}

TEST(CommandLine, ElementTakesTheReactivationRuleByItsCaseFileName) {
  // The rule is taken by its case-file name and named in summary.json; a wrong name exits 2,
  // names the option and writes nothing.
  const auto out = scratch("element_renew");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_element.log";
  ASSERT_EQ(run_mesosph("element triaxial --p0 1000 --orientations 50 --strain 0.002 "
                        "--reactivation renew_at_void_ratio --out " +
                            out.string(),
                        log),
            0)
      << read_text(log);
  EXPECT_NE(read_text(out / "summary.json").find("\"reactivation\": \"renew_at_void_ratio\""),
            std::string::npos);
  std::filesystem::remove_all(out);
  const auto bad = scratch("element_bad");
  const auto err = std::filesystem::temp_directory_path() / "mesosph_cli_element_bad.log";
  EXPECT_EQ(run_mesosph("element triaxial --reactivation renew --out " + bad.string(), log, err),
            2);
  const std::string message = read_text(err);
  EXPECT_NE(message.find("--reactivation: 'renew' is not one of"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(bad));
}

TEST(CommandLine, ElementBiaxialTakesTheFailureLabelByItsCaseFileName) {
  // The plane-strain test reports its peak principal stress ratio and the label it ran with; a
  // wrong label exits 2, names the option and writes nothing.
  const auto out = scratch("element_biaxial");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_biaxial.log";
  ASSERT_EQ(run_mesosph("element biaxial --p0 1000 --orientations 50 --strain 0.002 --step 1e-5 "
                        "--label per_hexagon --out " +
                            out.string(),
                        log),
            0)
      << read_text(log);
  const std::string summary = read_text(out / "summary.json");
  EXPECT_NE(summary.find("\"test\": \"biaxial\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"failure_label\": \"per_hexagon\""), std::string::npos) << summary;
  const std::size_t at = summary.find("\"peak_principal_ratio\": ");
  ASSERT_NE(at, std::string::npos) << summary;
  // Compression along z against 1 kPa held along x: sigma_zz / sigma_xx well above 1.
  EXPECT_GT(std::stod(summary.substr(at + 24)), 2.0) << summary;
  std::filesystem::remove_all(out);
  const auto bad = scratch("element_biaxial_bad");
  const auto err = std::filesystem::temp_directory_path() / "mesosph_cli_biaxial_bad.log";
  EXPECT_EQ(run_mesosph("element biaxial --label hexagon --out " + bad.string(), log, err), 2);
  const std::string message = read_text(err);
  EXPECT_NE(message.find("--label: 'hexagon' is not one of"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(bad));
}

TEST(CommandLine, ElementStopsWithExitThreeWhenTheLateralStressIsLost) {
  // Under the paper's rule 52 meso-structures at 1 kPa all open near 0.1 % strain: exit 3, the
  // message and summary.json say where, and element.csv ends at the last step that held the lateral
  // stress.
  const auto out = scratch("element_lost");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_element_lost.log";
  const auto err = std::filesystem::temp_directory_path() / "mesosph_cli_element_lost.err";
  EXPECT_EQ(run_mesosph("element triaxial --p0 1000 --orientations 52 --step 1e-5 --strain 0.01 "
                        "--reactivation paper --out " +
                            out.string(),
                        log, err),
            3);
  const std::string message = read_text(err);
  EXPECT_NE(message.find("stopped at axial strain 0."), std::string::npos) << message;
  EXPECT_NE(message.find("cannot hold the lateral stress"), std::string::npos) << message;
  EXPECT_NE(read_text(out / "summary.json").find("\"status\": \"stopped at axial strain"),
            std::string::npos);
  const std::string csv = read_text(out / "element.csv");
  // A whole run would be 1001 rows; the last meso-structures open near 0.1 %.
  EXPECT_LT(std::count(csv.begin(), csv.end(), '\n'), 400);
  std::filesystem::remove_all(out);
}

TEST(CommandLine, AnInitialStressTheRveCannotCarryIsBadInput) {
  // K0 = 0.1 is a stress ratio beyond the RVE's strength: confining along it opens the
  // meso-structures. Found while the scene is built, it is still the case's fault: exit 2, the
  // key named, and no output directory left behind.
  const auto out = scratch("k0_beyond_strength");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_k0.log";
  const auto err = std::filesystem::temp_directory_path() / "mesosph_cli_k0.err";
  EXPECT_EQ(run_mesosph("run " MESOSPH_CASES_DIR "/collapse/cell500-plane-strain.toml --out " +
                            out.string() +
                            " --set micro.orientations=24 --set initial_stress.lateral_ratio=0.1",
                        log, err),
            2);
  const std::string message = read_text(err);
  EXPECT_NE(message.find("cell500-plane-strain.toml: initial_stress.lateral_ratio: "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("the RVE cannot carry the target stress"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CommandLine, ARunThatEndsAtRestSaysSoAndNamesTheProbeTimesItMissed) {
  // A wet column released at once stands (its capillary bridges hold it): with
  // case.stop_at_rest = 0.01 s the run ends at t = 0.01 s, before the probes' 0.118 and 0.571 s.
  const auto out = scratch("stop_at_rest");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_stop_at_rest.log";
  ASSERT_EQ(run_mesosph("run " MESOSPH_CASES_DIR "/collapse/cell500-plane-strain.toml --out " +
                            out.string() +
                            " --threads 1 --set micro.orientations=24 --set micro.water_content=0.1"
                            " --set geometry.gate='\"remove\"' --set case.stop_at_rest=0.01"
                            " --set output.particles=false",
                        log),
            0)
      << read_text(log);
  const std::string text = read_text(out / "log.txt");
  EXPECT_NE(text.find("ended at rest: still for case.stop_at_rest = 0.01 s"), std::string::npos)
      << text;
  EXPECT_NE(text.find("meso probes: t = 0.118, 0.571 s not reached"), std::string::npos) << text;
  const std::string summary = read_text(out / "summary.json");
  EXPECT_NE(summary.find("\"ended_at_rest\": true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << summary;
  std::filesystem::remove_all(out);
}

}  // namespace
