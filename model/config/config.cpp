// Loads an estimator configuration from TOML (schema and units: model/config/SCHEMA.md).
// Every value is checked where it is read, so that a typo, a wrong type or an
// out-of-range number stops with the file, the line and the dotted key instead of being
// silently replaced by a default.
#include "model/config/config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include <Eigen/Eigenvalues>
#include <toml++/toml.h>

#include "model/rotations/rotations.hpp"

#ifndef MPO_PRESET_DIR
#error "MPO_PRESET_DIR must name the folder of the preset TOML files"
#endif

namespace mpo {

namespace {

std::string compose_message(const std::string& file, int line, const std::string& key,
                            const std::string& what) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) out += "key '" + key + "': ";
  return out + what;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(compose_message(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

const char* to_string(ObservationModel model) { return model == ObservationModel::paper ? "paper" : "vector"; }

const char* to_string(EstimatorKind kind) { return kind == EstimatorKind::mpo ? "mpo" : "ekf"; }
const char* to_string(Form form) { return form == Form::quat ? "quat" : "euler"; }
const char* to_string(FixedRounding rounding) {
  switch (rounding) {
    case FixedRounding::half_up: return "half_up";
    case FixedRounding::floor: return "floor";
    case FixedRounding::half_even: return "half_even";
  }
  return "?";
}
const char* to_string(OverflowPolicy overflow) {
  return overflow == OverflowPolicy::saturate ? "saturate" : "trap";
}

namespace {

// ---------------------------------------------------------------------------------------
// Allowed values and how SCHEMA.md writes them.

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Bound {
  double lo;
  double hi;
  bool lo_closed;
  bool hi_closed;
  const char* text;  // e.g. "in [0, 1)"; empty for any finite number
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    const bool above = lo_closed ? v >= lo : v > lo;
    const bool below = hi_closed ? v <= hi : v < hi;
    return above && below;
  }
};

const Bound kAnyFinite{-kInf, kInf, false, false, ""};
const Bound kPositive{0.0, kInf, false, false, "> 0"};
const Bound kPole{0.0, 1.0, true, false, "in [0, 1)"};  // Laguerre pole a_j (DESIGN.md 5.3)

struct IntBound {
  long long lo;
  long long hi;
  const char* text;
};

// Upper limits keep a typo such as N = 10000000 from exhausting memory in the Laguerre
// networks; they are far above anything the paper uses (sum N = 171, DESIGN.md 5.1).
const IntBound kTermCount{1, 1000, "in [1, 1000]"};
const IntBound kHorizon{1, 1000, "in [1, 1000]"};

constexpr long kInt16Max = 32767;

std::string with_bound(const std::string& noun, const char* text) {
  return *text ? noun + " " + text : noun;
}

// ---------------------------------------------------------------------------------------
// One TOML table being read: the file, the table and its dotted path ("" for the root).
// With `base`, a table mixes nodes of two files; each node remembers its own file.

struct Section {
  const std::string* file;
  const toml::table* table;
  std::string path;
};

std::string dotted(const Section& s, std::string_view key) {
  return s.path.empty() ? std::string(key) : s.path + "." + std::string(key);
}

int line_of(const toml::source_region& region) { return static_cast<int>(region.begin.line); }

// The file a node was written in (the preset's for values a base supplied), else the
// section's file (nodes made by the loader have no source).
const std::string& file_of(const Section& s, const toml::source_region& region) {
  return region.path ? *region.path : *s.file;
}

[[noreturn]] void fail_region(const Section& s, const toml::source_region& region,
                              const std::string& key, const std::string& what) {
  throw ConfigError(file_of(s, region), line_of(region), key, what);
}

std::string where(const Section& s) {
  return s.path.empty() ? std::string("at the top level") : "in [" + s.path + "]";
}

[[noreturn]] void fail_at(const Section& s, const toml::node& at, std::string_view key,
                          const std::string& what) {
  fail_region(s, at.source(), dotted(s, key), what);
}

// A missing key has no line of its own: name the line of the table that should hold it.
[[noreturn]] void fail_missing(const Section& s, std::string_view key, const char* kind) {
  fail_region(s, s.table->source(), dotted(s, key),
              std::string("required ") + kind + " is missing " + where(s));
}

// What the file holds at a node, for "got ..." in messages.
std::string describe(const toml::node& n) {
  std::ostringstream os;
  os << std::setprecision(12);
  if (const auto* i = n.as_integer()) {
    os << i->get();
  } else if (const auto* f = n.as_floating_point()) {
    const double v = f->get();
    os << v;
    if (std::isfinite(v) && v == std::floor(v)) os << " (a floating-point number)";
  } else if (const auto* str = n.as_string()) {
    os << "the string \"" << str->get() << '"';
  } else if (const auto* b = n.as_boolean()) {
    os << (b->get() ? "true" : "false");
  } else if (const auto* a = n.as_array()) {
    os << "an array of " << a->size();
  } else if (n.is_table()) {
    os << "a table";
  } else {
    os << "a date or time";
  }
  return os.str();
}

std::optional<double> as_number(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) return f->get();
  return std::nullopt;
}

std::optional<long long> as_int_in(const toml::node& n, const IntBound& b) {
  const auto* i = n.as_integer();
  if (i == nullptr || i->get() < b.lo || i->get() > b.hi) return std::nullopt;
  return static_cast<long long>(i->get());
}

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

// ---------------------------------------------------------------------------------------
// Structure: unknown keys and tables, sub-tables.

// Every key must be one the schema names, so that a typo is an error and never falls
// back to a default. The first offender in file order is reported.
void check_known_keys(const Section& s, const std::vector<std::string>& keys,
                      const std::vector<std::string>& tables) {
  const toml::key* bad_key = nullptr;
  const toml::node* bad_node = nullptr;
  for (auto&& [k, v] : *s.table) {
    const std::string name(k.str());
    if (std::count(keys.begin(), keys.end(), name) ||
        std::count(tables.begin(), tables.end(), name))
      continue;
    if (bad_key == nullptr || k.source().begin.line < bad_key->source().begin.line) {
      bad_key = &k;
      bad_node = &v;
    }
  }
  if (bad_key == nullptr) return;
  std::vector<std::string> allowed = keys;
  for (const auto& t : tables) allowed.push_back("[" + dotted(s, t) + "]");
  const std::string full = dotted(s, bad_key->str());
  const bool is_table = bad_node->is_table() || bad_node->is_array_of_tables();
  const std::string what = is_table ? "unknown table [" + full + "]" : "unknown key " + where(s);
  fail_region(s, bad_key->source(), full, what + " (allowed: " + join(allowed, ", ") + ")");
}

std::optional<Section> subsection(const Section& s, std::string_view key, bool required) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) {
    if (required) fail_missing(s, key, "table");
    return std::nullopt;
  }
  const toml::table* t = n->as_table();
  if (t == nullptr) fail_at(s, *n, key, "expected a table, got " + describe(*n));
  return Section{s.file, t, dotted(s, key)};
}

// ---------------------------------------------------------------------------------------
// Values. A missing key takes `fallback`; without one it is required.

double number(const Section& s, std::string_view key, const Bound& b,
              std::optional<double> fallback) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) {
    if (!fallback) fail_missing(s, key, "key");
    return *fallback;
  }
  const std::optional<double> v = as_number(*n);
  if (!v || !b.contains(*v))
    fail_at(s, *n, key, "expected " + with_bound("a number", b.text) + ", got " + describe(*n));
  return *v;
}

int integer(const Section& s, std::string_view key, const IntBound& b,
            std::optional<int> fallback) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) {
    if (!fallback) fail_missing(s, key, "key");
    return *fallback;
  }
  const std::optional<long long> v = as_int_in(*n, b);
  if (!v)
    fail_at(s, *n, key, "expected " + with_bound("an integer", b.text) + ", got " + describe(*n));
  return static_cast<int>(*v);
}

const toml::array& array_of(const Section& s, const toml::node& n, std::string_view key,
                            std::size_t count, const std::string& expected) {
  const toml::array* arr = n.as_array();
  if (arr == nullptr) fail_at(s, n, key, expected + ", got " + describe(n));
  if (arr->size() != count) fail_at(s, n, key, expected + ", got " + std::to_string(arr->size()));
  return *arr;
}

std::vector<double> numbers(const Section& s, std::string_view key, std::size_t count,
                            const Bound& b, std::optional<std::vector<double>> fallback) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) {
    if (!fallback) fail_missing(s, key, "key");
    return *fallback;
  }
  const std::string expected = "expected " + with_bound(std::to_string(count) + " numbers", b.text);
  const toml::array& arr = array_of(s, *n, key, count, expected);
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::optional<double> v = as_number(arr[i]);
    if (!v || !b.contains(*v))
      fail_at(s, arr[i], key,
              expected + ", element " + std::to_string(i + 1) + " is " + describe(arr[i]));
    out.push_back(*v);
  }
  return out;
}

std::vector<int> integers(const Section& s, std::string_view key, std::size_t count,
                          const IntBound& b) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) fail_missing(s, key, "key");
  const std::string expected =
      "expected " + with_bound(std::to_string(count) + " integers", b.text);
  const toml::array& arr = array_of(s, *n, key, count, expected);
  std::vector<int> out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::optional<long long> v = as_int_in(arr[i], b);
    if (!v)
      fail_at(s, arr[i], key,
              expected + ", element " + std::to_string(i + 1) + " is " + describe(arr[i]));
    out.push_back(static_cast<int>(*v));
  }
  return out;
}

Vec3 vec3(const Section& s, std::string_view key, const Bound& b,
          std::optional<std::vector<double>> fallback) {
  const std::vector<double> v = numbers(s, key, 3, b, std::move(fallback));
  return Vec3(v[0], v[1], v[2]);
}

std::string text(const Section& s, std::string_view key, std::optional<std::string> fallback) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) {
    if (!fallback) fail_missing(s, key, "key");
    return *fallback;
  }
  const auto* str = n->as_string();
  if (str == nullptr || str->get().empty())
    fail_at(s, *n, key, "expected a non-empty string, got " + describe(*n));
  return str->get();
}

// Index into `options` of the string at `key`.
std::size_t choice(const Section& s, std::string_view key, const std::vector<std::string>& options,
                   std::size_t fallback) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) return fallback;
  const auto* str = n->as_string();
  const auto it = str ? std::find(options.begin(), options.end(), str->get()) : options.end();
  if (it == options.end())
    fail_at(s, *n, key, "expected one of \"" + join(options, "\", \"") + "\", got " + describe(*n));
  return static_cast<std::size_t>(it - options.begin());
}

bool flag(const Section& s, std::string_view key, bool fallback) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) return fallback;
  const auto* b = n->as_boolean();
  if (b == nullptr) fail_at(s, *n, key, "expected true or false, got " + describe(*n));
  return b->get();
}

// ---------------------------------------------------------------------------------------
// The schema's tables.

void read_estimator(const Section& root, EstimatorConfig& c) {
  const std::optional<Section> s = subsection(root, "estimator", false);
  if (!s) return;
  check_known_keys(*s, {"kind", "form", "model", "sample_rate_hz"}, {});
  c.kind = choice(*s, "kind", {"mpo", "ekf"}, 0) == 0 ? EstimatorKind::mpo : EstimatorKind::ekf;
  c.form = choice(*s, "form", {"quat", "euler"}, 0) == 0 ? Form::quat : Form::euler;
  c.model = choice(*s, "model", {"paper", "vector"}, 0) == 0 ? ObservationModel::paper
                                                             : ObservationModel::vector;
  if (c.model == ObservationModel::vector && c.form != Form::quat)
    fail_at(*s, *s->table->get("model"), "model",
            "expected form = \"quat\" with model = \"vector\" (the vector model's state is a quaternion)");
  c.sample_rate_hz = number(*s, "sample_rate_hz", kPositive, 50.0);
}

void read_vector_channel(const Section& s, VectorChannel& ch) {
  check_known_keys(s, {"a", "N", "R"}, {});
  ch.a = number(s, "a", kPole, 0.5);
  ch.N = integer(s, "N", kTermCount, 2);
  ch.R = number(s, "R", kPositive, 1.0);
}

// [vector] (SCHEMA.md): optional; its defaults are a starting point, not a tuning.
void read_vector(const Section& root, VectorParams& v) {
  const std::optional<Section> s = subsection(root, "vector", false);
  if (!s) return;
  check_known_keys(*s,
                   {"Np", "Q_gyro", "Q_bias", "bias", "bias_limit_dps", "accel_tau_s", "accel_gate",
                    "heading_limit_deg", "mag_norm_gate", "mag_dip_gate", "mag_hold_s",
                    "mag_reference_tau_s", "rest_gyro_dps", "rest_accel", "rest_time_s",
                    "rest_bias_tau_s"},
                   {"tilt", "heading"});
  const Bound non_negative{0.0, kInf, true, false, ">= 0"};
  const Bound fraction{0.0, 1.0, false, true, "in (0, 1]"};
  v.Np = integer(*s, "Np", kHorizon, 4);
  v.Q_gyro = number(*s, "Q_gyro", kPositive, 1e-4);
  v.Q_bias = number(*s, "Q_bias", kPositive, 1e-9);
  v.bias = flag(*s, "bias", true);
  v.bias_limit = number(*s, "bias_limit_dps", kPositive, 5.0) * kDegToRad;
  v.accel_tau = number(*s, "accel_tau_s", non_negative, 3.0);
  v.accel_gate = number(*s, "accel_gate", kPositive, 0.5);
  v.heading_limit = number(*s, "heading_limit_deg", {0.0, 180.0, false, true, "in (0, 180]"}, 30.0) * kDegToRad;
  v.mag_norm_gate = number(*s, "mag_norm_gate", kPositive, 0.1);
  v.mag_dip_gate = number(*s, "mag_dip_gate", fraction, 0.1);
  v.mag_hold = number(*s, "mag_hold_s", non_negative, 20.0);
  v.mag_reference_tau = number(*s, "mag_reference_tau_s", kPositive, 30.0);
  v.rest_gyro = number(*s, "rest_gyro_dps", kPositive, 2.0) * kDegToRad;
  v.rest_accel = number(*s, "rest_accel", kPositive, 0.5);
  v.rest_time = number(*s, "rest_time_s", non_negative, 1.5);
  v.rest_bias_tau = number(*s, "rest_bias_tau_s", kPositive, 2.0);
  if (const auto t = subsection(*s, "tilt", false)) read_vector_channel(*t, v.tilt);
  if (const auto h = subsection(*s, "heading", false)) read_vector_channel(*h, v.heading);
}

// One form's dual inputs (Tables 2, 5): poles a, term counts N and weights R (eq. 83).
void read_laguerre(const Section& form, std::size_t channels, LaguerreParams& l,
                   std::vector<double>& R) {
  check_known_keys(form, {"a", "N", "R"}, {});
  l.a = numbers(form, "a", channels, kPole, std::nullopt);
  l.N = integers(form, "N", channels, kTermCount);
  R = numbers(form, "R", channels, kPositive, std::nullopt);
}

void read_mpo(const Section& root, MpoParams& p) {
  const Section s = *subsection(root, "mpo", true);
  check_known_keys(s, {"Np", "Q", "gain_form", "bias", "Q_bias", "bias_limit_dps"}, {"quat", "euler"});
  p.Np = integer(s, "Np", kHorizon, std::nullopt);
  p.Q = vec3(s, "Q", kPositive, std::nullopt);
  p.bias = flag(s, "bias", false);
  p.Q_bias = number(s, "Q_bias", kPositive, 1e-5);
  p.bias_limit = number(s, "bias_limit_dps", kPositive, 5.0) * kDegToRad;
  // The bias enters the prediction one step late, so a horizon of one gives it no gain.
  if (p.bias && p.Np < 2)
    fail_at(s, *s.table->get("Np"), "Np",
            "expected Np >= 2 with bias = true (with a horizon of one the bias gain is exactly zero), got " +
                std::to_string(p.Np));
  p.gain_form = choice(s, "gain_form", {"reduced", "literal"}, 0) == 0 ? GainForm::reduced
                                                                       : GainForm::literal;
  read_laguerre(*subsection(s, "quat", true), 4, p.quat, p.R_quat);
  read_laguerre(*subsection(s, "euler", true), 3, p.euler, p.R_euler);
}

std::vector<double> ekf_R(const Section& ekf, std::string_view form, std::size_t channels) {
  const Section s = *subsection(ekf, form, true);
  check_known_keys(s, {"R"}, {});
  return numbers(s, "R", channels, kPositive, std::nullopt);
}

void read_ekf(const Section& root, EkfParams& p) {
  const Section s = *subsection(root, "ekf", true);
  check_known_keys(s, {"Q", "P0_deg", "p_max_multiple", "bias", "Q_bias", "P0_bias_dps", "bias_limit_dps"},
                   {"quat", "euler"});
  p.Q = vec3(s, "Q", kPositive, std::nullopt);
  const Bound sigma{0.0, 180.0, false, true, "in (0, 180]"};
  p.P0_sigma = vec3(s, "P0_deg", sigma, std::vector<double>{5.0, 5.0, 10.0}) * kDegToRad;
  p.p_max_multiple = number(s, "p_max_multiple", {2.0, 1e9, true, true, "in [2, 1e9]"}, 100.0);
  p.bias = flag(s, "bias", false);
  p.Q_bias = number(s, "Q_bias", kPositive, 1e-9);
  p.P0_bias_sigma = number(s, "P0_bias_dps", kPositive, 1.0) * kDegToRad;
  p.bias_limit = number(s, "bias_limit_dps", kPositive, 5.0) * kDegToRad;
  p.R_quat = ekf_R(s, "quat", 4);
  p.R_euler = ekf_R(s, "euler", 3);
}

// How one triad's keys are named and converted to SI.
struct TriadKeys {
  const char* lsb_key;
  const char* range_key;
  double default_lsb;
  double default_range;
  double range_to_lsb_unit;  // range unit / lsb unit (g -> mg, gauss -> mgauss: 1000)
  double lsb_to_si;
};

// Counts saturate at +-round(range / lsb); they must fit int16 (DESIGN.md 5.2 item 1).
TriadSpec read_triad(const Section& s, const TriadKeys& k) {
  const double lsb = number(s, k.lsb_key, kPositive, k.default_lsb);
  const double range = number(s, k.range_key, kPositive, k.default_range);
  const double counts = std::round(range * k.range_to_lsb_unit / lsb);
  if (counts < 1.0 || counts > static_cast<double>(kInt16Max)) {
    const char* key = s.table->get(k.range_key) ? k.range_key : k.lsb_key;
    const toml::node* at = s.table->get(key);
    std::ostringstream what;
    what << std::setprecision(12) << "full scale " << k.range_key << " / " << k.lsb_key << " gives "
         << counts << " counts; expected 1 to " << kInt16Max << " so that the counts fit int16";
    if (at == nullptr) fail_region(s, s.table->source(), dotted(s, key), what.str());
    fail_at(s, *at, key, what.str());
  }
  TriadSpec t;
  t.lsb = lsb * k.lsb_to_si;
  t.max_count = static_cast<int>(counts);
  t.min_count = -t.max_count;
  return t;
}

// ADIS16407 defaults (specs/hardware-facts.md section 6): 0.05 deg/s, 3.333 mg, 0.5 mgauss
// per LSB; +-300 deg/s, +-18 g, +-2.5 gauss.
const TriadKeys kGyroKeys{"gyro_lsb_dps", "gyro_range_dps", 0.05, 300.0, 1.0, kDegToRad};
const TriadKeys kAccelKeys{"accel_lsb_mg", "accel_range_g", 3.333, 18.0, 1000.0, kMs2PerMg};
const TriadKeys kMagKeys{"mag_lsb_mgauss", "mag_range_gauss", 0.5, 2.5, 1000.0, kUtPerMgauss};

void read_sensor(const Section& root, SensorSpec& spec) {
  static const toml::table empty;
  const std::optional<Section> found = subsection(root, "sensor", false);
  const Section s = found ? *found : Section{root.file, &empty, "sensor"};
  check_known_keys(s,
                   {"name", kGyroKeys.lsb_key, kGyroKeys.range_key, kAccelKeys.lsb_key,
                    kAccelKeys.range_key, kMagKeys.lsb_key, kMagKeys.range_key},
                   {});
  spec.name = text(s, "name", std::string("ADIS16407"));
  spec.gyro = read_triad(s, kGyroKeys);
  spec.accel = read_triad(s, kAccelKeys);
  spec.mag = read_triad(s, kMagKeys);
}

void read_measurement(const Section& root, MeasurementParams& m) {
  const std::optional<Section> s = subsection(root, "measurement", false);
  if (!s) return;
  check_known_keys(
      *s, {"gravity", "accel_gate", "pitch_limit_deg", "declination_deg", "swing", "centripetal"},
      {});
  m.gravity = number(*s, "gravity", kPositive, 9.80665);
  m.accel_gate = number(*s, "accel_gate", {0.0, 1.0, false, true, "in (0, 1]"}, 0.15);
  m.pitch_limit =
      number(*s, "pitch_limit_deg", {0.0, 90.0, false, false, "in (0, 90)"}, 85.0) * kDegToRad;
  m.declination =
      number(*s, "declination_deg", {-180.0, 180.0, true, true, "in [-180, 180]"}, 0.0) * kDegToRad;
  m.swing = numbers(*s, "swing", 5, kAnyFinite, std::vector<double>(5, 0.0));
  m.centripetal = flag(*s, "centripetal", false);
}

void read_gps(const Section& root, GpsSwitchParams& g) {
  const std::optional<Section> s = subsection(root, "gps", false);
  if (!s) return;
  check_known_keys(*s, {"speed_on_kmh", "hysteresis_kmh", "max_age_s"}, {});
  g.speed_on_kmh = number(*s, "speed_on_kmh", kPositive, 3.0);
  g.hysteresis_kmh = number(*s, "hysteresis_kmh", {0.0, kInf, true, false, ">= 0"}, 0.5);
  g.max_age_s = number(*s, "max_age_s", kPositive, 2.0);
  // Switching off below on - hysteresis needs a positive threshold.
  if (g.hysteresis_kmh >= g.speed_on_kmh) {
    std::ostringstream what;
    what << std::setprecision(12) << "expected hysteresis_kmh < speed_on_kmh (" << g.speed_on_kmh
         << "), got " << g.hysteresis_kmh;
    const toml::node* at = s->table->get("hysteresis_kmh");
    if (at == nullptr)
      fail_region(*s, s->table->source(), dotted(*s, "hysteresis_kmh"), what.str());
    fail_at(*s, *at, "hysteresis_kmh", what.str());
  }
}

void read_mounting(const Section& root, Mat3& mounting) {
  const std::optional<Section> s = subsection(root, "mounting", false);
  if (!s) return;
  check_known_keys(*s, {"roll_deg", "pitch_deg", "yaw_deg"}, {});
  const Bound half_turn{-180.0, 180.0, true, true, "in [-180, 180]"};
  const Bound quarter_turn{-90.0, 90.0, true, true, "in [-90, 90]"};
  Euler e;
  e.roll = number(*s, "roll_deg", half_turn, 0.0) * kDegToRad;
  e.pitch = number(*s, "pitch_deg", quarter_turn, 0.0) * kDegToRad;
  e.yaw = number(*s, "yaw_deg", half_turn, 0.0) * kDegToRad;
  mounting = dcm_from_euler(e);  // C_s^b, eq. 1 (Rz Ry Rx)
}

// A 3 x 3 matrix written as three rows of three numbers.
Mat3 matrix3(const Section& s, const toml::node& n, std::string_view key) {
  const std::string expected = "expected 3 rows of 3 finite numbers ([[a, b, c], [d, e, f], [g, h, i]])";
  const toml::array& rows = array_of(s, n, key, 3, expected);
  Mat3 m;
  for (std::size_t r = 0; r < 3; ++r) {
    const std::string where_row = "row " + std::to_string(r + 1);
    const toml::array& row = array_of(s, rows[r], key, 3, expected + ", " + where_row);
    for (std::size_t c = 0; c < 3; ++c) {
      const std::optional<double> v = as_number(row[c]);
      if (!v || !std::isfinite(*v))
        fail_at(s, row[c], key,
                expected + ", " + where_row + " element " + std::to_string(c + 1) + " is " + describe(row[c]));
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = *v;
    }
  }
  return m;
}

// S must be symmetric (to 1e-9 of its largest entry: a file written with 17 digits is exact,
// one typed by hand may round) and positive definite, as the ellipsoid fit makes it; it is
// then made exactly symmetric so that the reference and the generator see one matrix.
Mat3 soft_iron_matrix(const Section& s, std::string_view key) {
  const toml::node* n = s.table->get(key);
  if (n == nullptr) return Mat3::Identity();
  const Mat3 m = matrix3(s, *n, key);
  const double tol = 1e-9 * m.cwiseAbs().maxCoeff();
  std::ostringstream what;
  what << std::setprecision(12);
  for (int r = 0; r < 3; ++r)
    for (int c = r + 1; c < 3; ++c)
      if (std::abs(m(r, c) - m(c, r)) > tol) {
        what << "expected a symmetric matrix, got row " << r + 1 << " column " << c + 1 << " = " << m(r, c)
             << " but row " << c + 1 << " column " << r + 1 << " = " << m(c, r);
        fail_at(s, *n, key, what.str());
      }
  const Mat3 sym = 0.5 * (m + m.transpose());
  const double smallest = Eigen::SelfAdjointEigenSolver<Mat3>(sym).eigenvalues().minCoeff();
  if (!(smallest > 0.0)) {
    what << "expected a positive definite matrix, got smallest eigenvalue " << smallest;
    fail_at(s, *n, key, what.str());
  }
  return sym;
}

void read_magnetometer(const Section& root, MagnetometerCalibration& m) {
  const std::optional<Section> s = subsection(root, "magnetometer", false);
  if (!s) return;
  check_known_keys(*s, {"offset", "soft_iron"}, {});
  m.offset = vec3(*s, "offset", kAnyFinite, std::vector<double>{0.0, 0.0, 0.0});
  m.soft_iron = soft_iron_matrix(*s, "soft_iron");
}

// The vector model's norm gate leaves the soft-iron matrix out (field_norm_band.hpp): it
// spreads |m| over orientations by S's condition number, which must stay within half the
// gate or an undisturbed field is taken as disturbed in some orientations.
void check_soft_iron_against_gate(const Section& root, const EstimatorConfig& c) {
  if (c.model != ObservationModel::vector || c.magnetometer.is_identity()) return;
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Mat3>(c.magnetometer.soft_iron).eigenvalues();
  const double spread = eig.maxCoeff() / eig.minCoeff() - 1.0;
  if (spread <= 0.5 * c.vector.mag_norm_gate) return;
  const std::optional<Section> s = subsection(root, "magnetometer", false);
  std::ostringstream what;
  what << std::setprecision(6) << "expected a condition number within 1 + vector.mag_norm_gate / 2 = "
       << 1.0 + 0.5 * c.vector.mag_norm_gate << " (the norm gate does not apply S), got " << 1.0 + spread;
  fail_at(*s, *s->table->get("soft_iron"), "soft_iron", what.str());
}

// The generator's keys (issue 3, DESIGN.md 6). A bound finer than 1e-9 is below the
// resolution of a 32-bit word for these outputs (pi / 2^31 = 1.5e-9 rad); one coarser than
// 1e-3 (0.06 deg) could not keep the attitude within the issue's 0.01 deg of the reference.
const Bound kMathError{1e-9, 1e-3, true, true, "in [1e-9, 1e-3]"};
const IntBound kHeadroom{1, 16, "in [1, 16]"};

// A committed profile is named relative to the file that names it, so that a configuration
// and its data move together; an absolute path would tie it to one machine.
void read_profile(const Section& s, FixedPointParams& f) {
  const toml::node* n = s.table->get("profile");
  if (n == nullptr) return;
  f.profile = text(s, "profile", std::nullopt);
  const std::filesystem::path written(f.profile);
  if (written.is_absolute())
    fail_at(s, *n, "profile",
            "expected a path relative to the configuration file, got " + describe(*n));
  const std::filesystem::path folder =
      std::filesystem::path(file_of(s, n->source())).parent_path();
  f.profile_path = (folder / written).lexically_normal().string();
}

void read_fixed_point(const Section& root, FixedPointParams& f) {
  const std::optional<Section> s = subsection(root, "fixed_point", false);
  if (!s) return;
  check_known_keys(*s,
                   {"rounding", "headroom_bits", "overflow", "atan2_max_error", "asin_max_error",
                    "sincos_max_error", "profile"},
                   {});
  const FixedPointParams defaults;  // config.hpp holds the one copy of the defaults
  f.present = true;
  // No default rounding: each choice gives a different program.
  if (s->table->get("rounding") == nullptr) fail_missing(*s, "rounding", "key");
  static const FixedRounding kRoundings[] = {FixedRounding::half_up, FixedRounding::floor, FixedRounding::half_even};
  f.rounding = kRoundings[choice(*s, "rounding", {"half_up", "floor", "half_even"}, 0)];
  f.headroom_bits = integer(*s, "headroom_bits", kHeadroom, defaults.headroom_bits);
  f.overflow = choice(*s, "overflow", {"saturate", "trap"}, 0) == 0 ? OverflowPolicy::saturate
                                                                   : OverflowPolicy::trap;
  f.atan2_max_error = number(*s, "atan2_max_error", kMathError, defaults.atan2_max_error);
  f.asin_max_error = number(*s, "asin_max_error", kMathError, defaults.asin_max_error);
  f.sincos_max_error = number(*s, "sincos_max_error", kMathError, defaults.sincos_max_error);
  read_profile(*s, f);
}

// ---------------------------------------------------------------------------------------
// Files.

std::string read_whole_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    throw ConfigError(path, 0, "", "cannot read the configuration: no such file");
  if (!std::filesystem::is_regular_file(status))
    throw ConfigError(path, 0, "", "cannot read the configuration: not a regular file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  if (in) content << in.rdbuf();
  if (!in || in.bad())
    throw ConfigError(path, 0, "", "cannot read the configuration: the file could not be read");
  return content.str();
}

toml::table parse_document(const std::string& path) {
  const std::string content = read_whole_file(path);
  try {
    return toml::parse(std::string_view(content), std::string_view(path));
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw ConfigError(path, static_cast<int>(begin.line), "",
                      "TOML syntax error at column " + std::to_string(begin.column) + ": " +
                          std::string(e.description()));
  }
}

// ---------------------------------------------------------------------------------------
// `base = "<preset>"`: the file is laid over a preset before anything is validated.

// Deep merge: what `over` says wins; tables present in both merge key by key; any other
// value (arrays included) is replaced whole. Nodes are moved, not copied, because only a
// move keeps a node's source (file and line) for the messages.
void merge_under(toml::table& over, toml::table& base) {
  for (auto&& [k, v] : base) {
    toml::node* mine = over.get(k.str());
    if (mine == nullptr) {
      over.insert(k, std::move(v));
    } else if (mine->is_table() && v.is_table()) {
      merge_under(*mine->as_table(), *v.as_table());
    }
  }
}

std::vector<std::string> preset_names_in(const std::string& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    if (it->path().extension() == ".toml" && it->is_regular_file(ec))
      names.push_back(it->path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void apply_base(const std::string& path, const std::string& preset_dir, toml::table& doc) {
  const toml::node* n = doc.get("base");
  if (n == nullptr) return;
  const Section root{&path, &doc, ""};
  const std::string name = text(root, "base", std::nullopt);
  const std::vector<std::string> names = preset_names_in(preset_dir);
  // Only listed names are opened, so a name can never reach outside the preset folder.
  if (std::find(names.begin(), names.end(), name) == names.end())
    fail_at(root, *n, "base",
            "expected the name of a preset (" +
                (names.empty() ? std::string("none available") : join(names, ", ")) +
                "), got " + describe(*n));
  const std::string preset_path = preset_dir + "/" + name + ".toml";
  toml::table preset = parse_document(preset_path);
  if (const toml::node* nested = preset.get("base"))
    throw ConfigError(preset_path, line_of(nested->source()), "base",
                      "a base preset cannot have a base of its own (one level only; " + path +
                          " uses it as its base)");
  merge_under(doc, preset);
}

}  // namespace

EstimatorConfig load_config(const std::string& path) {
  return load_config(path, MPO_PRESET_DIR);
}

EstimatorConfig load_config(const std::string& path, const std::string& preset_dir) {
  toml::table doc = parse_document(path);
  apply_base(path, preset_dir, doc);
  const Section root{&path, &doc, ""};
  check_known_keys(
      root, {"name", "base"},
      {"estimator", "mpo", "ekf", "vector", "sensor", "measurement", "gps", "mounting", "magnetometer", "fixed_point"});
  EstimatorConfig c;
  c.name = text(root, "name", std::nullopt);
  c.source = path;
  read_estimator(root, c);
  read_mpo(root, c.mpo);
  read_ekf(root, c.ekf);
  read_vector(root, c.vector);
  read_sensor(root, c.sensor);
  read_measurement(root, c.measurement);
  read_gps(root, c.gps);
  read_mounting(root, c.mounting);
  read_magnetometer(root, c.magnetometer);
  check_soft_iron_against_gate(root, c);
  for (const char* table : {"mpo", "ekf"}) {
    const bool bias = std::string(table) == "mpo" ? c.mpo.bias : c.ekf.bias;
    if (c.model != ObservationModel::vector || !bias) continue;
    const Section section = *subsection(root, table, true);
    fail_at(section, *section.table->get("bias"), "bias",
            std::string("expected no [") + table +
                "] bias states with model = \"vector\" (the vector model has its own: [vector] bias)");
  }
  read_fixed_point(root, c.fixed_point);
  return c;
}

std::vector<std::string> preset_names() { return preset_names_in(MPO_PRESET_DIR); }

EstimatorConfig load_preset(const std::string& name) {
  const std::vector<std::string> names = preset_names();
  // Only listed names are opened, so a name can never reach outside the preset folder.
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw ConfigError(MPO_PRESET_DIR, 0, "",
                      "unknown preset '" + name + "'; available presets: " +
                          (names.empty() ? std::string("none") : join(names, ", ")));
  return load_config(std::string(MPO_PRESET_DIR) + "/" + name + ".toml");
}

}  // namespace mpo
