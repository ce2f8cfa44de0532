// The GPS input of the generated step (DESIGN.md 5.2 item 1) from the fixes the NMEA
// parser accepts: a fix is new in the sample in which its last octet arrived, and its age
// counts the samples since then, saturating at 0xFFFE; 0xFFFF means no fix yet (the same
// rule as the host's quantized logs, model/log/quantize.cpp).
#ifndef MPO_TARGET_LOOP_FIX_TRACKER_HPP
#define MPO_TARGET_LOOP_FIX_TRACKER_HPP

#include <stdint.h>

#include "target/gps/nmea_parser.hpp"

namespace mpo_fw {

struct GpsInput {
  uint16_t valid;
  uint16_t is_new;
  int32_t speed_centiknots;
  int32_t course_centideg;
  uint16_t age_samples;
};

const uint16_t kGpsAgeNever = 0xFFFFu;
const uint16_t kGpsAgeMax = 0xFFFEu;

class FixTracker {
 public:
  FixTracker();
  // Call once per sample, after draining the receiver: `fresh` is true when at least one
  // fix was accepted in this sample (the newest is `fix`).
  const GpsInput& advance(bool fresh, const NmeaFix& fix);
  const GpsInput& input() const { return input_; }

 private:
  GpsInput input_;
};

}  // namespace mpo_fw

#endif
