#include "testing/scoped_environment.hpp"

#include <cstdlib>
#include <utility>

namespace mpo::testing {

namespace {

void set_or_remove(const std::string& name, const std::optional<std::string>& value) {
  if (value) setenv(name.c_str(), value->c_str(), 1);
  else unsetenv(name.c_str());
}

}  // namespace

ScopedEnvironment::ScopedEnvironment(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
  if (const char* old = std::getenv(name_.c_str())) old_ = old;
  set_or_remove(name_, value);
}

ScopedEnvironment::~ScopedEnvironment() { set_or_remove(name_, old_); }

}  // namespace mpo::testing
