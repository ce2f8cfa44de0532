// Test support: an environment variable set (or removed) for the rest of a scope, then
// restored, for tests of what reads the environment and of the children they start.
// Not thread safe (setenv): use it where the test runs alone.
#pragma once

#include <optional>
#include <string>

namespace mpo::testing {

class ScopedEnvironment {
 public:
  // value std::nullopt: the variable is removed.
  ScopedEnvironment(std::string name, const std::optional<std::string>& value);
  ~ScopedEnvironment();
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

}  // namespace mpo::testing
