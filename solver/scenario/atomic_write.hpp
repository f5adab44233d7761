#pragma once
// Nothing half-written: a file is produced under a temporary name in its own directory (so the
// rename stays on one file system) and renamed over the final name only once complete.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace mesosph::scenario {

// Calls write_to(temporary) and renames the temporary to `file`. If write_to throws, or the rename
// fails, the temporary is removed and std::runtime_error naming `file` is thrown.
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(const std::filesystem::path&)>& write_to);

// The same for a file whose whole content is in memory.
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

// As write_file_atomically, and durable: the content is flushed to the disk (fsync) before the
// rename, and the directory after it, so that a crash of the machine leaves the old file or the
// new one, never a renamed empty one. For checkpoints.
void write_file_durably(const std::filesystem::path& file, const std::string& content);
// The same for content in pieces (written one after the other, never joined in memory).
void write_file_durably(const std::filesystem::path& file,
                        const std::vector<std::string_view>& pieces);

// The temporaries in `dir` (not below it) of writers that are gone (killed by SIGKILL, or the
// machine went down), removed; those of a process still running are left alone. Returns the
// removed files, in directory order.
std::vector<std::filesystem::path> remove_abandoned_temporaries(const std::filesystem::path& dir);

}  // namespace mesosph::scenario
