#include "solver/scenario/checkpoint_directory.hpp"

#include <algorithm>

#include "solver/scenario/atomic_write.hpp"
#include "solver/scenario/checkpoint_error.hpp"

namespace mesosph::scenario {
namespace {

constexpr std::size_t kDigits = 10;

// The step of a checkpoint's file name, or false for any other file.
bool step_of(const std::filesystem::path& file, std::uint64_t& step) {
  const std::string stem = file.stem().string();
  if (file.extension() != ".ckpt" || stem.empty() || stem.size() > 19) return false;
  if (!std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  step = std::stoull(stem);
  return true;
}

}  // namespace

std::filesystem::path checkpoint_directory(const std::filesystem::path& run_dir) {
  return run_dir / "checkpoints";
}

std::filesystem::path checkpoint_path(const std::filesystem::path& run_dir, std::uint64_t step) {
  std::string number = std::to_string(step);
  if (number.size() < kDigits) number.insert(0, kDigits - number.size(), '0');
  return checkpoint_directory(run_dir) / (number + ".ckpt");
}

std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& run_dir) {
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> found;
  std::error_code error;
  for (const auto& entry :
       std::filesystem::directory_iterator(checkpoint_directory(run_dir), error)) {
    std::uint64_t step = 0;
    if (entry.is_regular_file(error) && step_of(entry.path(), step))
      found.emplace_back(step, entry.path());
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::filesystem::path> files;
  for (auto& f : found) files.push_back(std::move(f.second));
  return files;
}

void prune_checkpoints(const std::filesystem::path& run_dir, int keep) {
  const auto files = list_checkpoints(run_dir);
  std::error_code error;
  for (std::size_t k = static_cast<std::size_t>(std::max(keep, 1)); k < files.size(); ++k)
    std::filesystem::remove(files[k], error);
  // A killed writer's half checkpoint.
  remove_abandoned_temporaries(checkpoint_directory(run_dir));
}

NewestCheckpoint newest_valid_checkpoint(const std::filesystem::path& run_dir) {
  const auto files = list_checkpoints(run_dir);
  const std::string dir = checkpoint_directory(run_dir).string();
  if (files.empty())
    throw CheckpointError(dir,
                          "holds no checkpoint (<step>.ckpt): nothing to resume; was the run "
                          "started with --checkpoint-every, or stopped by SIGTERM/SIGINT?");
  NewestCheckpoint newest;
  for (const auto& file : files) {
    try {
      newest.checkpoint = read_checkpoint(file);
      return newest;
    } catch (const CheckpointError& e) {
      newest.skipped.push_back(e.what());
    }
  }
  std::string reasons;
  for (const auto& s : newest.skipped) reasons += "\n  " + s;
  throw CheckpointError(dir, "none of its checkpoints can be read:" + reasons);
}

}  // namespace mesosph::scenario
