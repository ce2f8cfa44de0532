#include "report/headroom.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mpo::report {
namespace {

// NaN compares false both ways; a signal never seen must not look tighter than a real one.
double comparable(double headroom) { return std::isnan(headroom) ? INFINITY : headroom; }

void merge_into(verify::SignalHeadroom& into, const verify::SignalHeadroom& s) {
  into.max_abs_seen = std::max(into.max_abs_seen, s.max_abs_seen);
  into.headroom_bits = std::min(comparable(into.headroom_bits), comparable(s.headroom_bits));
  into.saturations += s.saturations;
}

}  // namespace

std::vector<verify::SignalHeadroom> merged_headroom(const verify::VerifyRun& run, const std::string& configuration) {
  std::vector<verify::SignalHeadroom> merged;
  std::map<std::string, std::size_t> index;
  for (const auto& r : run.runs) {
    if (r.configuration != configuration) continue;
    for (const auto& s : r.signals) {
      const auto found = index.find(s.name);
      if (found == index.end()) {
        index.emplace(s.name, merged.size());
        merged.push_back(s);
      } else {
        merge_into(merged[found->second], s);
      }
    }
  }
  return merged;
}

std::vector<verify::SignalHeadroom> headroom_selection(const std::vector<verify::SignalHeadroom>& signals,
                                                       std::size_t tightest) {
  std::vector<verify::SignalHeadroom> states, others;
  for (const auto& s : signals) (s.is_state ? states : others).push_back(s);
  const auto by_headroom = [](const auto& a, const auto& b) {
    return comparable(a.headroom_bits) < comparable(b.headroom_bits);
  };
  std::stable_sort(others.begin(), others.end(), by_headroom);
  if (others.size() > tightest) others.resize(tightest);
  std::stable_sort(states.begin(), states.end(), by_headroom);
  states.insert(states.end(), others.begin(), others.end());
  return states;
}

}  // namespace mpo::report
