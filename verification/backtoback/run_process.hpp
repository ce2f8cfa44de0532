// Running a program to completion with its output captured (the compiler, for issue 17's
// external configurations): started directly, never through a shell, so that paths with
// spaces or quotes in them need no quoting.
#pragma once

#include <string>
#include <vector>

namespace mpo::verify {

struct ProcessResult {
  bool started = false;   // false: argv[0] could not be executed (output says why)
  int exit_code = -1;     // 128 + the signal when it was killed by one
  std::string output;     // stdout and stderr, interleaved as written
};

// argv[0] is a path or a name looked up on PATH. Not to be called while other threads fork.
ProcessResult run_process(const std::vector<std::string>& argv);

}  // namespace mpo::verify
