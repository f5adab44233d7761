// `mesosph run` stopped by SIGTERM or killed by SIGKILL and continued with --resume ends with the
// files of an uninterrupted run, byte for byte (wall times aside); bad checkpoints are refused
// with exit code 2 and the file's name.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/mesosph_binary.hpp"

namespace {

using mesosph::testing::read_text;
using mesosph::testing::run_mesosph;

namespace fs = std::filesystem;

// 100 particles of 12 meso-structures, 0.01 s of settling and 0.1 s of collapse (about 25000
// steps, a few seconds on one thread); probes at 0 and 0.05 s.
const std::string kCase = std::string(MESOSPH_CASES_DIR) +
                          "/collapse/cell500-plane-strain.toml --threads 1"
                          " --set micro.orientations=12 --set case.end_time=0.1"
                          " --set output.interval=0.01 --set probes.times=[0.0,0.05]";

// Starts the command in the background; its process id is mesosph's own (the shell execs it).
pid_t start(const std::string& arguments, const fs::path& log) {
  const std::string command =
      "exec " + std::string(MESOSPH_BINARY) + " " + arguments + " > " + log.string() + " 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

std::vector<fs::path> checkpoints(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& e : fs::directory_iterator(dir / "checkpoints", error))
    if (e.path().extension() == ".ckpt" && e.path().filename().string()[0] != '.')
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Waits until the run has written a checkpoint (complete: they appear by rename).
bool wait_for_checkpoint(const fs::path& dir, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (!checkpoints(dir).empty()) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;  // ended without one
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// Everything of one test process under one directory, removed at its exit: ctest runs the tests
// of this file side by side, each in its own process.
struct ScratchRoot {
  fs::path dir = fs::temp_directory_path() / ("mesosph_resume_cli_" + std::to_string(getpid()));
  ~ScratchRoot() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

fs::path scratch(const std::string& name) {
  static const ScratchRoot root;
  const auto dir = root.dir / name;
  fs::remove_all(dir);
  fs::create_directories(root.dir);
  return dir;
}

// summary.json without what measures the machine rather than the run.
std::string summary_without_wall_times(const fs::path& dir) {
  std::istringstream in(read_text(dir / "summary.json"));
  std::string line, kept;
  const std::vector<std::string> skipped = {"\"wall_time_s\"",        "\"particle_steps_per_s\"",
                                            "\"neighbour_search_s\"", "\"interactions_s\"",
                                            "\"stress_update_s\"",    "\"integration_s\""};
  while (std::getline(in, line)) {
    bool skip = false;
    for (const auto& key : skipped) skip = skip || line.find(key) != std::string::npos;
    if (!skip) kept += line + "\n";
  }
  return kept;
}

std::vector<std::string> frame_files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".vtp") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void expect_same_outputs(const fs::path& whole, const fs::path& resumed) {
  EXPECT_EQ(read_text(resumed / "series.csv"), read_text(whole / "series.csv"));
  EXPECT_EQ(read_text(resumed / "particles.pvd"), read_text(whole / "particles.pvd"));
  EXPECT_EQ(summary_without_wall_times(resumed), summary_without_wall_times(whole));
  EXPECT_EQ(read_text(resumed / "scene.json"), read_text(whole / "scene.json"));
  for (const char* probe : {"probes.csv", "A.csv", "F.csv"})
    EXPECT_EQ(read_text(resumed / "meso" / probe), read_text(whole / "meso" / probe)) << probe;
  const auto frames = frame_files(whole);
  ASSERT_EQ(frame_files(resumed), frames);
  ASSERT_GE(frames.size(), 11u);
  for (const auto& f : frames) EXPECT_TRUE(read_text(resumed / f) == read_text(whole / f)) << f;
}

// The uninterrupted run the others are compared with, once per process.
const fs::path& whole_run() {
  static const fs::path dir = [] {
    const auto d = scratch("whole");
    EXPECT_EQ(run_mesosph("run " + kCase + " --out " + d.string(), d.string() + ".log"), 0)
        << read_text(d.string() + ".log");
    return d;
  }();
  return dir;
}

TEST(ResumeCommand, SigtermWritesACheckpointAndExitsFourWithWholeOutputs) {
  const fs::path& whole = whole_run();
  const auto dir = scratch("term");
  const fs::path log = dir.string() + ".log";
  const pid_t pid = start("run " + kCase + " --checkpoint-every 0.03 --out " + dir.string(), log);
  ASSERT_TRUE(wait_for_checkpoint(dir, pid)) << read_text(log);
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << read_text(log);
  EXPECT_EQ(WEXITSTATUS(status), 4) << read_text(log);
  EXPECT_NE(read_text(log).find("continue with: mesosph run --resume " + dir.string()),
            std::string::npos)
      << read_text(log);
  EXPECT_NE(read_text(dir / "summary.json").find("\"status\": \"interrupted by SIGTERM"),
            std::string::npos);
  // The outputs so far are whole, and they are the uninterrupted run's first rows and frames.
  const std::string series = read_text(dir / "series.csv");
  ASSERT_FALSE(series.empty());
  EXPECT_EQ(series.back(), '\n');
  EXPECT_EQ(read_text(whole / "series.csv").compare(0, series.size(), series), 0) << series;
  const std::string pvd = read_text(dir / "particles.pvd");
  EXPECT_NE(pvd.find("</VTKFile>\n"), std::string::npos);
  for (const auto& f : frame_files(dir)) {
    EXPECT_NE(pvd.find(f), std::string::npos) << f;
    EXPECT_TRUE(read_text(dir / f) == read_text(whole / f)) << f;
  }

  ASSERT_EQ(run_mesosph("run --resume " + dir.string(), dir.string() + ".resume.log"), 0)
      << read_text(dir.string() + ".resume.log");
  EXPECT_NE(read_text(dir.string() + ".resume.log").find("resuming case cell500-plane-strain"),
            std::string::npos);
  expect_same_outputs(whole, dir);
  EXPECT_LE(checkpoints(dir).size(), 3u);
  fs::remove_all(dir);
}

TEST(ResumeCommand, SigkillLosesNothingBeyondTheLastCheckpoint) {
  const fs::path& whole = whole_run();
  const auto dir = scratch("kill");
  const fs::path log = dir.string() + ".log";
  // The directory holds a finished run first: its summary must not vouch for the killed one.
  ASSERT_EQ(run_mesosph("run " + kCase + " --set case.end_time=0.001 --out " + dir.string(), log),
            0)
      << read_text(log);
  const pid_t pid = start(
      "run " + kCase + " --checkpoint-every 0.02 --keep-checkpoints 2 --out " + dir.string(), log);
  ASSERT_TRUE(wait_for_checkpoint(dir, pid)) << read_text(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the steps that follow
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed: " << read_text(log);
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  // What a kill in the middle of a frame's write leaves (the kill above lands there by chance).
  const std::string half_frame = ".particles_000009.tmp" + std::to_string(pid) + ".vtp";
  std::ofstream(dir / half_frame) << "<?xml";
  // A new run into the directory would throw the checkpoints away: refused.
  EXPECT_EQ(run_mesosph("run " + kCase + " --out " + dir.string(), dir.string() + ".again.log"), 2);
  EXPECT_NE(read_text(dir.string() + ".again.log").find("holds an unfinished run"),
            std::string::npos)
      << read_text(dir.string() + ".again.log");
  ASSERT_EQ(
      run_mesosph("run --resume " + dir.string() + " --threads 1", dir.string() + ".resume.log"), 0)
      << read_text(dir.string() + ".resume.log");
  EXPECT_NE(read_text(dir.string() + ".resume.log").find("removed " + (dir / half_frame).string()),
            std::string::npos)
      << read_text(dir.string() + ".resume.log");
  expect_same_outputs(whole, dir);
  // Every 0.02 s over 0.11 s: five checkpoints written by the two runs, two kept.
  const auto kept = checkpoints(dir);
  EXPECT_EQ(kept.size(), 2u);
  fs::remove_all(dir);
}

class BadCheckpoint : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratch("bad");
    // A short run that leaves checkpoints behind.
    ASSERT_EQ(
        run_mesosph("run " + kCase + " --set case.end_time=0.01 --checkpoint-every 0.005 --out " +
                        dir_.string(),
                    dir_.string() + ".log"),
        0)
        << read_text(dir_.string() + ".log");
    ASSERT_FALSE(checkpoints(dir_).empty());
    good_ = checkpoints(dir_).back();
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // A copy of the newest checkpoint, changed by `edit`, resumed by name: exit 2 and the message.
  static std::string refused(const std::string& name,
                             const std::function<void(std::string&)>& edit) {
    std::string bytes = read_text(good_);
    edit(bytes);
    const fs::path file = dir_ / "checkpoints" / name;
    std::ofstream(file, std::ios::binary) << bytes;
    const fs::path log = dir_.string() + ".refused.log";
    const std::string series = read_text(dir_ / "series.csv");
    EXPECT_EQ(run_mesosph("run --resume " + file.string(), log), 2) << read_text(log);
    EXPECT_EQ(read_text(dir_ / "series.csv"), series) << "a refused resume changed the outputs";
    fs::remove(file);
    const std::string text = read_text(log);
    EXPECT_NE(text.find(file.string()), std::string::npos) << text;
    return text;
  }

  static inline fs::path dir_;
  static inline fs::path good_;
};

TEST_F(BadCheckpoint, TruncatedWrongMagicWrongVersionAreRefused) {
  EXPECT_NE(refused("1.ckpt", [](std::string& b) { b.resize(b.size() / 2); }).find("truncated"),
            std::string::npos);
  EXPECT_NE(refused("2.ckpt", [](std::string& b) { b.replace(0, 8, "NOTACKPT"); })
                .find("not a mesosph checkpoint"),
            std::string::npos);
  EXPECT_NE(refused("3.ckpt", [](std::string& b) { b[8] = 9; }).find("format version 9"),
            std::string::npos);
  EXPECT_NE(refused("4.ckpt", [](std::string& b) { b[b.size() / 2] ^= 1; }).find("damaged"),
            std::string::npos);
}

TEST_F(BadCheckpoint, AnotherCaseIsRefused) {
  // The case given with --resume must be the run's own.
  const fs::path log = dir_.string() + ".other.log";
  EXPECT_EQ(run_mesosph("run " + kCase + " --set sph.cfl=0.25 --resume " + dir_.string(), log), 2);
  EXPECT_NE(read_text(log).find("was written for case cell500-plane-strain"), std::string::npos)
      << read_text(log);
  EXPECT_NE(read_text(log).find(good_.string()), std::string::npos) << read_text(log);
  // So must the stored copy.
  const std::string stored = read_text(dir_ / "case.toml");
  std::ofstream(dir_ / "case.toml") << stored << "\n[initial_stress]\nlateral_ratio = 0.5\n";
  EXPECT_EQ(run_mesosph("run --resume " + dir_.string(), log), 2);
  EXPECT_NE(read_text(log).find("case.toml is case cell500-plane-strain (hash"), std::string::npos)
      << read_text(log);
  std::ofstream(dir_ / "case.toml") << stored;
  // The unchanged case resumes (the run had ended: nothing is left to run), here on another
  // thread count, which the log says promises round-off agreement only.
  std::string on_two = kCase;
  on_two.replace(on_two.find("--threads 1"), 11, "--threads 2");
  EXPECT_EQ(
      run_mesosph("run " + on_two + " --set case.end_time=0.01 --resume " + dir_.string(), log), 0)
      << read_text(log);
  EXPECT_NE(
      read_text(log).find("the checkpoint was written on 1 thread: on 2 the continuation agrees "
                          "with an uninterrupted run to round-off"),
      std::string::npos)
      << read_text(log);
}

TEST_F(BadCheckpoint, ADirectoryWithoutAReadableCheckpointIsRefused) {
  const auto empty = scratch("none");
  fs::create_directories(empty);
  const fs::path log = empty.string() + ".log";
  EXPECT_EQ(run_mesosph("run --resume " + empty.string(), log), 2);
  EXPECT_NE(read_text(log).find((empty / "checkpoints").string() + ": holds no checkpoint"),
            std::string::npos)
      << read_text(log);
  fs::create_directories(empty / "checkpoints");
  std::ofstream(empty / "checkpoints" / "0000000010.ckpt") << "MESOCKPT";
  EXPECT_EQ(run_mesosph("run --resume " + empty.string(), log), 2);
  EXPECT_NE(read_text(log).find("none of its checkpoints can be read"), std::string::npos)
      << read_text(log);
  EXPECT_NE(read_text(log).find("0000000010.ckpt: header: truncated"), std::string::npos)
      << read_text(log);
  fs::remove_all(empty);
}

}  // namespace
