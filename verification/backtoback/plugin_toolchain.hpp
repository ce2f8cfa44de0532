// The C++ compiler and flags that build an external configuration's shared object (issue
// 17): the compiler is $MPO_CXX, else $CXX, else the one CMake configured this build with,
// else `c++` on PATH; the flags are the project's, so that the object's arithmetic is the
// arithmetic of the generated code compiled into mpo.
#pragma once

#include <string>
#include <vector>

namespace mpo::verify {

struct PluginToolchain {
  std::string compiler;   // an executable path
  std::string chosen_by;  // "MPO_CXX", "CXX", "CMake" or "PATH", for messages
  std::string version;    // `compiler --version`: part of the cache key
  std::vector<std::string> generated_flags;  // the generated .cpp, as generated/CMakeLists.txt builds it
  std::vector<std::string> entry_flags;      // plugin/step_plugin_entry.cpp (C++17)
  std::vector<std::string> link_flags;       // the shared object
};

// Throws std::runtime_error naming what was tried (and the environment variables) when
// no compiler can be run.
PluginToolchain find_plugin_toolchain();

}  // namespace mpo::verify
