#pragma once
// A decoded frame's fields read for a person: the attitude in degrees whichever form the
// configuration has, and the status and fault bits by name (target/telemetry/FRAME.md).
#include <cstdint>
#include <string>

#include "target/telemetry/telemetry_frame.hpp"

namespace mpo::verify {

struct AttitudeDegrees {
  double roll = 0.0;
  double pitch = 0.0;
  double heading = 0.0;  // yaw in [0, 360)
};

// Euler ZYX angles of the frame's attitude: the Euler form's words directly (radians), the
// quaternion form's w, x, y, z normalized and converted.
AttitudeDegrees attitude_degrees(const mpo_fw::TelemetryFrame& frame);

// The set bits joined by '+', "none" when none is set; a bit without a name is "bit<k>".
std::string status_bit_names(uint16_t status_bits);
std::string fault_bit_names(uint16_t fault_bits);

}  // namespace mpo::verify
