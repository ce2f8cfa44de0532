// A log's GPS fixes as the Garmin GPS 35 would send them (issue 5): one $GPRMC per fix,
// speed and course with two decimals so that the firmware's parser recovers the log's
// 0.01 kn and 0.01 deg words exactly, UTC from the sample time, the XOR checksum.
#pragma once

#include <string>

#include "model/log/sensor_counts.hpp"

namespace mpo::sim {

// time_s: seconds since 00:00:00 UTC of the fix.
std::string rmc_sentence(const GpsFixCounts& fix, double time_s);

}  // namespace mpo::sim
