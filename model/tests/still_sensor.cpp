#include "still_sensor.hpp"

#include <cmath>

#include "model/rotations/rotations.hpp"

namespace mpo::testing_support {

Vec3 still_field_ned(double declination) {
  const double dip = 60.0 * kDegToRad;
  return 50.0 * Vec3(std::cos(dip) * std::cos(declination), std::cos(dip) * std::sin(declination), std::sin(dip));
}

int16_t count_of(double value, const TriadSpec& t) { return static_cast<int16_t>(std::lround(value / t.lsb)); }

SensorCounts still_counts(const EstimatorConfig& c, const Quat& q, const Vec3& gyro, const Vec3& field) {
  const Mat3 C_nb = dcm_from_quat(q).transpose();
  const Vec3 f = C_nb * Vec3(0.0, 0.0, -9.80665);
  const Vec3 m = C_nb * field;
  SensorCounts s;
  for (int i = 0; i < 3; ++i) {
    s.gyro[i] = count_of(gyro(i), c.sensor.gyro);
    s.accel[i] = count_of(f(i), c.sensor.accel);
    s.mag[i] = count_of(m(i), c.sensor.mag);
  }
  s.gyro_valid = s.accel_valid = s.mag_valid = true;
  return s;
}

Vec3 quantized_gyro(const EstimatorConfig& c, const Vec3& w) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) out(i) = count_of(w(i), c.sensor.gyro) * c.sensor.gyro.lsb;
  return out;
}

}  // namespace mpo::testing_support
