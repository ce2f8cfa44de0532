// The host-built generated configurations behind one interface, so the back-to-back engine
// and the bit-exact, mutation and trap tests drive any of them by name: init and step on a sample's integer inputs,
// then read every state word and counter. Whichever build of generated/ the executable
// links (plain, or with MPO_FIXED_TRAP) is the one these wrap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/log/sensor_counts.hpp"

namespace mpo::verify {

struct GeneratedStep {
  std::string name;
  std::function<void(const SensorCounts&)> init;
  std::function<std::vector<int32_t>(const SensorCounts&)> step;  // the outputs' words, status, saturations
  std::function<std::vector<int32_t>()> state_words;
  std::function<std::vector<uint16_t>()> counters;  // per saturating signal, then unexpected
  std::vector<int> attitude_q;  // fractional bits of the output attitude words (3: Euler form)
  std::size_t state_bytes = 0;  // sizeof(State) in this build
};

// Every configuration in generated/, in the order of generated_configurations.inc. Each
// owns its State, so two calls give independent instances.
std::vector<GeneratedStep> generated_steps();

// The one compiled-in configuration of that name, with a State of its own; throws
// std::runtime_error when it is not compiled in.
GeneratedStep generated_step(const std::string& name);

}  // namespace mpo::verify
