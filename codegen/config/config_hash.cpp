// Canonical text and FNV-1a hash of a configuration (see config_hash.hpp).
#include "codegen/config/config_hash.hpp"

#include <charconv>
#include <cstdio>
#include <vector>

namespace mpo::codegen {

namespace {

// Shortest text is not needed, only a fixed one: 17 significant digits identify every
// double (%.17g). std::to_chars does not depend on the C locale's decimal point.
std::string number_text(double v) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  return std::string(buffer, result.ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(u));
      out += escape;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// Lines `key = value`, one per field, in the order they are written.
class Canonical {
 public:
  void text(const char* key, const std::string& v) { line(key, quoted(v)); }
  void number(const char* key, double v) { line(key, number_text(v)); }
  void integer(const char* key, long long v) { line(key, std::to_string(v)); }
  void flag(const char* key, bool v) { line(key, v ? "true" : "false"); }
  void numbers(const char* key, const std::vector<double>& v) {
    std::vector<std::string> items;
    for (const double x : v) items.push_back(number_text(x));
    list(key, items);
  }
  void integers(const char* key, const std::vector<int>& v) {
    std::vector<std::string> items;
    for (const int x : v) items.push_back(std::to_string(x));
    list(key, items);
  }
  void vec3(const char* key, const Vec3& v) { numbers(key, {v.x(), v.y(), v.z()}); }
  void mat3(const char* key, const Mat3& m) {  // row-major
    std::vector<double> v;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) v.push_back(m(r, c));
    numbers(key, v);
  }
  void triad(const std::string& prefix, const TriadSpec& t) {
    number((prefix + ".lsb").c_str(), t.lsb);
    integer((prefix + ".min_count").c_str(), t.min_count);
    integer((prefix + ".max_count").c_str(), t.max_count);
  }
  const std::string& str() const { return out_; }

 private:
  void line(const char* key, const std::string& value) {
    out_ += key;
    out_ += " = ";
    out_ += value;
    out_ += '\n';
  }
  void list(const char* key, const std::vector<std::string>& items) {
    std::string v = "[";
    for (std::size_t i = 0; i < items.size(); ++i) v += (i ? ", " : "") + items[i];
    line(key, v + "]");
  }
  std::string out_;
};

void write_estimator(Canonical& out, const EstimatorConfig& c) {
  out.text("name", c.name);
  out.text("estimator.kind", to_string(c.kind));
  out.text("estimator.form", to_string(c.form));
  out.number("estimator.sample_rate_hz", c.sample_rate_hz);
}

void write_mpo(Canonical& out, const MpoParams& p) {
  out.integer("mpo.Np", p.Np);
  out.vec3("mpo.Q", p.Q);
  out.text("mpo.gain_form", p.gain_form == GainForm::reduced ? "reduced" : "literal");
  out.numbers("mpo.quat.a", p.quat.a);
  out.integers("mpo.quat.N", p.quat.N);
  out.numbers("mpo.quat.R", p.R_quat);
  out.numbers("mpo.euler.a", p.euler.a);
  out.integers("mpo.euler.N", p.euler.N);
  out.numbers("mpo.euler.R", p.R_euler);
  if (p.bias) {  // only when set: configurations without bias states keep their hashes
    out.flag("mpo.bias", p.bias);
    out.number("mpo.Q_bias", p.Q_bias);
    out.number("mpo.bias_limit", p.bias_limit);
  }
}

void write_ekf(Canonical& out, const EkfParams& p) {
  out.vec3("ekf.Q", p.Q);
  out.vec3("ekf.P0_sigma", p.P0_sigma);
  out.number("ekf.p_max_multiple", p.p_max_multiple);
  out.numbers("ekf.quat.R", p.R_quat);
  out.numbers("ekf.euler.R", p.R_euler);
  if (p.bias) {  // as [mpo]'s: only when set
    out.flag("ekf.bias", p.bias);
    out.number("ekf.Q_bias", p.Q_bias);
    out.number("ekf.P0_bias_sigma", p.P0_bias_sigma);
    out.number("ekf.bias_limit", p.bias_limit);
  }
}

// Only a configuration of the vector model has these lines, so the hashes of the paper's
// configurations are what they were before the model existed.
void write_vector(Canonical& out, const EstimatorConfig& c) {
  if (c.model != ObservationModel::vector) return;
  const VectorParams& v = c.vector;
  out.text("estimator.model", to_string(c.model));
  out.integer("vector.Np", v.Np);
  out.number("vector.Q_gyro", v.Q_gyro);
  out.number("vector.Q_bias", v.Q_bias);
  for (const auto& [name, ch] : {std::pair{"tilt", v.tilt}, std::pair{"heading", v.heading}}) {
    out.number(("vector." + std::string(name) + ".a").c_str(), ch.a);
    out.integer(("vector." + std::string(name) + ".N").c_str(), ch.N);
    out.number(("vector." + std::string(name) + ".R").c_str(), ch.R);
  }
  out.flag("vector.bias", v.bias);
  out.numbers("vector.limits", {v.bias_limit, v.accel_tau, v.accel_gate, v.heading_limit});
  out.numbers("vector.mag", {v.mag_norm_gate, v.mag_dip_gate, v.mag_hold, v.mag_reference_tau});
  out.numbers("vector.rest", {v.rest_gyro, v.rest_accel, v.rest_time, v.rest_bias_tau});
}

void write_sensor(Canonical& out, const SensorSpec& s) {
  out.text("sensor.name", s.name);
  out.triad("sensor.gyro", s.gyro);
  out.triad("sensor.accel", s.accel);
  out.triad("sensor.mag", s.mag);
}

void write_measurement(Canonical& out, const MeasurementParams& m, const GpsSwitchParams& g) {
  out.number("measurement.gravity", m.gravity);
  out.number("measurement.accel_gate", m.accel_gate);
  out.number("measurement.pitch_limit", m.pitch_limit);
  out.number("measurement.declination", m.declination);
  out.numbers("measurement.swing", m.swing);
  out.flag("measurement.centripetal", m.centripetal);
  out.number("gps.speed_on_kmh", g.speed_on_kmh);
  out.number("gps.hysteresis_kmh", g.hysteresis_kmh);
  out.number("gps.max_age_s", g.max_age_s);
}

void write_fixed_point(Canonical& out, const FixedPointParams& f) {
  out.flag("fixed_point.present", f.present);
  out.text("fixed_point.rounding", to_string(f.rounding));
  out.integer("fixed_point.headroom_bits", f.headroom_bits);
  out.text("fixed_point.overflow", to_string(f.overflow));
  out.number("fixed_point.atan2_max_error", f.atan2_max_error);
  out.number("fixed_point.asin_max_error", f.asin_max_error);
  out.number("fixed_point.sincos_max_error", f.sincos_max_error);
  out.text("fixed_point.profile", f.profile);  // as written: relative to the file
}

}  // namespace

std::string canonical_config_text(const EstimatorConfig& config) {
  Canonical out;
  // The first line names the layout, so that a future layout cannot collide with this one.
  out.text("canonical", "mpo-estimator-config/1");
  write_estimator(out, config);
  write_mpo(out, config.mpo);
  write_ekf(out, config.ekf);
  write_vector(out, config);
  write_sensor(out, config.sensor);
  write_measurement(out, config.measurement, config.gps);
  out.mat3("mounting.C_s_b", config.mounting);
  // Written only when set, so that every configuration without a calibration keeps the
  // hash it had before [magnetometer] existed (and its generated files stay as they are).
  if (!config.magnetometer.is_identity()) {
    out.vec3("magnetometer.offset", config.magnetometer.offset);
    out.mat3("magnetometer.soft_iron", config.magnetometer.soft_iron);
  }
  write_fixed_point(out, config.fixed_point);
  return out.str();
}

std::uint64_t fnv1a_64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char ch : bytes) {
    h ^= static_cast<unsigned char>(ch);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex64(std::uint64_t value) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, value >>= 4)
    out[static_cast<std::size_t>(i)] = kDigits[value & 0xf];
  return out;
}

std::string config_content_hash(const EstimatorConfig& config) {
  return hex64(fnv1a_64(canonical_config_text(config)));
}

}  // namespace mpo::codegen
