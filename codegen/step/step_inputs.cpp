#include "codegen/step/step_inputs.hpp"

#include <cstdint>

namespace mpo::ir {

namespace {

// Any int16_t count, saturated (and counted) into the declared range [min_count,
// max_count] first (body_inputs.hpp, declared_range_counts, does the same in the
// reference): a healthy sensor never leaves it, and every range the analysis proves, on
// which the formats and the operations emitted without an overflow test rest, then holds
// whatever the SPI bus delivers.
std::array<int, 3> triad_inputs(Graph& g, const char* name, const TriadSpec& spec) {
  std::array<int, 3> ids{};
  const char* axes[] = {"_x", "_y", "_z"};
  for (int i = 0; i < 3; ++i) {
    const int raw = g.input(std::string(name) + axes[i], Interval{double(INT16_MIN), double(INT16_MAX)});
    ids[static_cast<size_t>(i)] = g.clamp(raw, Interval{double(spec.min_count), double(spec.max_count)});
  }
  return ids;
}

// C_s^b * (counts * lsb) - offset: the LSB folds into the mounting matrix's constants.
NodeMatrix to_body(Graph& g, const std::array<int, 3>& counts, double lsb, const Mat3& mounting,
                   const Vec3& offset = Vec3::Zero()) {
  NodeMatrix v = constant_matrix(g, 3, 1, 0.0);
  for (int r = 0; r < 3; ++r) {
    int sum = g.constant(offset(r) == 0.0 ? 0.0 : -offset(r));  // never -0.0: the same node as before
    for (int c = 0; c < 3; ++c) sum = g.add(sum, g.mul(g.constant(mounting(r, c) * lsb), counts[static_cast<size_t>(c)]));
    v(r, 0) = sum;
  }
  return v;
}

// [magnetometer] (SCHEMA.md): C_s^b S (counts * lsb - b) = (C_s^b S lsb) counts - C_s^b S b,
// so the calibration costs only the offset constants. An uncalibrated configuration takes
// the plain path and keeps the nodes (and generated files) it had.
NodeMatrix mag_to_body(Graph& g, const std::array<int, 3>& counts, const EstimatorConfig& config) {
  const MagnetometerCalibration& cal = config.magnetometer;
  if (cal.is_identity()) return to_body(g, counts, config.sensor.mag.lsb, config.mounting);
  const Mat3 m = config.mounting * cal.soft_iron;
  return to_body(g, counts, config.sensor.mag.lsb, m, m * cal.offset);
}

}  // namespace

StepInputs make_step_inputs(Graph& g, const EstimatorConfig& config) {
  StepInputs in;
  in.gyro_counts = triad_inputs(g, "gyro", config.sensor.gyro);
  in.accel_counts = triad_inputs(g, "accel", config.sensor.accel);
  in.mag_counts = triad_inputs(g, "mag", config.sensor.mag);
  in.gyro_valid = g.flag_input("gyro_valid");
  in.accel_valid = g.flag_input("accel_valid");
  in.mag_valid = g.flag_input("mag_valid");
  in.gps_valid = g.flag_input("gps_valid");
  in.gps_speed_centiknots = g.input("gps_speed_centiknots", Interval{0.0, 100000.0});
  in.gps_course_centideg = g.input("gps_course_centideg", Interval{0.0, 35999.0});
  in.gps_age_samples = g.input("gps_age_samples", Interval{0.0, 65535.0});
  in.gyro = to_body(g, in.gyro_counts, config.sensor.gyro.lsb, config.mounting);
  in.accel = to_body(g, in.accel_counts, config.sensor.accel.lsb, config.mounting);
  in.mag = mag_to_body(g, in.mag_counts, config);
  return in;
}

std::map<std::string, double> step_input_values(const SensorCounts& s) {
  std::map<std::string, double> v;
  const char* axes[] = {"_x", "_y", "_z"};
  for (int i = 0; i < 3; ++i) {
    v[std::string("gyro") + axes[i]] = s.gyro[i];
    v[std::string("accel") + axes[i]] = s.accel[i];
    v[std::string("mag") + axes[i]] = s.mag[i];
  }
  v["gyro_valid"] = s.gyro_valid;
  v["accel_valid"] = s.accel_valid;
  v["mag_valid"] = s.mag_valid;
  v["gps_valid"] = s.gps.valid;
  v["gps_speed_centiknots"] = s.gps.speed_centiknots;
  v["gps_course_centideg"] = s.gps.course_centideg;
  v["gps_age_samples"] = s.gps.age_samples;
  return v;
}

}  // namespace mpo::ir
