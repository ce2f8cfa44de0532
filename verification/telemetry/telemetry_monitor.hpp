#pragma once
// The live summary of `mpo telemetry`: counts over the stream so far and the last frame,
// formatted as the one line it prints each second.
#include <cstdint>
#include <optional>
#include <string>

#include "target/telemetry/telemetry_frame.hpp"
#include "telemetry_decoder.hpp"

namespace mpo::verify {

class TelemetryMonitor {
 public:
  // Counts the frame and the sequence numbers skipped since the previous one (frames lost
  // on the line or dropped by the firmware).
  void add(const mpo_fw::TelemetryFrame& frame);
  uint64_t frames() const { return frames_; }
  uint64_t lost() const { return lost_; }
  // "<s> s: frames N (lost L), CRC errors C, other rejects R, garbage octets G | <last frame>"
  std::string line(double elapsed_s, const TelemetryRejections& rejections) const;

 private:
  std::string last_frame_text() const;

  uint64_t frames_ = 0;
  uint64_t lost_ = 0;
  std::optional<mpo_fw::TelemetryFrame> last_;
};

}  // namespace mpo::verify
