#include "backtoback/plugin_toolchain.hpp"

#include <unistd.h>

#include <cstdlib>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "backtoback/run_process.hpp"

// From verification/backtoback/CMakeLists.txt: what this build was configured with.
#ifndef MPO_PLUGIN_CMAKE_CXX
#error "MPO_PLUGIN_CMAKE_CXX must name the C++ compiler CMake configured"
#endif
#ifndef MPO_PLUGIN_BUILD_FLAGS
#error "MPO_PLUGIN_BUILD_FLAGS must hold the build type's flags (CMAKE_CXX_FLAGS and CMAKE_CXX_FLAGS_<TYPE>)"
#endif

namespace mpo::verify {

namespace {

struct Candidate {
  std::string program;
  std::string chosen_by;
};

std::string environment(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// The first compiler the rule names: an environment variable that is set wins even when
// it does not work, since a user who sets one means that compiler and no other.
Candidate candidate() {
  if (!environment("MPO_CXX").empty()) return {environment("MPO_CXX"), "MPO_CXX"};
  if (!environment("CXX").empty()) return {environment("CXX"), "CXX"};
  if (access(MPO_PLUGIN_CMAKE_CXX, X_OK) == 0) return {MPO_PLUGIN_CMAKE_CXX, "CMake"};
  return {"c++", "PATH"};
}

std::string tried_message(const Candidate& c, const std::string& why) {
  return "there is no C++ compiler to build its generated code: " + c.program + " (" + c.chosen_by + "): " + why +
         "; the compiler is $MPO_CXX, else $CXX, else the one CMake configured (" MPO_PLUGIN_CMAKE_CXX
         "), else c++ on PATH (MPO_CXX=" + environment("MPO_CXX") + ", CXX=" + environment("CXX") + ")";
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The object's own flags, then those every object file of it shares: the build type's
// optimisation, the project's -ffp-contract=off (CMakeLists.txt: doubles must not depend on
// the machine), position-independent code, and nothing exported but the entry.
std::vector<std::string> flags_of(std::initializer_list<const char*> own) {
  std::vector<std::string> f(own.begin(), own.end());
  for (const std::string& w : split_words(MPO_PLUGIN_BUILD_FLAGS)) f.push_back(w);
  for (const char* flag : {"-ffp-contract=off", "-fPIC", "-fvisibility=hidden"}) f.push_back(flag);
  return f;
}

}  // namespace

PluginToolchain find_plugin_toolchain() {
  const Candidate c = candidate();
  const ProcessResult version = run_process({c.program, "--version"});
  if (!version.started) throw std::runtime_error(tried_message(c, "cannot be run (" + version.output + ")"));
  if (version.exit_code != 0)
    throw std::runtime_error(tried_message(c, "`--version` exits " + std::to_string(version.exit_code)));
  PluginToolchain t;
  t.compiler = c.program;
  t.chosen_by = c.chosen_by;
  t.version = version.output;
  t.generated_flags = flags_of({"-std=c++98", "-pedantic", "-Wno-long-long", "-Wall", "-Wextra", "-Wconversion", "-Werror"});
  t.entry_flags = flags_of({"-std=c++17", "-Wall", "-Wextra", "-Wpedantic", "-Werror"});
  // -Bsymbolic: the object's own functions (the generated namespace, the runtime's inline
  // ones) bind inside it, never to same-named ones compiled into mpo.
  t.link_flags = flags_of({"-shared", "-Wl,-Bsymbolic"});
  return t;
}

}  // namespace mpo::verify
