#include "fix_tracker.hpp"

namespace mpo_fw {

FixTracker::FixTracker() {
  input_.valid = 0;
  input_.is_new = 0;
  input_.speed_centiknots = 0;
  input_.course_centideg = 0;
  input_.age_samples = kGpsAgeNever;
}

const GpsInput& FixTracker::advance(bool fresh, const NmeaFix& fix) {
  if (fresh) {
    input_.valid = fix.valid;
    input_.is_new = 1;
    input_.speed_centiknots = fix.speed_centiknots;
    input_.course_centideg = fix.course_centideg;
    input_.age_samples = 0;
    return input_;
  }
  input_.is_new = 0;
  if (input_.age_samples != kGpsAgeNever && input_.age_samples < kGpsAgeMax) ++input_.age_samples;
  return input_;
}

}  // namespace mpo_fw
