// series.csv while a run goes: the rows so far are published whole, atomically, once the wall
// time since the last publication reaches the writer's interval, and every row at the end.
#include "solver/scenario/series_writer.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/scenario/case_run.hpp"
#include "tests/support/mesosph_binary.hpp"

namespace mesosph::scenario {
namespace {

namespace fs = std::filesystem;

using mesosph::testing::read_text;

// After each output (observers run in order, so after the series' own row), what the file on
// disk holds: its line count, or -1 while there is no file.
class FileWatcher final : public RunObserver<2> {
 public:
  explicit FileWatcher(fs::path file) : file_(std::move(file)) {}
  void on_output(const sph::Simulation<2>&, const ColumnMetrics&) override {
    lines.push_back(fs::exists(file_) ? static_cast<int>(std::ranges::count(read_text(file_), '\n'))
                                      : -1);
  }
  std::vector<int> lines;

 private:
  fs::path file_;
};

struct Watched {
  std::vector<int> lines;  // the file's lines after each output
  std::string text;        // the writer's rows at the end
  std::string published;   // the file after finish()
};

Watched run_watched(const fs::path& dir, double publish_every_s) {
  // An elastic column between rigid walls: 11 outputs (t = 0, 0.001, ..., 0.01 s).
  omp_set_num_threads(1);
  const CaseConfig config =
      read_case_file(fs::path(MESOSPH_CASES_DIR) / "validation/geostatic_elastic.toml",
                     {"case.end_time=0.01", "settling.duration=0.005", "output.interval=0.001"});
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto built = build_scene<2>(config);
  sph::Simulation<2> sim(built.scene);
  SeriesWriter<2> series(dir / "series.csv", config.kind, publish_every_s);
  FileWatcher watcher(dir / "series.csv");
  run_case<2>(config, sim, built, {&series, &watcher});
  Watched w{watcher.lines, series.text(), {}};
  series.finish();
  w.published = read_text(dir / "series.csv");
  fs::remove_all(dir);
  return w;
}

TEST(SeriesWriter, WithAZeroIntervalTheFileHoldsEveryRowAtEachOutput) {
  const Watched w = run_watched(fs::temp_directory_path() / "mesosph_series_live", 0.0);
  ASSERT_EQ(w.lines.size(), 11u);
  for (std::size_t k = 0; k < w.lines.size(); ++k)
    EXPECT_EQ(w.lines[k], static_cast<int>(k) + 2) << "output " << k;  // header + k + 1 rows
  EXPECT_EQ(w.published, w.text);
}

TEST(SeriesWriter, WithALongIntervalTheFileWaitsForTheEnd) {
  const Watched w = run_watched(fs::temp_directory_path() / "mesosph_series_end", 1e9);
  ASSERT_EQ(w.lines.size(), 11u);
  for (int n : w.lines) EXPECT_EQ(n, -1);
  EXPECT_EQ(std::ranges::count(w.published, '\n'), 12);
  EXPECT_EQ(w.published, w.text);
}

}  // namespace
}  // namespace mesosph::scenario
