// The generated step called directly on a log's counts and on the GPS fixes at the samples
// the line's timing says they arrived (a fix is new in the first sample processed after its
// last octet arrived): the independent side of the firmware-in-the-loop tests.
#pragma once

#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "model/log/quantize.hpp"
#include "peripherals/firmware_rig.hpp"

namespace mpo::sim::fil {

// The step called directly; returns every sample's attitude words.
template <class E>
std::vector<std::vector<int32_t>> direct_attitudes(const mpo::QuantizedLog& log, const FirmwareRun& run,
                                                  const std::set<std::size_t>& invalid_imu = {}) {
  std::vector<std::size_t> fresh_fix(log.inputs.size(), SIZE_MAX);  // sample -> index into the fixes
  std::size_t k = 0;
  for (std::size_t i = 0; i < run.fix_arrival_us.size(); ++i) {
    while (k < run.sample_us.size() && run.sample_us[k] < run.fix_arrival_us[i]) ++k;
    if (k < fresh_fix.size()) fresh_fix[k] = i;
  }
  typename E::State state;
  typename E::Inputs in;
  std::memset(&in, 0, sizeof in);
  in.gps.age_samples = 0xFFFF;
  const auto imu = [&](std::size_t s) {
    for (int a = 0; a < 3; ++a) {
      in.gyro[a] = log.inputs[s].gyro[a];
      in.accel[a] = log.inputs[s].accel[a];
      in.mag[a] = log.inputs[s].mag[a];
    }
    const bool valid = invalid_imu.count(s) == 0;  // a rejected sample: zeros, invalid (firmware_loop.hpp)
    for (int a = 0; a < 3; ++a)
      if (!valid) in.gyro[a] = in.accel[a] = in.mag[a] = 0;
    in.gyro_valid = in.accel_valid = in.mag_valid = valid;
  };
  imu(0);
  E::init(&state, &in);
  std::vector<std::vector<int32_t>> out;
  typename E::Outputs o;
  for (std::size_t s = 0; s < log.inputs.size(); ++s) {
    imu(s);
    if (fresh_fix[s] != SIZE_MAX) {
      const mpo::GpsFixCounts& f = log.inputs[run.fix_log_sample[fresh_fix[s]]].gps;
      in.gps.valid = f.valid;
      in.gps.is_new = true;
      in.gps.speed_centiknots = f.speed_centiknots;
      in.gps.course_centideg = f.course_centideg;
      in.gps.age_samples = 0;
    } else {
      in.gps.is_new = false;
      if (in.gps.age_samples != 0xFFFF && in.gps.age_samples < 0xFFFE) ++in.gps.age_samples;
    }
    E::step(&state, &in, &o);
    out.emplace_back(o.attitude, o.attitude + E::attitude_words());
  }
  return out;
}

// Telemetry frames whose attitude (the step's words recovered by the arithmetic shift of
// FRAME.md) differs from the direct step's, sample by sample; *first describes the first.
inline std::size_t telemetry_mismatches(const FirmwareRun& run, const std::vector<std::vector<int32_t>>& direct,
                                        int (*attitude_q)(unsigned), std::string* first) {
  std::size_t mismatches = 0;
  if (run.frames.size() != direct.size()) {
    *first = std::to_string(run.frames.size()) + " frames for " + std::to_string(direct.size()) + " samples";
    return direct.size();
  }
  for (std::size_t k = 0; k < direct.size(); ++k) {
    const mpo_fw::TelemetryFrame& f = run.frames[k];
    for (std::size_t j = 0; j < direct[k].size(); ++j) {
      const int32_t word = f.attitude[j] >> (f.fraction_bits - attitude_q(static_cast<unsigned>(j)));
      if (word == direct[k][j] && f.sequence == static_cast<uint16_t>(k)) continue;
      if (mismatches++ == 0)
        *first = "sample " + std::to_string(k) + " (frame " + std::to_string(f.sequence) + ") word " + std::to_string(j) +
                 ": telemetry " + std::to_string(word) + ", direct step " + std::to_string(direct[k][j]);
    }
  }
  return mismatches;
}

}  // namespace mpo::sim::fil
