// The continuous parameters `mpo tune` may move (issue 6): each with its TOML key, bounds,
// and whether it is searched on a log scale (weights and time constants span decades).
// The optimizer works on u in [0, 1]^n; value = lo + u (hi - lo), or lo (hi/lo)^u on a log
// scale, so every coordinate has the same reach and Ipopt's bounds are simple boxes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/config/config.hpp"

namespace mpo::tuning {

struct TunableParameter {
  std::string key;   // dotted TOML key, e.g. "vector.tilt.R"
  double lo = 0.0;   // bounds in the file's unit
  double hi = 1.0;
  bool log_scale = false;
  // Sets the configuration from a value in the file's unit (all entries for an array key).
  std::function<void(EstimatorConfig&, double)> set;
  // The value in the file's unit (the first entry for an array key).
  std::function<double(const EstimatorConfig&)> get;
  int array_size = 0;  // 0: a scalar key; else the key is an array of this many equal entries

  double value_at(double u) const;
  double coordinate_of(double value) const;  // clamped into [0, 1]
};

// Every parameter the tuner knows, for the configuration's model and kind.
std::vector<TunableParameter> tunable_parameters(const EstimatorConfig& config);
// The defaults `mpo tune` searches when --params is not given.
std::vector<TunableParameter> default_parameters(const EstimatorConfig& config);
// The named ones; std::invalid_argument naming an unknown key and listing the known ones.
std::vector<TunableParameter> select_parameters(const EstimatorConfig& config, const std::vector<std::string>& keys);

}  // namespace mpo::tuning
