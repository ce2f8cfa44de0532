// The estimator and sensor configuration schema (TOML, see model/config/SCHEMA.md).
// The [fixed_point] table holds the generator's keys (issue 3).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "model/core/types.hpp"

namespace mpo {

enum class EstimatorKind { mpo, ekf };
enum class Form { quat, euler };
enum class GainForm { literal, reduced };  // DESIGN.md 5.3

// Laguerre parameters of the dual inputs, one entry per measurement channel
// (4 for the quaternion form, 3 for the Euler form; Tables 2 and 5).
struct LaguerreParams {
  std::vector<double> a;  // poles, each in [0, 1)
  std::vector<int> N;     // term counts, each >= 1
};

struct MpoParams {
  int Np = 1;                       // prediction horizon
  Vec3 Q = Vec3::Constant(1e-4);    // per gyro axis, (rad/s)^2 (eq. 83)
  LaguerreParams quat, euler;
  std::vector<double> R_quat;       // 4 entries (eq. 83)
  std::vector<double> R_euler;      // 3 entries, rad^2
  GainForm gain_form = GainForm::reduced;
  // Issue 6: three gyro-bias states appended to the paper's (SCHEMA.md [mpo]).
  bool bias = false;
  double Q_bias = 1e-5;              // (rad/s)^2 per step, the bias random walk's weight
  double bias_limit = 5.0 * kDegToRad;  // rad/s, each bias held within it
};

struct EkfParams {
  Vec3 Q = Vec3::Constant(1e-4);    // gyro noise per axis, (rad/s)^2
  std::vector<double> R_quat;       // 4 entries
  std::vector<double> R_euler;      // 3 entries, rad^2
  Vec3 P0_sigma = Vec3(5.0, 5.0, 10.0) * kDegToRad;  // initial roll, pitch, yaw 1-sigma, rad
  // p_max = p_max_multiple * (steady-state variance), ekf_bounds.hpp: how far P may grow
  // before its clamp holds it; each factor of 2 costs P's words a bit at steady state.
  double p_max_multiple = 100.0;
  // Issue 6: three gyro-bias states appended to the paper's (SCHEMA.md [ekf]), as [mpo]'s.
  bool bias = false;
  double Q_bias = 1e-9;                      // (rad/s)^2 per step, the bias random walk's variance
  double P0_bias_sigma = 1.0 * kDegToRad;    // rad/s, the initial bias 1-sigma
  double bias_limit = 5.0 * kDegToRad;       // rad/s, each bias held within it
};

// One sensor triad: SI value = count * lsb; counts saturate to [min_count, max_count].
// The sensor keys' units (SCHEMA.md [sensor]) in SI. The ADIS16407 data sheet's "g" is
// standard gravity, 9.80665 m/s^2 (not the configured local gravity, which only sets the
// accelerometer gate).
constexpr double kMs2PerMg = 1e-3 * 9.80665;
constexpr double kUtPerMgauss = 0.1;  // 1 gauss = 100 uT

struct TriadSpec {
  double lsb = 1.0;
  int min_count = -8192;
  int max_count = 8191;
};

struct SensorSpec {
  std::string name = "ADIS16407";
  TriadSpec gyro;   // lsb in rad/s
  TriadSpec accel;  // lsb in m/s^2
  TriadSpec mag;    // lsb in uT
};

struct MeasurementParams {
  double gravity = 9.80665;                // m/s^2
  double accel_gate = 0.15;                // accel channels skipped when | |f|/g - 1 | > gate
  double pitch_limit = 85.0 * kDegToRad;   // Euler theta band; accel roll skipped beyond it
  double declination = 0.0;                // rad, added to magnetic heading (east positive)
  std::vector<double> swing = {0, 0, 0, 0, 0};  // A..E of eq. 81, rad
  bool centripetal = false;                // eq. 18 compensation with GPS velocity
};

// The vector observation model (issue 6): an error-state quaternion observer with gyro-bias
// states. Tilt is corrected from the accelerometer low-passed in the navigation frame (it
// survives acceleration that averages out), heading only from the magnetometer's horizontal
// component in the estimated frame (or GPS course), so neither leaks into the other. The
// gain is the MPO's (or the EKF's steady state) for the per-axis model
// [angle; bias](k+1) = [[1, -T], [0, 1]] [angle; bias](k) + noise, y = angle, computed once.
struct VectorChannel {
  double a = 0.5;   // Laguerre pole of the channel's dual input (MPO)
  int N = 2;        // Laguerre terms
  double R = 1.0;   // measurement weight (MPO) / noise variance (EKF), rad^2
};

struct VectorParams {
  int Np = 4;                    // MPO horizon; the bias gain needs Np >= 2
  double Q_gyro = 1e-4;          // gyro noise weight, (rad/s)^2
  double Q_bias = 1e-9;          // bias random-walk weight, (rad/s)^2 per step
  VectorChannel tilt, heading;   // the two nav-frame channel kinds (x, y share tilt)
  bool bias = true;              // estimate the gyro bias (3 states)
  double bias_limit = 5.0 * kDegToRad;     // rad/s, |b_i| clamp
  double accel_tau = 3.0;        // s, low-pass of the accelerometer in the nav frame
  double accel_gate = 0.5;       // samples with | |f|/g - 1 | above it skip the low-pass
  double heading_limit = 30.0 * kDegToRad;  // rad, innovation cap (outliers)
  double mag_norm_gate = 0.1;    // relative departure of |m| from the reference field
  double mag_dip_gate = 0.1;     // departure of sin(dip) from the reference
  double mag_hold = 20.0;        // s a disturbed field may suspend heading before it is taken as the new reference
  double mag_reference_tau = 30.0;  // s, reference field follows an undisturbed field
  double rest_gyro = 2.0 * kDegToRad;  // rad/s, |gyro| of every sample at rest (tested in counts)
  double rest_accel = 0.5;       // m/s^2, |f(k) - f(k-1)| of every sample at rest (in counts)
  double rest_time = 1.5;        // s of rest before the bias follows the gyro
  double rest_bias_tau = 2.0;    // s, how fast the bias follows the gyro at rest
};

enum class ObservationModel { paper, vector };

// Hard- and soft-iron calibration of the magnetometer ([magnetometer], as `mpo calibrate`
// writes it): m = S (counts * lsb - b) in the sensor frame, before the mounting rotation.
struct MagnetometerCalibration {
  Vec3 offset = Vec3::Zero();          // b, uT, sensor frame
  Mat3 soft_iron = Mat3::Identity();   // S, symmetric positive definite
  // No calibration: the inputs are used as they come (and hash as before the table existed).
  bool is_identity() const { return offset == Vec3::Zero() && soft_iron == Mat3::Identity(); }
};

struct GpsSwitchParams {
  double speed_on_kmh = 3.0;    // GPS course used at or above this ground speed
  double hysteresis_kmh = 0.5;  // ... and kept until speed drops below on - hysteresis
  double max_age_s = 2.0;       // a fix older than this is not used
};

// The generator's fixed-point choices (issue 3, DESIGN.md section 6): the [fixed_point]
// table of SCHEMA.md. The reference ignores them; codegen/ reads them.
// half_even: ties to the even neighbour (unbiased); half_up: IQmath _IQrmpy (adds half an
// LSB, ties up); floor: IQmath _IQmpy.
enum class FixedRounding { half_up, floor, half_even };
enum class OverflowPolicy { saturate, trap };  // saturate and count (target) / trap (host proofs)

struct FixedPointParams {
  bool present = false;  // the file (or its base) has a [fixed_point] table
  FixedRounding rounding = FixedRounding::half_even;  // the key is required; this is what the files state
  int headroom_bits = 1;  // >= 1 bit above every analysed range
  OverflowPolicy overflow = OverflowPolicy::saturate;
  // Error bounds each designed math function must meet, absolute (rad for atan2, asin).
  double atan2_max_error = 2e-8;
  double asin_max_error = 5e-8;
  double sincos_max_error = 2e-8;
  std::string profile;       // committed range profile as written ("" = none), relative path
  std::string profile_path;  // the same, resolved against the folder of the file that wrote it
};

struct EstimatorConfig {
  std::string name;             // preset or configuration name
  std::string source;           // the file it was read from
  EstimatorKind kind = EstimatorKind::mpo;
  Form form = Form::quat;
  double sample_rate_hz = 50.0;
  MpoParams mpo;
  EkfParams ekf;
  SensorSpec sensor;
  MeasurementParams measurement;
  GpsSwitchParams gps;
  ObservationModel model = ObservationModel::paper;  // [estimator] model
  VectorParams vector;                                 // [vector], used when model = vector
  Mat3 mounting = Mat3::Identity();  // C_s^b: sensor to body rotation
  MagnetometerCalibration magnetometer;
  FixedPointParams fixed_point;
  double sample_period() const { return 1.0 / sample_rate_hz; }
};

// A bad configuration: names the file, the line (0 when unknown) and the key.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

// A file may start from a preset with `base = "<preset>"` (one level; SCHEMA.md).
EstimatorConfig load_config(const std::string& path);
// The same with the presets for `base` taken from `preset_dir` instead of model/presets.
EstimatorConfig load_config(const std::string& path, const std::string& preset_dir);
// Presets live in model/presets/<name>.toml; the path is compiled in (MPO_PRESET_DIR).
EstimatorConfig load_preset(const std::string& name);
std::vector<std::string> preset_names();

const char* to_string(EstimatorKind kind);
const char* to_string(Form form);
const char* to_string(ObservationModel model);
const char* to_string(FixedRounding rounding);
const char* to_string(OverflowPolicy overflow);

}  // namespace mpo
