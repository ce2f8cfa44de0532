// The step's attitude words in the telemetry frame (target/telemetry/FRAME.md): one Q
// format for all words, the finest of the step's (attitude_q), each word scaled up to it
// exactly (multiplied by a power of two; the Euler angles' Q28 words fit Q29 since |angle|
// <= pi < 4), so that the receiver recovers the step's words bit for bit by an arithmetic
// right shift of (fraction_bits - attitude_q[k]).
#ifndef MPO_TARGET_LOOP_TELEMETRY_ATTITUDE_HPP
#define MPO_TARGET_LOOP_TELEMETRY_ATTITUDE_HPP

#include <stdint.h>

#include "target/telemetry/telemetry_frame.hpp"

namespace mpo_fw {

template <class Estimator>
void fill_telemetry_attitude(const int32_t* words, TelemetryFrame* frame) {
  const unsigned n = Estimator::attitude_words();
  int finest = 0;
  for (unsigned k = 0; k < n; ++k)
    if (Estimator::attitude_q(k) > finest) finest = Estimator::attitude_q(k);
  frame->attitude_words = static_cast<uint16_t>(n);
  frame->fraction_bits = static_cast<uint16_t>(finest);
  for (unsigned k = 0; k < kTelemetryMaxAttitudeWords; ++k) frame->attitude[k] = 0;
  for (unsigned k = 0; k < n; ++k) {
    const int64_t scaled = static_cast<int64_t>(words[k]) * (static_cast<int64_t>(1) << (finest - Estimator::attitude_q(k)));
    const int64_t hi = 2147483647LL, lo = -2147483647LL - 1LL;
    frame->attitude[k] = static_cast<int32_t>(scaled > hi ? hi : (scaled < lo ? lo : scaled));
  }
}

}  // namespace mpo_fw

#endif
