#pragma once
// Bad input: names the file, the key and what is allowed. The command line maps it to exit code 2.
#include <stdexcept>
#include <string>

namespace mesosph::scenario {

class CaseError : public std::runtime_error {
 public:
  CaseError(const std::string& file, const std::string& key, const std::string& message)
      : std::runtime_error(file + (key.empty() ? "" : ": " + key) + ": " + message),
        file_(file),
        key_(key) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

}  // namespace mesosph::scenario
