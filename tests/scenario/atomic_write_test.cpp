// A file is either whole or absent; what a killed writer left behind is removed by the next run,
// and a running writer's temporary is not.
#include "solver/scenario/atomic_write.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

using mesosph::scenario::remove_abandoned_temporaries;
using mesosph::scenario::write_file_atomically;
namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh_directory(const std::string& name) {
  const auto dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The id of a process that has ended and been reaped.
pid_t ended_process() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return child;
}

TEST(AtomicWrite, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const auto dir = fresh_directory("mesosph_atomic_write");
  write_file_atomically(dir / "a.csv", std::string("old\n"));
  EXPECT_THROW(write_file_atomically(dir / "a.csv",
                                     [](const fs::path& temporary) {
                                       std::ofstream(temporary) << "half";
                                       throw std::runtime_error("disk full");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read(dir / "a.csv"), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(AtomicWrite, TheTemporariesOfEndedWritersAreRemovedAndNothingElse) {
  const auto dir = fresh_directory("mesosph_abandoned_temporaries");
  fs::create_directories(dir / "frames");
  const std::string gone = std::to_string(ended_process());
  const std::string running = std::to_string(getppid());
  const std::vector<std::string> abandoned = {".particles_000002.tmp" + gone + ".vtp",
                                              ".A.tmp" + gone + ".csv", ".log.tmp" + gone};
  const std::vector<std::string> kept = {
      "particles_000002.vtp",                                       // a finished file
      ".particles_000003.tmp" + running + ".vtp",                   // a writer still running
      ".particles_000004.tmp" + std::to_string(getpid()) + ".vtp",  // this process's own
      // not temporaries' names
      ".tmpnotes", ".notes.tmpx.txt", "notes.tmp" + gone + ".txt", ".a.tmp" + gone + ".b.c"};
  for (const auto& name : abandoned) std::ofstream(dir / name) << "half";
  // Below the directory: left to the call for that directory.
  std::ofstream(dir / "frames" / (".frame_0001.tmp" + gone + ".png")) << "half";
  for (const auto& name : kept) std::ofstream(dir / name) << "mine";

  auto removed = remove_abandoned_temporaries(dir);
  std::sort(removed.begin(), removed.end());
  std::vector<fs::path> expected;
  for (const auto& name : abandoned) expected.push_back(dir / name);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(removed, expected);
  for (const auto& name : abandoned) EXPECT_FALSE(fs::exists(dir / name)) << name;
  for (const auto& name : kept) EXPECT_TRUE(fs::exists(dir / name)) << name;
  EXPECT_TRUE(fs::exists(dir / "frames" / (".frame_0001.tmp" + gone + ".png")));
  EXPECT_EQ(remove_abandoned_temporaries(dir / "frames").size(), 1u);
  fs::remove_all(dir);
}

TEST(AtomicWrite, AMissingDirectoryHasNoTemporaries) {
  EXPECT_TRUE(
      remove_abandoned_temporaries(fs::temp_directory_path() / "mesosph_no_such_dir_x").empty());
}

}  // namespace
