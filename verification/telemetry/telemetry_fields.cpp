#include "telemetry_fields.hpp"

#include <cmath>

#include "model/rotations/rotations.hpp"
#include "target/loop/firmware_loop.hpp"

namespace mpo::verify {

namespace {

struct NamedBit {
  uint16_t mask;
  const char* name;
};

// The generated step's Outputs::status (FRAME.md); the generator has no named constants.
const NamedBit kStatusBits[] = {
    {0x0001u, "gyro_held"}, {0x0002u, "accel_used"}, {0x0004u, "heading_used"},
    {0x0008u, "gps_in_use"}, {0x0010u, "saturated"}};

// The loop's own enum, so that a new fault cannot be misnamed here.
const NamedBit kFaultBits[] = {{mpo_fw::fault_imu_sample_rejected, "imu_sample_rejected"},
                               {mpo_fw::fault_imu_lost, "imu_lost"},
                               {mpo_fw::fault_imu_boot, "imu_boot"},
                               {mpo_fw::fault_imu_register_readback, "imu_register_readback"},
                               {mpo_fw::fault_period_missed, "period_missed"},
                               {mpo_fw::fault_telemetry_dropped, "telemetry_dropped"},
                               {mpo_fw::fault_gps_line_errors, "gps_line_errors"}};

template <std::size_t N>
std::string bit_names(uint16_t bits, const NamedBit (&names)[N]) {
  std::string out;
  for (unsigned k = 0; k < 16; ++k) {
    const uint16_t mask = static_cast<uint16_t>(1u << k);
    if (!(bits & mask)) continue;
    std::string name = "bit" + std::to_string(k);
    for (const NamedBit& b : names)
      if (b.mask == mask) name = b.name;
    out += (out.empty() ? "" : "+") + name;
  }
  return out.empty() ? "none" : out;
}

double word_value(const mpo_fw::TelemetryFrame& frame, unsigned k) {
  return std::ldexp(static_cast<double>(frame.attitude[k]), -static_cast<int>(frame.fraction_bits));
}

Euler frame_euler(const mpo_fw::TelemetryFrame& frame) {
  if (frame.attitude_words == mpo_fw::kTelemetryEulerAttitudeWords) {
    Euler e;
    e.roll = word_value(frame, 0);
    e.pitch = word_value(frame, 1);
    e.yaw = word_value(frame, 2);
    return e;
  }
  const Quat q(word_value(frame, 0), word_value(frame, 1), word_value(frame, 2), word_value(frame, 3));
  return euler_from_quat(quat_normalized(q));
}

}  // namespace

AttitudeDegrees attitude_degrees(const mpo_fw::TelemetryFrame& frame) {
  const Euler e = frame_euler(frame);
  AttitudeDegrees d;
  d.roll = e.roll * kRadToDeg;
  d.pitch = e.pitch * kRadToDeg;
  d.heading = std::fmod(e.yaw * kRadToDeg + 360.0, 360.0);
  return d;
}

std::string status_bit_names(uint16_t status_bits) { return bit_names(status_bits, kStatusBits); }

std::string fault_bit_names(uint16_t fault_bits) { return bit_names(fault_bits, kFaultBits); }

}  // namespace mpo::verify
