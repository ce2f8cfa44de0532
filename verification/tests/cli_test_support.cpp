#include "cli_test_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace mpo::clitest {

namespace fs = std::filesystem;

namespace {

// The child: stdin from /dev/null, stdout and stderr into the capture files, then exec.
// Only async-signal-safe calls between fork and exec.
[[noreturn]] void exec_child(const char* cwd, const char* out_path, const char* err_path, char* const argv[]) {
  const int in = open("/dev/null", O_RDONLY);
  const int out = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int err = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (in < 0 || out < 0 || err < 0) _exit(126);
  if (dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0) _exit(126);
  if (cwd[0] != '\0' && chdir(cwd) != 0) _exit(126);
  execv(argv[0], argv);
  _exit(127);
}

// Waits for the child, killing it after timeout_s; fills the status part of `run`.
void wait_child(pid_t pid, double timeout_s, CliRun& run) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0) throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      run.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFSIGNALED(status)) {
    run.signaled = true;
    run.signal = WTERMSIG(status);
  } else if (WIFEXITED(status)) {
    run.exit_code = WEXITSTATUS(status);
  }
}

// Whether the child has ended, leaving it to be reaped by wait_child.
bool has_ended(pid_t pid) {
  siginfo_t info{};
  return waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
}

}  // namespace

std::string CliRun::describe() const {
  std::ostringstream s;
  if (timed_out) s << "TIMED OUT; ";
  if (signaled)
    s << "killed by signal " << signal << " (" << strsignal(signal) << ")";
  else
    s << "exit code " << exit_code;
  s << "\n--- stdout ---\n" << out << "--- stderr ---\n" << err << "--------------";
  return s.str();
}

BackgroundMpo::BackgroundMpo(const std::vector<std::string>& args, const fs::path& cwd)
    : out_path_((capture_ / "stdout").string()), err_path_((capture_ / "stderr").string()) {
  const std::string cwd_text = cwd.string();
  std::vector<std::string> words{MPO_EXE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid_ == 0) exec_child(cwd_text.c_str(), out_path_.c_str(), err_path_.c_str(), argv.data());
}

BackgroundMpo::~BackgroundMpo() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
}

bool BackgroundMpo::wait_for_output(const std::string& needle, double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;  // the child may not have created its stdout yet
    if (fs::exists(out_path_, ec) && contains(read_text(out_path_), needle)) return true;
    if (pid_ <= 0 || has_ended(pid_)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

CliRun BackgroundMpo::wait(double timeout_s) {
  CliRun run;
  wait_child(pid_, timeout_s, run);
  pid_ = -1;
  run.out = read_text(out_path_);
  run.err = read_text(err_path_);
  return run;
}

CliRun run_mpo(const std::vector<std::string>& args, const fs::path& cwd, double timeout_s) {
  BackgroundMpo child(args, cwd);
  return child.wait(timeout_s);
}

PseudoTerminal::PseudoTerminal() {
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  // Close-on-exec: a child holding the master open would never see the cut.
  const bool ready = master_ >= 0 && fcntl(master_, F_SETFD, FD_CLOEXEC) == 0 && grantpt(master_) == 0 &&
                     unlockpt(master_) == 0;
  const char* name = ready ? ptsname(master_) : nullptr;
  if (name == nullptr) {
    const std::string reason = std::strerror(errno);
    if (master_ >= 0) close(master_);
    throw std::runtime_error("pseudo-terminal: " + reason);
  }
  slave_path_ = name;
}

PseudoTerminal::~PseudoTerminal() { cut(); }

void PseudoTerminal::write(const std::vector<uint8_t>& octets) {
  for (std::size_t at = 0; at < octets.size();) {
    const ssize_t n = ::write(master_, octets.data() + at, octets.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(std::string("pseudo-terminal write: ") + std::strerror(errno));
    at += static_cast<std::size_t>(n);
  }
}

bool PseudoTerminal::wait_until_read(double timeout_s) const {
  const int slave = open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (slave < 0) throw std::runtime_error("cannot open " + slave_path_ + ": " + std::strerror(errno));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int empty_checks = 0;  // several in a row: octets may still be on their way to the queue
  while (empty_checks < 10 && std::chrono::steady_clock::now() < deadline) {
    int queued = 0;
    if (ioctl(slave, FIONREAD, &queued) != 0) queued = 1;
    empty_checks = queued == 0 ? empty_checks + 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  close(slave);
  return empty_checks >= 10;
}

void PseudoTerminal::cut() {
  if (master_ >= 0) close(master_);
  master_ = -1;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::vector<std::string> list_names(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace mpo::clitest
