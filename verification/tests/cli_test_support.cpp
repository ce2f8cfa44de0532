#include "cli_test_support.hpp"

#include <fcntl.h>
#include <signal.h>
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

CliRun run_mpo(const std::vector<std::string>& args, const fs::path& cwd, double timeout_s) {
  const TempDir capture;
  const std::string out_path = (capture / "stdout").string();
  const std::string err_path = (capture / "stderr").string();
  const std::string cwd_text = cwd.string();
  std::vector<std::string> words{MPO_EXE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) exec_child(cwd_text.c_str(), out_path.c_str(), err_path.c_str(), argv.data());
  CliRun run;
  wait_child(pid, timeout_s, run);
  run.out = read_text(out_path);
  run.err = read_text(err_path);
  return run;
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
