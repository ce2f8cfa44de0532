#include "peripherals/gps_line.hpp"

#include <algorithm>

namespace mpo::sim {

uint64_t GpsLine::send(const std::string& text, uint64_t start_us) {
  // Exact bit timing: octet k of a burst ends (k + 1) * 10 / baud seconds after its start.
  const uint64_t start = std::max(start_us, free_at_us_);
  for (std::size_t k = 0; k < text.size(); ++k)
    queue_.push_back({start + (k + 1) * 10u * 1000000u / baud_, static_cast<uint16_t>(static_cast<unsigned char>(text[k]))});
  free_at_us_ = queue_.empty() ? start : queue_.back().arrives_us;
  return free_at_us_;
}

void GpsLine::advance(uint64_t now_us, SciModel& sci) {
  while (next_ < queue_.size() && queue_[next_].arrives_us <= now_us) {
    const auto fault = faults_.find(next_);
    sci.receive(queue_[next_].octet, baud_, fault == faults_.end() ? LineFlags{} : fault->second);
    ++next_;
  }
}

}  // namespace mpo::sim
