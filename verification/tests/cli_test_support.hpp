// Helpers for the end-to-end tests of the `mpo` executable: run it as a child process
// (stdin from /dev/null, stdout and stderr captured), and a temporary folder per test.
#pragma once

#include <sys/types.h>

#include <cstdint>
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

// A pseudo-terminal pair standing in for a serial cable (posix_openpt): the test is the
// board on the master side, `mpo telemetry --port <slave_path()>` reads the slave side.
class PseudoTerminal {
 public:
  PseudoTerminal();  // throws std::runtime_error with errno's text
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& slave_path() const { return slave_path_; }
  // Writes every octet, waiting while the slave's input queue is full.
  void write(const std::vector<uint8_t>& octets);
  // Whether the reader took everything written within timeout_s: closing the master
  // discards what the slave has not read yet.
  bool wait_until_read(double timeout_s) const;
  // Closes the master: the slave side hangs up, as on a cut cable.
  void cut();

 private:
  int master_ = -1;
  std::string slave_path_;
};

using ::mpo::testing::read_text;
using ::mpo::testing::TempDir;

// MPO_EXE started without waiting for it, for a test that talks to it meanwhile (through a
// pseudo-terminal) or signals it; wait() then reports as run_mpo does.
class BackgroundMpo {
 public:
  explicit BackgroundMpo(const std::vector<std::string>& args, const std::filesystem::path& cwd = {});
  ~BackgroundMpo();  // kills and reaps a child that is still running
  BackgroundMpo(const BackgroundMpo&) = delete;
  BackgroundMpo& operator=(const BackgroundMpo&) = delete;

  pid_t pid() const { return pid_; }
  // Whether stdout shows `needle` within timeout_s (false at once if the child ended).
  bool wait_for_output(const std::string& needle, double timeout_s) const;
  // Waits for the end, killing the child after timeout_s.
  CliRun wait(double timeout_s = 300.0);

 private:
  TempDir capture_;
  std::string out_path_;
  std::string err_path_;
  pid_t pid_ = -1;
};

void write_text(const std::filesystem::path& path, const std::string& text);
// File names (not paths) in `dir`, sorted; empty when `dir` does not exist.
std::vector<std::string> list_names(const std::filesystem::path& dir);
// Whether `needle` occurs in `text`.
bool contains(const std::string& text, const std::string& needle);
// Non-empty lines of `text` (split at '\n').
std::vector<std::string> lines_of(const std::string& text);

}  // namespace mpo::clitest
