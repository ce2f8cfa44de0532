// The configuration `mpo tune` writes (issue 6): the input file's own TOML (its `base`
// and every key it set), with the tuned keys set to their new values and a header that
// says how they were found. `mpo generate --config` and load_config take it as it is.
#pragma once

#include <string>
#include <vector>

#include "tuning/tunable_parameters.hpp"

namespace mpo::tuning {

// The file's text. `source` is the input configuration's path; name replaces its `name`.
std::string tuned_config_text(const std::string& source, const std::string& name,
                              const std::vector<TunableParameter>& params, const std::vector<double>& values,
                              const std::string& header);

// Writes it atomically (nothing is left half-written) and checks that it loads.
void write_tuned_config(const std::string& path, const std::string& text);

}  // namespace mpo::tuning
