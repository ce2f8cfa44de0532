// The expected behaviour of each edge scenario (model/simulator/edge_scenarios.hpp, issue 4),
// asserted on one run of one estimator: finite, no unexpected overflow, and per scenario
// the bounds on the attitude error against truth that README.md states. The thresholds are
// committed data (edge_expectations.toml), not code.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "model/log/log.hpp"
#include "model/log/quantize.hpp"

namespace mpo::verify {

// One run on an edge scenario, as the back-to-back engine has it.
struct EdgeTrace {
  const Log* log = nullptr;                  // truth and times
  const QuantizedLog* quantized = nullptr;   // sensor saturation counts (model/log/quantize.hpp)
  std::string estimator, form;               // "mpo"/"ekf", "quat"/"euler"
  const std::vector<Quat>* reference = nullptr;  // double reference attitude after each sample
  const std::vector<Quat>* fixed = nullptr;      // bit-true attitude after each sample
  bool all_finite = true;                    // every reference value finite, every word in its format
  uint32_t unexpected_overflows = 0;
};

// Thresholds by "<scenario>.<key>" (edge_expectations.toml).
struct EdgeThresholds {
  std::string source;                        // the file they came from
  std::map<std::string, double> values;
  double at(const std::string& scenario, const std::string& key) const;
};

// Reads the file; every key the expectations use must be there, a number > 0, and no other
// key may be (a typo would otherwise be silently ignored). Throws std::runtime_error
// naming the file and the dotted key.
EdgeThresholds load_edge_thresholds(const std::string& path);
// The committed edge_expectations.toml (its path is compiled in), read once.
const EdgeThresholds& default_edge_thresholds();

// The expectations of `scenario` on the trace, each with what was measured. Throws
// std::invalid_argument for an unknown scenario, a missing pointer, series of different
// lengths, a log without truth, or an unknown estimator or form.
std::vector<Expectation> edge_expectations(const std::string& scenario, const EdgeTrace& trace);
std::vector<Expectation> edge_expectations(const std::string& scenario, const EdgeTrace& trace,
                                           const EdgeThresholds& thresholds);

}  // namespace mpo::verify
