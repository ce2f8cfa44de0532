// The one thing a configuration's shared object exports (issue 17): a table of plain
// function pointers over an opaque State, so that `mpo verify` can step a configuration
// that is not compiled into it. The object and `mpo` are built by the same compiler from
// the same sources, so SensorCounts crosses as it is; the version and the sizes are
// checked when it is loaded, so that an object built against other sources is refused
// rather than stepped. Included by step_plugin_entry.cpp (in the object) and by
// step_plugin.cpp (in mpo); C++17 and the standard library's fixed-width types only.
#pragma once

#include <cstddef>
#include <cstdint>

#include "model/log/sensor_counts.hpp"

namespace mpo::verify::plugin {

// Raised whenever the table or what its functions read and write changes.
constexpr int kAbiVersion = 1;

// The exported function's name, and its type.
constexpr const char* kEntrySymbol = "mpo_step_plugin_table";

struct StepTable {
  int abi_version;
  std::size_t sensor_counts_bytes;  // sizeof(SensorCounts) where the object was built
  const char* name;                 // the generated namespace
  std::size_t state_bytes;          // sizeof(State)
  int state_count;                  // words state_words writes
  int attitude_count;               // attitude words of Outputs (3: Euler form)
  const int* attitude_q;            // their fractional bits
  int counter_count;                // per saturating signal, then unexpected overflows
  void* (*create)();                // a zeroed State
  void (*destroy)(void* state);
  void (*init)(void* state, const SensorCounts* counts);
  // Writes the attitude words, then status, then saturations: attitude_count + 2 words.
  void (*step)(void* state, const SensorCounts* counts, int32_t* words);
  void (*state_words)(const void* state, int32_t* words);
  void (*counters)(const void* state, uint16_t* counters);
};

using EntryFunction = const StepTable* (*)();

}  // namespace mpo::verify::plugin
