#include "solver/scenario/atomic_write.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

namespace mesosph::scenario {
namespace {

// Hidden, unique per process, and with the final extension last so writers that append a default
// extension leave it alone.
std::filesystem::path temporary_sibling(const std::filesystem::path& file) {
  // Appended piecewise: GCC 12 at -O3 reports a false -Wrestrict for chained operator+ here.
  std::string name = ".";
  name += file.stem().string();
  name += ".tmp";
  name += std::to_string(getpid());
  name += file.extension().string();
  return file.parent_path() / name;
}

// The writer's process id of a file temporary_sibling named, or none for any other file.
std::optional<pid_t> writer_of(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  if (!name.starts_with(".")) return std::nullopt;
  const std::size_t mark = name.rfind(".tmp");
  if (mark == std::string::npos || mark == 0) return std::nullopt;
  const std::size_t digits = mark + 4;
  std::size_t end = digits;
  while (end < name.size() && name[end] >= '0' && name[end] <= '9') ++end;
  // The digits are followed by the final extension or by nothing.
  if (end == digits || end - digits > 9) return std::nullopt;
  if (end < name.size() && (name[end] != '.' || name.find('.', end + 1) != std::string::npos))
    return std::nullopt;
  return static_cast<pid_t>(std::stol(name.substr(digits, end - digits)));
}

// kill(pid, 0) delivers nothing; ESRCH says no such process exists. EPERM (another user's
// process) counts as running.
bool process_is_gone(pid_t pid) {
  return ::kill(pid, 0) != 0 && errno == ESRCH;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(const std::filesystem::path&)>& write_to) {
  const auto temporary = temporary_sibling(file);
  const auto dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  // Checked first so the caller gets this reason instead of a writer's misleading one.
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot write " + file.string() + ": directory " + dir.string() +
                             " does not exist");
  try {
    write_to(temporary);
    std::filesystem::rename(temporary, file);
  } catch (const std::exception& error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    const std::string reason = error.what();
    if (reason.find(file.string()) != std::string::npos) throw;
    throw std::runtime_error("cannot write " + file.string() + ": " + reason);
  }
}

}  // namespace mesosph::scenario

namespace mesosph::scenario {

void write_file_atomically(const std::filesystem::path& file, const std::string& content) {
  write_file_atomically(file, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + temporary.string());
    out << content;
    out.close();
    if (!out) throw std::runtime_error("write failed (disk full?)");
  });
}

}  // namespace mesosph::scenario

namespace mesosph::scenario {

void write_file_durably(const std::filesystem::path& file, const std::string& content) {
  write_file_durably(file, std::vector<std::string_view>{content});
}

void write_file_durably(const std::filesystem::path& file,
                        const std::vector<std::string_view>& pieces) {
  auto fail = [](const std::string& what) {
    throw std::runtime_error(what + ": " + std::strerror(errno));
  };
  write_file_atomically(file, [&](const std::filesystem::path& temporary) {
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail("cannot create " + temporary.string());
    for (const std::string_view content : pieces) {
      std::size_t done = 0;
      while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          ::close(fd);
          fail("write failed (disk full?)");
        }
        done += static_cast<std::size_t>(n);
      }
    }
    if (::fsync(fd) != 0) {
      ::close(fd);
      fail("fsync failed");
    }
    if (::close(fd) != 0) fail("close failed");
  });
  const auto dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: some file systems refuse fsync on a directory
    ::close(dfd);
  }
}

}  // namespace mesosph::scenario

namespace mesosph::scenario {

std::vector<std::filesystem::path> remove_abandoned_temporaries(const std::filesystem::path& dir) {
  // Collected first: removing entries while iterating a directory may skip some.
  std::vector<std::filesystem::path> abandoned;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (!entry.is_regular_file(error)) continue;
    const auto writer = writer_of(entry.path());
    if (writer && *writer != getpid() && process_is_gone(*writer))
      abandoned.push_back(entry.path());
  }
  std::vector<std::filesystem::path> removed;
  for (const auto& file : abandoned)
    if (std::filesystem::remove(file, error)) removed.push_back(file);
  return removed;
}

}  // namespace mesosph::scenario
