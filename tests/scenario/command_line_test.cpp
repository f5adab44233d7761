// The run command's contract: bad input exits 2 and writes nothing; a run that goes wrong exits 3,
// says where and when, and leaves no NaN in its outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

int run(const std::string& arguments, const std::filesystem::path& log) {
  const std::string command =
      std::string(MESOSPH_BINARY) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mesosph_cli_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(CommandLine, BadInputExitsTwoAndWritesNothing) {
  const auto out = scratch("bad");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_bad.log";
  const int code = run("run " MESOSPH_CASES_DIR "/validation/dam_break.toml --out " + out.string() +
                           " --set sph.spacing=-1",
                       log);
  EXPECT_EQ(code, 2);
  EXPECT_NE(read(log).find("sph.spacing"), std::string::npos) << read(log);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CommandLine, ParticleLeavingTheDomainExitsThreeAndSaysWhere) {
  // A frictionless block slides off the end of a short floor and falls out of the domain.
  const auto out = scratch("unstable");
  const auto log = std::filesystem::temp_directory_path() / "mesosph_cli_unstable.log";
  const int code =
      run("run " MESOSPH_CASES_DIR "/validation/incline_block.toml --out " + out.string() +
              " --set floor.friction=0 --set geometry.tank_length=0.08"
              " --set case.end_time=0.6 --set output.interval=0.02",
          log);
  EXPECT_EQ(code, 3) << read(log);
  const std::string text = read(log);
  EXPECT_NE(text.find("left the domain"), std::string::npos) << text;
  EXPECT_NE(text.find("of particle"), std::string::npos) << text;
  const std::string summary = read(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"unstable"), std::string::npos) << summary;
  const std::string series = read(out / "series.csv");
  EXPECT_GT(series.size(), 100u);
  EXPECT_EQ(series.find("nan"), std::string::npos);
  EXPECT_EQ(series.find("inf"), std::string::npos);
  std::filesystem::remove_all(out);
}

}  // namespace
