// Edge scenarios (issue 4): short, deterministic logs with truth that push the estimators
// to the corners the paper's two field tests never reach: pitch through +-90 deg, rates at
// the gyro's full scale, sensors beyond their range, 60 s without GPS, a long standstill, a
// magnetic disturbance, a stuck gyro and all-zero accelerometer or magnetometer. Each is the
// scenario simulator (scenario.hpp) along a trajectory of its own, or one of its scenarios,
// post-processed where the simulator has no knob (a held or zeroed triad, a field offset).
// What each scenario does, with its numbers: model/simulator/README.md, "Edge scenarios".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/log/log.hpp"

namespace mpo {

// The names, all prefixed "edge_", in a fixed order.
std::vector<std::string> edge_scenario_names();
bool is_edge_scenario(const std::string& name);

// One line: what the scenario exercises. Throws like simulate_edge for an unknown name.
std::string edge_scenario_description(const std::string& name);

// The interval of the scenario's event, in s from the log's start: the loop, the full-scale
// legs, the saturating shake and spin, the GPS loss, the disturbance, the fault (stuck or
// zero sensor, to the end of the log). Expectations speak of "during" and "after" it.
struct EdgeWindow {
  double start = 0.0;
  double end = 0.0;
};
EdgeWindow edge_scenario_window(const std::string& name);

// The log at `sample_rate_hz`, with truth. Deterministic for a given seed.
// Throws std::invalid_argument for an unknown name (listing the valid ones) or a bad rate.
Log simulate_edge(const std::string& name, double sample_rate_hz, uint64_t seed = 1);

}  // namespace mpo
