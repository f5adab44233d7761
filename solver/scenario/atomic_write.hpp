#pragma once
// Files appear whole or not at all: written to a temporary name beside the target, then renamed.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace mesosph::scenario {

inline void write_file_atomically(const std::filesystem::path& file, const std::string& content) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot be written");
    out << content;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed (disk full?)");
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace mesosph::scenario
