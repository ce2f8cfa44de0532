// Tests of the TOML configuration loader (model/config) and the presets (model/presets).
// Expected values are typed from the paper (Table 2, Table 5, eq. 83) and computed by
// hand, never copied from the loader's output or the TOML files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "model/config/config.hpp"

using namespace mpo;

namespace {

// ---------------------------------------------------------------------------------------
// The paper's numbers.

// Table 2 (UAV test#1).
const std::vector<double> kTable2QuatA = {0.99999, 0.9999, 0.9999, 0.99999};
const std::vector<int> kTable2QuatN = {1, 1, 1, 1};
const std::vector<double> kTable2EulerA = {0.99999, 0.99999, 0.99999};
const std::vector<int> kTable2EulerN = {1, 70, 100};
// Table 5 (ground test#2).
const std::vector<double> kTable5QuatA = {0.2, 0.2, 0.2, 0.2};
const std::vector<int> kTable5QuatN = {25, 20, 20, 25};
const std::vector<double> kTable5EulerA = {0.5, 0.5, 0.5};
const std::vector<int> kTable5EulerN = {20, 20, 40};
// Eq. 83.
const std::vector<double> kEq83Q = {1e-4, 1e-4, 1e-2};
const std::vector<double> kEq83R4 = {1e-3, 1e-2, 1e-2, 1e-2};
const std::vector<double> kEq83R3 = {0.09, 0.99, 0.99};

// Hand-computed SI constants.
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kGyroLsbAdis = 8.7266463e-4;    // 0.05 deg/s = pi / 3600 rad/s
constexpr double kAccelLsbAdis = 0.03268556445;  // 3.333e-3 g * 9.80665 m/s^2
constexpr double kMagLsbAdis = 0.05;             // 0.5 mgauss = 0.05 uT
constexpr double kGyroLsbBroad = 1.0908308e-3;   // 0.0625 deg/s = pi / 2880 rad/s
constexpr double kAccelLsbBroad = 4.903325e-3;   // 0.5e-3 g * 9.80665 m/s^2
constexpr double kMagLsbBroad = 0.1;             // 1 mgauss = 0.1 uT

std::vector<double> as_vector(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

void expect_triad(const TriadSpec& t, double lsb, int counts) {
  EXPECT_NEAR(t.lsb, lsb, 1e-10);
  EXPECT_EQ(t.max_count, counts);
  EXPECT_EQ(t.min_count, -counts);
}

// ADIS16407: +-300/0.05 = 6000, +-18/0.003333 = 5400.54 -> 5401, +-2.5/0.0005 = 5000.
void expect_adis16407(const SensorSpec& s) {
  EXPECT_EQ(s.name, "ADIS16407");
  expect_triad(s.gyro, kGyroLsbAdis, 6000);
  expect_triad(s.accel, kAccelLsbAdis, 5401);
  expect_triad(s.mag, kMagLsbAdis, 5000);
}

void expect_eq83_everywhere(const EstimatorConfig& c) {
  EXPECT_EQ(as_vector(c.mpo.Q), kEq83Q);
  EXPECT_EQ(c.mpo.R_quat, kEq83R4);
  EXPECT_EQ(c.mpo.R_euler, kEq83R3);
  EXPECT_EQ(as_vector(c.ekf.Q), kEq83Q);
  EXPECT_EQ(c.ekf.R_quat, kEq83R4);
  EXPECT_EQ(c.ekf.R_euler, kEq83R3);
}

void expect_default_measurement_and_gps(const EstimatorConfig& c, double declination_deg = 0.0) {
  EXPECT_EQ(c.measurement.gravity, 9.80665);
  EXPECT_EQ(c.measurement.accel_gate, 0.15);
  EXPECT_NEAR(c.measurement.pitch_limit, 1.4835298642, 1e-9);  // 85 deg
  EXPECT_NEAR(c.measurement.declination, declination_deg * kDeg, 1e-15);
  EXPECT_EQ(c.measurement.swing, std::vector<double>(5, 0.0));
  EXPECT_FALSE(c.measurement.centripetal);
  EXPECT_EQ(c.gps.speed_on_kmh, 3.0);
  EXPECT_EQ(c.gps.hysteresis_kmh, 0.5);
  EXPECT_EQ(c.gps.max_age_s, 2.0);
  EXPECT_TRUE(c.mounting.isApprox(Mat3::Identity(), 1e-15));
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Presets.

TEST(ConfigPresets, NamesAreTheTomlStemsSorted) {
  const std::vector<std::string> names = preset_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* expected : {"broad_tuned", "ground", "ground_tuned", "uav", "uav_tuned"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

TEST(ConfigPresets, EveryPresetLoads) {
  for (const std::string& name : preset_names()) {
    SCOPED_TRACE(name);
    EstimatorConfig c;
    ASSERT_NO_THROW(c = load_preset(name));
    EXPECT_EQ(c.name, name);
    EXPECT_NE(c.source.find(name + ".toml"), std::string::npos);
    EXPECT_EQ(c.mpo.quat.a.size(), 4u);
    EXPECT_EQ(c.mpo.euler.N.size(), 3u);
  }
}

TEST(ConfigPresets, UavIsTable2WithEq83) {
  const EstimatorConfig c = load_preset("uav");
  EXPECT_EQ(c.kind, EstimatorKind::mpo);
  EXPECT_EQ(c.form, Form::quat);
  EXPECT_EQ(c.sample_rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(c.sample_period(), 0.02);
  EXPECT_EQ(c.mpo.Np, 1);
  EXPECT_EQ(c.mpo.gain_form, GainForm::reduced);
  EXPECT_EQ(c.mpo.quat.a, kTable2QuatA);
  EXPECT_EQ(c.mpo.quat.N, kTable2QuatN);
  EXPECT_EQ(c.mpo.euler.a, kTable2EulerA);
  EXPECT_EQ(c.mpo.euler.N, kTable2EulerN);
  expect_eq83_everywhere(c);
  // P0 = [5 5 10] deg, 1 sigma (our assumption; the paper defers to a reference we lack).
  EXPECT_NEAR(c.ekf.P0_sigma.x(), 0.08726646260, 1e-10);
  EXPECT_NEAR(c.ekf.P0_sigma.y(), 0.08726646260, 1e-10);
  EXPECT_NEAR(c.ekf.P0_sigma.z(), 0.17453292520, 1e-10);
  expect_adis16407(c.sensor);
  expect_default_measurement_and_gps(c, 5.0);  // the simulator's site
}

TEST(ConfigPresets, GroundIsTable5WithEq83) {
  const EstimatorConfig c = load_preset("ground");
  EXPECT_EQ(c.sample_rate_hz, 50.0);
  EXPECT_EQ(c.mpo.Np, 1);
  EXPECT_EQ(c.mpo.quat.a, kTable5QuatA);
  EXPECT_EQ(c.mpo.quat.N, kTable5QuatN);
  EXPECT_EQ(c.mpo.euler.a, kTable5EulerA);
  EXPECT_EQ(c.mpo.euler.N, kTable5EulerN);
  expect_eq83_everywhere(c);
  expect_adis16407(c.sensor);
  expect_default_measurement_and_gps(c, 5.0);  // the simulator's site
}

TEST(ConfigPresets, UavAndGroundTunedRunTheAdis16407At50Hz) {
  // Their weights are checked against the requirement they were tuned to (every
  // correction time constant in [0.5 s, 30 s]) in presets_test.cpp.
  for (const char* name : {"uav_tuned", "ground_tuned"}) {
    SCOPED_TRACE(name);
    const EstimatorConfig c = load_preset(name);
    EXPECT_EQ(c.sample_rate_hz, 50.0);
    expect_adis16407(c.sensor);
  }
  expect_default_measurement_and_gps(load_preset("ground_tuned"), 5.0);
  EXPECT_TRUE(load_preset("uav_tuned").measurement.centripetal);
}

TEST(ConfigPresets, BroadTunedDeclaresAVirtual16BitSensor) {
  const EstimatorConfig c = load_preset("broad_tuned");
  EXPECT_EQ(c.sample_rate_hz, 285.714);
  EXPECT_NEAR(c.sample_period(), 3.50000350e-3, 1e-11);
  // 2000/0.0625 = 32000, 16/0.0005 = 32000, 8/0.001 = 8000 counts.
  expect_triad(c.sensor.gyro, kGyroLsbBroad, 32000);
  expect_triad(c.sensor.accel, kAccelLsbBroad, 32000);
  expect_triad(c.sensor.mag, kMagLsbBroad, 8000);
  // Covers BROAD's 1446 deg/s, 155 m/s^2 and 800 uT (DESIGN.md 9).
  EXPECT_GT(c.sensor.gyro.max_count * c.sensor.gyro.lsb, 1446.0 * kDeg);
  EXPECT_GT(c.sensor.accel.max_count * c.sensor.accel.lsb, 155.0);
  EXPECT_NEAR(c.sensor.mag.max_count * c.sensor.mag.lsb, 800.0, 1e-9);
  EXPECT_EQ(c.measurement.declination, 0.0);
  EXPECT_EQ(c.measurement.accel_gate, 0.1);
}

TEST(ConfigPresets, UnknownPresetListsTheAvailableNames) {
  try {
    load_preset("uav2");
    FAIL() << "no error for an unknown preset";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown preset 'uav2'"), std::string::npos) << what;
    EXPECT_NE(what.find("broad_tuned, ground, ground_tuned, uav, uav_tuned"), std::string::npos)
        << what;
  }
  // A path is not a preset name.
  EXPECT_THROW(load_preset("../presets/uav"), ConfigError);
}

TEST(ConfigPresets, ToStringNamesMatchTheSchema) {
  EXPECT_STREQ(to_string(EstimatorKind::mpo), "mpo");
  EXPECT_STREQ(to_string(EstimatorKind::ekf), "ekf");
  EXPECT_STREQ(to_string(Form::quat), "quat");
  EXPECT_STREQ(to_string(Form::euler), "euler");
}

// ---------------------------------------------------------------------------------------
// Files written by the tests.

namespace {

// A complete, valid configuration; each line that a test changes is unique.
const char* const kBase = R"(name = "test"

[estimator]
kind = "mpo"
form = "quat"
sample_rate_hz = 50.0

[mpo]
Np = 1
Q = [1e-4, 1e-4, 1e-2]

[mpo.quat]
a = [0.99999, 0.9999, 0.9999, 0.99999]
N = [1, 1, 1, 1]
R = [1e-3, 1e-2, 1e-2, 1e-2]

[mpo.euler]
a = [0.5, 0.5, 0.5]
N = [20, 20, 40]
R = [0.09, 0.99, 0.99]

[ekf]
Q = [2e-4, 2e-4, 2e-2]

[ekf.quat]
R = [2e-3, 2e-2, 2e-2, 2e-2]

[ekf.euler]
R = [0.08, 0.98, 0.98]
)";

class ConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("mpo_config_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  std::string write(const std::string& text) {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const std::string path = (dir_ / (name + ".toml")).string();
    std::ofstream(path) << text;
    return path;
  }

  // kBase with `from` replaced by `to`; fails the test if `from` is not there.
  static std::string edited(const std::string& from, const std::string& to) {
    std::string text = kBase;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the base text";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }

  // 1-based line of the first occurrence of `needle` (counted here, not by the loader).
  static int line_of(const std::string& text, const std::string& needle) {
    const std::size_t at = text.find(needle);
    EXPECT_NE(at, std::string::npos) << "test bug: '" << needle << "' not in the text";
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  }

  // Loads `text` and expects a ConfigError at `line` for `key` whose message holds
  // "<file>:<line>: key '<key>': " and `fragment`.
  void expect_error(const std::string& text, int line, const std::string& key,
                    const std::string& fragment) {
    const std::string path = write(text);
    try {
      load_config(path);
      ADD_FAILURE() << "no error; expected one at line " << line << " for key " << key;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << what;
      EXPECT_EQ(e.key(), key) << what;
      const std::string prefix = path + ":" + std::to_string(line) + ": key '" + key + "': ";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  }

  std::filesystem::path dir_;
};

}  // namespace

TEST_F(ConfigFile, BaseTextLoadsWithDefaultsForAbsentTables) {
  const EstimatorConfig c = load_config(write(kBase));
  EXPECT_EQ(c.name, "test");
  EXPECT_EQ(c.mpo.gain_form, GainForm::reduced);
  EXPECT_EQ(as_vector(c.ekf.Q), (std::vector<double>{2e-4, 2e-4, 2e-2}));
  EXPECT_EQ(c.ekf.R_euler, (std::vector<double>{0.08, 0.98, 0.98}));
  EXPECT_NEAR(c.ekf.P0_sigma.z(), 10.0 * kDeg, 1e-15);  // P0_deg default [5, 5, 10]
  EXPECT_EQ(c.ekf.p_max_multiple, 100.0);                // SCHEMA.md default
  expect_adis16407(c.sensor);
  expect_default_measurement_and_gps(c);
}

TEST_F(ConfigFile, OptionalTablesConvertToSi) {
  const EstimatorConfig c = load_config(write(std::string(kBase) + R"(
[measurement]
gravity = 9.81
accel_gate = 0.2
pitch_limit_deg = 80.0
declination_deg = -90.0
swing = [0.1, -0.2, 0.3, -0.4, 0.5]
centripetal = true

[gps]
speed_on_kmh = 5.0
hysteresis_kmh = 1.0
max_age_s = 1.5

[mounting]
yaw_deg = 90.0
)"));
  EXPECT_EQ(c.measurement.gravity, 9.81);
  EXPECT_EQ(c.measurement.accel_gate, 0.2);
  EXPECT_NEAR(c.measurement.pitch_limit, 1.3962634016, 1e-9);  // 80 deg
  EXPECT_NEAR(c.measurement.declination, -1.5707963268, 1e-9);
  EXPECT_EQ(c.measurement.swing, (std::vector<double>{0.1, -0.2, 0.3, -0.4, 0.5}));
  EXPECT_TRUE(c.measurement.centripetal);
  EXPECT_EQ(c.gps.speed_on_kmh, 5.0);
  EXPECT_EQ(c.gps.hysteresis_kmh, 1.0);
  EXPECT_EQ(c.gps.max_age_s, 1.5);
  // C_s^b = Rz(90 deg): sensor x maps to body y.
  Mat3 rz90;
  rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(c.mounting.isApprox(rz90, 1e-15)) << c.mounting;
}

TEST_F(ConfigFile, MountingRollAndSensorOverridesConvertToSi) {
  const EstimatorConfig c = load_config(write(std::string(kBase) + R"(
[sensor]
name = "other"
gyro_lsb_dps = 0.0125
gyro_range_dps = 75.0
accel_lsb_mg = 1.0
accel_range_g = 2.0
mag_lsb_mgauss = 2.0
mag_range_gauss = 4.0

[mounting]
roll_deg = 90.0
)"));
  // C_s^b = Rx(90 deg): sensor y maps to body z.
  Mat3 rx90;
  rx90 << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  EXPECT_TRUE(c.mounting.isApprox(rx90, 1e-15)) << c.mounting;
  EXPECT_EQ(c.sensor.name, "other");
  expect_triad(c.sensor.gyro, 2.1816616e-4, 6000);  // 0.0125 deg/s = pi/14400 rad/s
  expect_triad(c.sensor.accel, 9.80665e-3, 2000);   // 1 mg
  expect_triad(c.sensor.mag, 0.2, 2000);            // 2 mgauss = 0.2 uT
}

TEST_F(ConfigFile, IntegersAreAcceptedWhereNumbersAreExpected) {
  const EstimatorConfig c =
      load_config(write(edited("sample_rate_hz = 50.0", "sample_rate_hz = 100")));
  EXPECT_EQ(c.sample_rate_hz, 100.0);
}

TEST_F(ConfigFile, EnumsAreRead) {
  const EstimatorConfig c = load_config(
      write(edited("kind = \"mpo\"\nform = \"quat\"", "kind = \"ekf\"\nform = \"euler\"")));
  EXPECT_EQ(c.kind, EstimatorKind::ekf);
  EXPECT_EQ(c.form, Form::euler);
  const EstimatorConfig literal =
      load_config(write(edited("Np = 1\n", "Np = 1\ngain_form = \"literal\"\n")));
  EXPECT_EQ(literal.mpo.gain_form, GainForm::literal);
}

// --- errors ------------------------------------------------------------------------------

TEST_F(ConfigFile, SyntaxErrorNamesTheParserLine) {
  const std::string text = edited("Np = 1", "Np = = 1");
  const std::string path = write(text);
  try {
    load_config(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    const int line = line_of(text, "Np = = 1");
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.key(), "");
    EXPECT_EQ(what.rfind(path + ":" + std::to_string(line) + ": TOML syntax error", 0), 0u) << what;
  }
}

TEST_F(ConfigFile, UnknownKeyIsATypoNotADefault) {
  const std::string text = edited("Np = 1\n", "Np = 1\nNP = 2\n");
  expect_error(text, line_of(text, "NP = 2"), "mpo.NP", "unknown key in [mpo]");
}

TEST_F(ConfigFile, UnknownTopLevelKey) {
  const std::string text = edited("name = \"test\"", "name = \"test\"\nnmae = \"x\"");
  expect_error(text, 2, "nmae", "unknown key at the top level");
}

TEST_F(ConfigFile, UnknownTableIsATypoNotADefault) {
  const std::string text = std::string(kBase) + "\n[mesurement]\ngravity = 9.8\n";
  expect_error(text, line_of(text, "[mesurement]"), "mesurement", "unknown table [mesurement]");
}

TEST_F(ConfigFile, UnknownSubTable) {
  const std::string text = std::string(kBase) + "\n[mpo.quatt]\nR = [1, 1, 1, 1]\n";
  expect_error(text, line_of(text, "[mpo.quatt]"), "mpo.quatt", "unknown table [mpo.quatt]");
}

TEST_F(ConfigFile, MissingRequiredKeyNamesTheTableLine) {
  const std::string text = edited("Np = 1\n", "");
  expect_error(text, line_of(text, "[mpo]"), "mpo.Np", "required key is missing in [mpo]");
}

TEST_F(ConfigFile, MissingNameNamesTheFirstLine) {
  expect_error(edited("name = \"test\"", "# no name"), 1, "name",
               "required key is missing at the top level");
}

TEST_F(ConfigFile, MissingRequiredTable) {
  const std::string text = edited("[ekf.euler]\nR = [0.08, 0.98, 0.98]\n", "");
  expect_error(text, line_of(text, "[ekf]"), "ekf.euler", "required table is missing in [ekf]");
}

TEST_F(ConfigFile, WrongTypes) {
  std::string text = edited("Np = 1", "Np = \"one\"");
  expect_error(text, line_of(text, "Np = \"one\""), "mpo.Np", "expected an integer in [1, 1000]");
  text = edited("sample_rate_hz = 50.0", "sample_rate_hz = \"50\"");
  expect_error(text, line_of(text, "sample_rate_hz"), "estimator.sample_rate_hz",
               "expected a number > 0, got the string \"50\"");
  text = std::string(kBase) + "\n[measurement]\ncentripetal = 1\n";
  expect_error(text, line_of(text, "centripetal"), "measurement.centripetal",
               "expected true or false, got 1");
  text = edited("[estimator]\nkind = \"mpo\"\nform = \"quat\"\nsample_rate_hz = 50.0",
                "estimator = 3");
  expect_error(text, line_of(text, "estimator = 3"), "estimator", "expected a table, got 3");
  text = edited("Q = [1e-4, 1e-4, 1e-2]", "Q = 1e-4");
  expect_error(text, line_of(text, "Q = 1e-4"), "mpo.Q", "expected 3 numbers > 0, got 0.0001");
}

TEST_F(ConfigFile, WrongVectorLength) {
  const std::string text = edited("a = [0.99999, 0.9999, 0.9999, 0.99999]", "a = [0.5, 0.5, 0.5]");
  // The message of the schema's example.
  expect_error(text, line_of(text, "a = [0.5, 0.5, 0.5]\nN = [1"), "mpo.quat.a",
               "expected 4 numbers in [0, 1), got 3");
  const std::string swing = std::string(kBase) + "\n[measurement]\nswing = [0, 0, 0, 0]\n";
  expect_error(swing, line_of(swing, "swing"), "measurement.swing", "expected 5 numbers, got 4");
}

TEST_F(ConfigFile, PoleOutsideUnitIntervalNamesTheElementLine) {
  const std::string text =
      edited("a = [0.99999, 0.9999, 0.9999, 0.99999]", "a = [\n  0.5,\n  1.0,\n  0.5,\n  0.5]");
  expect_error(text, line_of(text, "1.0,"), "mpo.quat.a",
               "expected 4 numbers in [0, 1), element 2 is 1 (a floating-point number)");
  const std::string negative = edited("a = [0.5, 0.5, 0.5]", "a = [0.5, -0.1, 0.5]");
  expect_error(negative, line_of(negative, "a = [0.5, -0.1"), "mpo.euler.a", "element 2 is -0.1");
}

TEST_F(ConfigFile, TermCountsMustBeIntegersOfAtLeastOne) {
  std::string text = edited("N = [1, 1, 1, 1]", "N = [1, 1.5, 1, 1]");
  expect_error(text, line_of(text, "N = [1, 1.5"), "mpo.quat.N",
               "expected 4 integers in [1, 1000], element 2 is 1.5");
  text = edited("N = [20, 20, 40]", "N = [20, 0, 40]");
  expect_error(text, line_of(text, "N = [20, 0"), "mpo.euler.N", "element 2 is 0");
  text = edited("N = [1, 1, 1, 1]", "N = [1, 1, 1, 1.0]");
  expect_error(text, line_of(text, "N = [1, 1, 1, 1.0]"), "mpo.quat.N",
               "element 4 is 1 (a floating-point number)");
  text = edited("Np = 1", "Np = 0");
  expect_error(text, line_of(text, "Np = 0"), "mpo.Np", "expected an integer in [1, 1000], got 0");
  text = edited("Np = 1", "Np = 2.0");
  expect_error(text, line_of(text, "Np = 2.0"), "mpo.Np", "got 2 (a floating-point number)");
}

TEST_F(ConfigFile, WeightsMustBePositive) {
  std::string text = edited("R = [1e-3, 1e-2, 1e-2, 1e-2]", "R = [1e-3, 0, 1e-2, 1e-2]");
  expect_error(text, line_of(text, "R = [1e-3, 0"), "mpo.quat.R",
               "expected 4 numbers > 0, element 2 is 0");
  text = edited("Q = [2e-4, 2e-4, 2e-2]", "Q = [2e-4, -2e-4, 2e-2]");
  expect_error(text, line_of(text, "Q = [2e-4, -2e-4"), "ekf.Q", "element 2 is -0.0002");
  text = edited("R = [0.08, 0.98, 0.98]", "R = [0.08, nan, 0.98]");
  expect_error(text, line_of(text, "R = [0.08, nan"), "ekf.euler.R", "element 2 is nan");
}

TEST_F(ConfigFile, OtherRangesAreChecked) {
  struct Case {
    const char* table_text;
    const char* key;
    const char* fragment;
  };
  const Case cases[] = {
      {"[estimator]\nsample_rate_hz = 0", "estimator.sample_rate_hz", "expected a number > 0"},
      {"[measurement]\ngravity = -9.8", "measurement.gravity", "expected a number > 0"},
      {"[measurement]\naccel_gate = 0", "measurement.accel_gate", "in (0, 1], got 0"},
      {"[measurement]\npitch_limit_deg = 90", "measurement.pitch_limit_deg", "in (0, 90), got 90"},
      {"[measurement]\ndeclination_deg = 200", "measurement.declination_deg", "in [-180, 180]"},
      {"[gps]\nmax_age_s = 0", "gps.max_age_s", "expected a number > 0"},
      {"[gps]\nhysteresis_kmh = -1", "gps.hysteresis_kmh", "expected a number >= 0"},
      {"[mounting]\npitch_deg = 91", "mounting.pitch_deg", "in [-90, 90]"},
      {"[ekf]\nQ = [1, 1, 1]\nP0_deg = [5, 0, 10]", "ekf.P0_deg", "in (0, 180], element 2 is 0"},
      {"[ekf]\nQ = [1, 1, 1]\np_max_multiple = 1", "ekf.p_max_multiple", "in [2, 1e9]"},
      {"[estimator]\nkind = \"kalman\"", "estimator.kind",
       "expected one of \"mpo\", \"ekf\", got the string \"kalman\""},
      {"[estimator]\nform = \"euler321\"", "estimator.form", "expected one of \"quat\", \"euler\""},
      {"[mpo]\nNp = 1\nQ = [1, 1, 1]\ngain_form = \"full\"", "mpo.gain_form",
       "expected one of \"reduced\", \"literal\""},
      {"[sensor]\nname = \"\"", "sensor.name", "expected a non-empty string"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.table_text);
    const std::string table = c.table_text;
    // Replace the base's own table of that name, or append a new one.
    const std::string header = table.substr(0, table.find('\n') + 1);
    std::string text = kBase;
    const std::size_t at = text.find(header);
    if (at == std::string::npos) {
      text += "\n" + table + "\n";
    } else {
      text.replace(at, text.find("\n\n", at) - at, table);
    }
    const std::string last_line = table.substr(table.rfind('\n') + 1);
    expect_error(text, line_of(text, last_line), c.key, c.fragment);
  }
}

TEST_F(ConfigFile, CountsMustFitInt16) {
  // 2000 / 0.05 = 40000 counts > 32767.
  const std::string text = std::string(kBase) + "\n[sensor]\ngyro_range_dps = 2000.0\n";
  expect_error(text, line_of(text, "gyro_range_dps"), "sensor.gyro_range_dps",
               "gives 40000 counts; expected 1 to 32767");
  // Only the LSB given: 18 g / 0.5 mg = 36000 counts.
  const std::string lsb = std::string(kBase) + "\n[sensor]\naccel_lsb_mg = 0.5\n";
  expect_error(lsb, line_of(lsb, "accel_lsb_mg"), "sensor.accel_lsb_mg", "gives 36000 counts");
}

TEST_F(ConfigFile, HysteresisMustStayBelowTheSwitchOnSpeed) {
  const std::string text =
      std::string(kBase) + "\n[gps]\nspeed_on_kmh = 3.0\nhysteresis_kmh = 3.0\n";
  expect_error(text, line_of(text, "hysteresis_kmh"), "gps.hysteresis_kmh",
               "expected hysteresis_kmh < speed_on_kmh (3), got 3");
  // The default hysteresis (0.5 km/h) against a lower switch-on speed.
  const std::string low = std::string(kBase) + "\n[gps]\nspeed_on_kmh = 0.4\n";
  expect_error(low, line_of(low, "[gps]"), "gps.hysteresis_kmh", "got 0.5");
}

TEST_F(ConfigFile, UnreadableFileNamesThePath) {
  const std::string missing = (dir_ / "does_not_exist.toml").string();
  try {
    load_config(missing);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), missing);
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read the configuration: no such file");
  }
  try {
    load_config(dir_.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

TEST_F(ConfigFile, EmptyFileMissesTheName) {
  const std::string path = write("");
  try {
    load_config(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "name");
    EXPECT_NE(std::string(e.what()).find("required key is missing"), std::string::npos) << e.what();
  }
}
