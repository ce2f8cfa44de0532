// A configuration's shared object (issue 17) loaded and wrapped as a GeneratedStep, so the
// back-to-back engine steps it exactly as it steps the code compiled into mpo.
#pragma once

#include <functional>
#include <string>

#include "backtoback/generated_steps.hpp"

namespace mpo::verify {

// dlopens `path` (RTLD_NOW | RTLD_LOCAL: nothing of it joins the global namespace) and
// checks its table: the ABI version, sizeof(SensorCounts) and the name `expected_name`.
// Throws std::runtime_error naming the path and what is wrong. Each call of the factory
// gives a GeneratedStep with its own State; the object stays loaded while any exists.
std::function<GeneratedStep()> step_plugin_factory(const std::string& path, const std::string& expected_name);

}  // namespace mpo::verify
