// The Garmin GPS 35's serial output as the SCI receives it (issue 5): NMEA text sent
// octet after octet at the line's baud (8N1: 10 bit times per octet), each octet delivered
// to the SCI when its stop bit ends, with injectable framing and parity errors on chosen
// octets.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "peripherals/sci_model.hpp"

namespace mpo::sim {

class GpsLine : public SerialSource {
 public:
  explicit GpsLine(uint32_t baud = 4800) : baud_(baud) {}

  // Queues `text` to start at `start_us` or when the line is free, whichever is later.
  // Returns the time at which its last octet has arrived.
  uint64_t send(const std::string& text, uint64_t start_us);
  // A fault on the octet with this index in the whole stream (0 = the first ever sent).
  void inject(std::size_t octet_index, LineFlags flags) { faults_[octet_index] = flags; }

  void advance(uint64_t now_us, SciModel& sci) override;
  uint64_t octet_us() const { return 10u * 1000000u / baud_; }  // 2083 us at 4800 baud

 private:
  struct Timed {
    uint64_t arrives_us;
    uint16_t octet;
  };
  uint32_t baud_;
  std::vector<Timed> queue_;
  std::size_t next_ = 0;
  uint64_t free_at_us_ = 0;
  std::map<std::size_t, LineFlags> faults_;
};

}  // namespace mpo::sim
