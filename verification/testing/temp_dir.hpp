// Test support shared by the harness's test executables: a fresh temporary folder per
// test, removed with everything in it (read-only parts included) when it goes out of scope;
// and reading a whole file.
#pragma once

#include <filesystem>
#include <string>

namespace mpo::testing {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "mpo_test_");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The file's bytes; throws std::runtime_error naming it when it cannot be read.
std::string read_text(const std::filesystem::path& path);

}  // namespace mpo::testing
