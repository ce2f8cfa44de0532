// Helpers for the end-to-end tests of the `mpo` executable: run it as a child process
// (stdin from /dev/null, stdout and stderr captured), and a temporary folder per test.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "testing/temp_dir.hpp"

namespace mpo::clitest {

// What one run of `mpo` did. A crash (a signal such as SIGSEGV or SIGABRT) is kept apart
// from an exit code, so that a test can tell "refused" from "died".
struct CliRun {
  int exit_code = -1;    // valid when !signaled
  bool signaled = false;
  int signal = 0;        // valid when signaled
  bool timed_out = false;
  std::string out;       // everything written to stdout
  std::string err;       // everything written to stderr
  std::string describe() const;  // exit status and both streams, for failure messages
};

// Runs MPO_EXE with `args` in the folder `cwd` (the current folder when empty). A run that
// takes longer than `timeout_s` is killed and reported as timed out.
CliRun run_mpo(const std::vector<std::string>& args, const std::filesystem::path& cwd = {},
               double timeout_s = 300.0);

using ::mpo::testing::read_text;
using ::mpo::testing::TempDir;

void write_text(const std::filesystem::path& path, const std::string& text);
// File names (not paths) in `dir`, sorted; empty when `dir` does not exist.
std::vector<std::string> list_names(const std::filesystem::path& dir);
// Whether `needle` occurs in `text`.
bool contains(const std::string& text, const std::string& needle);
// Non-empty lines of `text` (split at '\n').
std::vector<std::string> lines_of(const std::string& text);

}  // namespace mpo::clitest
