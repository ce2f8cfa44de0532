// Each signal's Q format and headroom for one configuration over every log it ran on: the
// tightest (smallest) headroom seen, the largest value, the saturations summed.
#pragma once

#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"

namespace mpo::report {

// Signals in the order of their first run; empty when the configuration has no run.
std::vector<verify::SignalHeadroom> merged_headroom(const verify::VerifyRun& run, const std::string& configuration);

// The states and the `tightest` non-state signals of smallest headroom, ascending.
std::vector<verify::SignalHeadroom> headroom_selection(const std::vector<verify::SignalHeadroom>& signals,
                                                       std::size_t tightest);

}  // namespace mpo::report
