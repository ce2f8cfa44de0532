// Tests of the generator's configuration (issue 3, "Configuration"): the [fixed_point] keys
// and `base` of model/config, the 20 committed codegen/configs/, the canonical text and
// its FNV-1a content hash. Expected values come from the file names, the presets' printed
// numbers, hand-counted line numbers and FNV's published vectors, never from the loader.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "codegen/config/config_hash.hpp"
#include "codegen/config/generator_config.hpp"
#include "model/config/config.hpp"

using namespace mpo;
using namespace mpo::codegen;

namespace {

const std::filesystem::path kSourceRoot =
    std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
const std::filesystem::path kConfigsDir = kSourceRoot / "codegen" / "configs";
const std::filesystem::path kPresetsDir = kSourceRoot / "model" / "presets";

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The 1-based line of the first line of `file` that starts with `prefix` (0 if none):
// counted here, independently of the loader.
int line_starting_with(const std::filesystem::path& file, const std::string& prefix) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind(prefix, 0) == 0) return n;
  return 0;
}

bool same_file(const std::string& a, const std::filesystem::path& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);
}

// ---------------------------------------------------------------------------------------
// The 20 committed configurations.

struct Expected {
  std::string name, kind, form, base;
};

std::vector<Expected> expected_configs() {
  const std::vector<std::pair<std::string, std::string>> scenarios = {
      {"uav", "uav"},           {"ground", "ground"},
      {"uav_tuned", "uav_tuned"}, {"ground_tuned", "ground_tuned"},
      {"broad", "broad_tuned"}};
  std::vector<Expected> out;
  for (const char* kind : {"mpo", "ekf"})
    for (const char* form : {"quat", "euler"})
      for (const auto& [scenario, base] : scenarios)
        out.push_back({std::string(kind) + "_" + form + "_" + scenario, kind, form, base});
  return out;
}

// The schema's [fixed_point] defaults (model/config/SCHEMA.md): what every committed
// configuration states, and what a table that leaves a key out gets.
void expect_default_fixed_point(const FixedPointParams& f) {
  EXPECT_EQ(f.rounding, FixedRounding::half_even);
  EXPECT_EQ(f.headroom_bits, 1);
  EXPECT_EQ(f.overflow, OverflowPolicy::saturate);
  EXPECT_EQ(f.atan2_max_error, 2e-8);
  EXPECT_EQ(f.asin_max_error, 5e-8);
  EXPECT_EQ(f.sincos_max_error, 2e-8);
  EXPECT_EQ(f.profile, "");
}

// Issue 6's configurations: written by `mpo tune` (verification/tuning/README.md), by
// `mpo calibrate` (README.md, "Magnetometer calibration"), and the paper's forms with
// bias states (MPO and EKF).
const char* const kTunedConfigs[] = {"mpo_vector_broad_best", "mpo_quat_ground_tuned_calibrated", "mpo_quat_bias_broad",
                                     "ekf_quat_bias_broad"};

TEST(CodegenConfigs, TheTwentyFilesAreExactlyTheIssuesList) {
  std::set<std::string> found, wanted;
  for (const std::string& f : generator_config_files(kConfigsDir.string()))
    found.insert(std::filesystem::path(f).stem().string());
  for (const Expected& e : expected_configs()) wanted.insert(e.name);
  EXPECT_EQ(wanted.size(), 20u);
  for (const char* tuned : kTunedConfigs) wanted.insert(tuned);
  EXPECT_EQ(found, wanted);
}

// `mpo generate` names the output folder after the configuration's name, and the catalog
// finds a configuration by its file: the two must agree (a tuned file renamed after
// `mpo tune` wrote it keeps the old name inside).
TEST(CodegenConfigs, EveryNameIsItsFileStem) {
  for (const std::string& file : generator_config_files(kConfigsDir.string()))
    EXPECT_EQ(load_generator_config(file).name, std::filesystem::path(file).stem().string()) << file;
}

TEST(CodegenConfigs, ListingIsSortedFullPaths) {
  const std::vector<std::string> files = generator_config_files(kConfigsDir.string());
  ASSERT_EQ(files.size(), 24u);
  EXPECT_EQ(std::filesystem::path(files.front()).filename().string(), "ekf_euler_broad.toml");
  EXPECT_EQ(std::filesystem::path(files.back()).filename().string(), "mpo_vector_broad_best.toml");
  for (std::size_t i = 1; i < files.size(); ++i) EXPECT_LT(files[i - 1], files[i]);
  EXPECT_THROW(generator_config_files((kConfigsDir / "no_such_folder").string()), ConfigError);
}

void expect_adis16407(const SensorSpec& s) {
  EXPECT_EQ(s.name, "ADIS16407");
  EXPECT_NEAR(s.gyro.lsb, 0.05 * kDeg, 1e-15);  // 0.05 deg/s
  EXPECT_EQ(s.gyro.max_count, 6000);             // 300 / 0.05
  EXPECT_EQ(s.accel.max_count, 5401);            // 18 / 0.003333 = 5400.5
  EXPECT_EQ(s.mag.max_count, 5000);              // 2.5 / 0.0005
}

void expect_virtual16(const SensorSpec& s) {
  EXPECT_EQ(s.name, "virtual16-broad");
  EXPECT_NEAR(s.gyro.lsb, 0.0625 * kDeg, 1e-15);  // 0.0625 deg/s
  EXPECT_EQ(s.gyro.max_count, 32000);              // 2000 / 0.0625
  EXPECT_EQ(s.accel.max_count, 32000);             // 16 / 0.0005
  EXPECT_EQ(s.mag.max_count, 8000);                // 8 / 0.001
}

TEST(CodegenConfigs, EachLoadsWithTheKindFormRateAndSensorOfItsName) {
  for (const Expected& e : expected_configs()) {
    SCOPED_TRACE(e.name);
    const EstimatorConfig c =
        load_generator_config((kConfigsDir / (e.name + ".toml")).string());
    EXPECT_EQ(c.name, e.name);
    EXPECT_STREQ(to_string(c.kind), e.kind.c_str());
    EXPECT_STREQ(to_string(c.form), e.form.c_str());
    if (e.base == "broad_tuned") {
      EXPECT_EQ(c.sample_rate_hz, 285.714);
      expect_virtual16(c.sensor);
    } else {
      EXPECT_EQ(c.sample_rate_hz, 50.0);
      expect_adis16407(c.sensor);
    }
    // The paper's presets run Np = 1 (Tables 2, 5); the tuned ones Np = 3.
    EXPECT_EQ(c.mpo.Np, (e.base == "uav" || e.base == "ground") ? 1 : 3);
    EXPECT_TRUE(c.fixed_point.present);
    expect_default_fixed_point(c.fixed_point);
  }
}

TEST(CodegenConfigs, TheBasesNumbersComeThrough) {
  // Table 2 (UAV): N_1x3 = [1 70 100]; Table 5 (ground): N_1x4 = [25 20 20 25].
  const EstimatorConfig uav = load_config((kConfigsDir / "mpo_euler_uav.toml").string());
  EXPECT_EQ(uav.mpo.euler.N, (std::vector<int>{1, 70, 100}));
  const EstimatorConfig ground = load_config((kConfigsDir / "ekf_quat_ground.toml").string());
  EXPECT_EQ(ground.mpo.quat.N, (std::vector<int>{25, 20, 20, 25}));
  // Eq. 83: R_3x3 = diag[0.09 0.99 0.99].
  EXPECT_EQ(ground.ekf.R_euler, (std::vector<double>{0.09, 0.99, 0.99}));
  EXPECT_TRUE(load_config((kConfigsDir / "mpo_quat_uav_tuned.toml").string())
                  .measurement.centripetal);
}

// Each file is its preset with only the estimator choice, the name and [fixed_point]
// changed (ekf_euler_broad also widens P's clamp, ekf.p_max_multiple = 1e5: its P grows to
// 2e4 times its steady state near the pitch limit on BROAD): the canonical texts agree once
// those are set on the preset by hand.
TEST(CodegenConfigs, EachIsItsPresetPlusTheEstimatorChoiceAndFixedPoint) {
  for (const Expected& e : expected_configs()) {
    SCOPED_TRACE(e.name);
    EstimatorConfig want = load_preset(e.base);
    want.name = e.name;
    want.kind = e.kind == "mpo" ? EstimatorKind::mpo : EstimatorKind::ekf;
    want.form = e.form == "quat" ? Form::quat : Form::euler;
    want.fixed_point.present = true;  // every other key is at its schema default
    if (e.name == "ekf_euler_broad") want.ekf.p_max_multiple = 1e5;
    const EstimatorConfig got = load_config((kConfigsDir / (e.name + ".toml")).string());
    EXPECT_EQ(canonical_config_text(got), canonical_config_text(want));
  }
}

TEST(CodegenConfigs, HashesAreDistinct) {
  std::set<std::string> hashes;
  for (const std::string& f : generator_config_files(kConfigsDir.string()))
    hashes.insert(config_content_hash(load_config(f)));
  EXPECT_EQ(hashes.size(), 24u);
}

// ---------------------------------------------------------------------------------------
// Files written for one test.

// A complete configuration without `base`; line numbers below are counted in this text.
const char* const kFull = R"(name = "full"

[estimator]
kind = "ekf"
form = "euler"
sample_rate_hz = 285.714

[mpo]
Np = 3
Q = [1e-2, 1e-2, 1e-2]

[mpo.quat]
a = [0.5, 0.5, 0.5, 0.5]
N = [4, 4, 4, 4]
R = [2.242e-4, 2.242e-4, 2.242e-4, 2.242e-4]

[mpo.euler]
a = [0.5, 0.5, 0.5]
N = [4, 4, 4]
R = [3.107e-4, 3.107e-4, 2.609e-3]

[ekf]
Q = [1e-4, 1e-4, 1e-4]
P0_deg = [10.0, 10.0, 30.0]

[ekf.quat]
R = [2.25e-3, 2.25e-3, 2.25e-3, 2.25e-3]

[ekf.euler]
R = [1e-2, 1e-2, 6.25e-2]

[fixed_point]
rounding = "floor"
headroom_bits = 2
overflow = "trap"
atan2_max_error = 3e-8
asin_max_error = 4e-8
sincos_max_error = 1e-8
)";
constexpr int kFixedPointLine = 32;  // "[fixed_point]" in kFull

class CodegenConfigFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/codegen_config_test_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // `text` with `from` replaced by `to` (which must occur).
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
  static std::string edited(const std::string& from, const std::string& to) {
    return replaced(kFull, from, to);
  }
  // kFull without its [fixed_point] table.
  static std::string without_fixed_point() {
    const std::string full = kFull;
    return full.substr(0, full.find("[fixed_point]"));
  }
  // Loads `text` expecting a ConfigError at `line` naming `key` with `needle` in it.
  void expect_error(const std::string& text, int line, const std::string& key,
                    const std::string& needle) {
    const std::string path = write("bad.toml", text);
    try {
      load_config(path);
      ADD_FAILURE() << "no error for key " << key;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      const std::string prefix = path + ":" + std::to_string(line) + ": key '" + key + "': ";
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }
  std::filesystem::path dir_;
};

// ---------------------------------------------------------------------------------------
// [fixed_point]

TEST_F(CodegenConfigFiles, FixedPointKeysAreRead) {
  const EstimatorConfig c = load_config(write("c.toml", kFull));
  EXPECT_TRUE(c.fixed_point.present);
  EXPECT_EQ(c.fixed_point.rounding, FixedRounding::floor);
  EXPECT_EQ(c.fixed_point.headroom_bits, 2);
  EXPECT_EQ(c.fixed_point.overflow, OverflowPolicy::trap);
  EXPECT_EQ(c.fixed_point.atan2_max_error, 3e-8);
  EXPECT_EQ(c.fixed_point.asin_max_error, 4e-8);
  EXPECT_EQ(c.fixed_point.sincos_max_error, 1e-8);
  const ir::FixedPointOptions o = fixed_point_options(c);
  EXPECT_EQ(o.headroom_bits, 2);
  EXPECT_EQ(o.rounding, ir::Rounding::floor);
}

TEST_F(CodegenConfigFiles, FixedPointDefaults) {
  const std::string only_rounding = edited(
      "rounding = \"floor\"\nheadroom_bits = 2\noverflow = \"trap\"\natan2_max_error = 3e-8\n"
      "asin_max_error = 4e-8\nsincos_max_error = 1e-8\n",
      "rounding = \"half_even\"\n");
  const EstimatorConfig c = load_config(write("c.toml", only_rounding));
  EXPECT_TRUE(c.fixed_point.present);
  expect_default_fixed_point(c.fixed_point);
  EXPECT_EQ(fixed_point_options(c).rounding, ir::Rounding::half_even);
}

TEST_F(CodegenConfigFiles, WithoutTheTableTheModelStillLoadsButTheGeneratorRefuses) {
  const std::string path = write("c.toml", without_fixed_point());
  EXPECT_FALSE(load_config(path).fixed_point.present);
  try {
    load_generator_config(path);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.key(), "fixed_point");
  }
}

TEST_F(CodegenConfigFiles, GeneratorNeedsALowercaseIdentifierName) {
  const std::string path = write("c.toml", edited("name = \"full\"", "name = \"Full-1\""));
  EXPECT_NO_THROW(load_config(path));
  try {
    load_generator_config(path);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "name");
    EXPECT_NE(std::string(e.what()).find("Full-1"), std::string::npos);
  }
  EXPECT_NO_THROW(load_generator_config(write("d.toml", kFull)));
}

TEST_F(CodegenConfigFiles, FixedPointUnknownKeyAndTable) {
  expect_error(edited("headroom_bits = 2", "headroom_bit = 2"), kFixedPointLine + 2,
               "fixed_point.headroom_bit", "unknown key in [fixed_point] (allowed: rounding,");
  expect_error(std::string(kFull) + "[fixed_point.extra]\nx = 1\n", kFixedPointLine + 7,
               "fixed_point.extra", "unknown table [fixed_point.extra]");
}

TEST_F(CodegenConfigFiles, FixedPointMissingRounding) {
  expect_error(edited("rounding = \"floor\"\n", ""), kFixedPointLine, "fixed_point.rounding",
               "required key is missing in [fixed_point]");
}

TEST_F(CodegenConfigFiles, FixedPointWrongTypes) {
  expect_error(edited("rounding = \"floor\"", "rounding = 1"), kFixedPointLine + 1,
               "fixed_point.rounding", "expected one of \"half_up\", \"floor\", \"half_even\", got 1");
  expect_error(edited("headroom_bits = 2", "headroom_bits = 2.0"), kFixedPointLine + 2,
               "fixed_point.headroom_bits", "expected an integer in [1, 16], got 2");
  expect_error(edited("overflow = \"trap\"", "overflow = true"), kFixedPointLine + 3,
               "fixed_point.overflow", "expected one of \"saturate\", \"trap\", got true");
  expect_error(edited("atan2_max_error = 3e-8", "atan2_max_error = \"small\""),
               kFixedPointLine + 4, "fixed_point.atan2_max_error",
               "expected a number in [1e-9, 1e-3], got the string \"small\"");
  expect_error(std::string(kFull) + "profile = 3\n", kFixedPointLine + 7, "fixed_point.profile",
               "expected a non-empty string, got 3");
  const std::string not_a_table =
      replaced(without_fixed_point(), "name = \"full\"\n", "name = \"full\"\nfixed_point = 3\n");
  expect_error(not_a_table, 2, "fixed_point", "expected a table, got 3");
}

TEST_F(CodegenConfigFiles, FixedPointUnknownChoices) {
  expect_error(edited("rounding = \"floor\"", "rounding = \"nearest\""), kFixedPointLine + 1,
               "fixed_point.rounding", "got the string \"nearest\"");
  expect_error(edited("overflow = \"trap\"", "overflow = \"wrap\""), kFixedPointLine + 3,
               "fixed_point.overflow", "got the string \"wrap\"");
}

TEST_F(CodegenConfigFiles, FixedPointOutOfRange) {
  expect_error(edited("headroom_bits = 2", "headroom_bits = 0"), kFixedPointLine + 2,
               "fixed_point.headroom_bits", "expected an integer in [1, 16], got 0");
  expect_error(edited("headroom_bits = 2", "headroom_bits = 17"), kFixedPointLine + 2,
               "fixed_point.headroom_bits", "got 17");
  expect_error(edited("atan2_max_error = 3e-8", "atan2_max_error = 0.0"), kFixedPointLine + 4,
               "fixed_point.atan2_max_error", "expected a number in [1e-9, 1e-3]");
  expect_error(edited("asin_max_error = 4e-8", "asin_max_error = -4e-8"), kFixedPointLine + 5,
               "fixed_point.asin_max_error", "got -4e-08");
  expect_error(edited("asin_max_error = 4e-8", "asin_max_error = 1e-10"), kFixedPointLine + 5,
               "fixed_point.asin_max_error", "got 1e-10");
  expect_error(edited("sincos_max_error = 1e-8", "sincos_max_error = 2e-3"),
               kFixedPointLine + 6, "fixed_point.sincos_max_error", "got 0.002");
  expect_error(edited("sincos_max_error = 1e-8", "sincos_max_error = nan"), kFixedPointLine + 6,
               "fixed_point.sincos_max_error", "expected a number in [1e-9, 1e-3]");
  // The ends of the allowed range are allowed.
  std::string ends = edited("headroom_bits = 2", "headroom_bits = 16");
  ends = replaced(ends, "atan2_max_error = 3e-8", "atan2_max_error = 1e-9");
  ends = replaced(ends, "asin_max_error = 4e-8", "asin_max_error = 1e-3");
  const EstimatorConfig c = load_config(write("ends.toml", ends));
  EXPECT_EQ(c.fixed_point.headroom_bits, 16);
  EXPECT_EQ(c.fixed_point.atan2_max_error, 1e-9);
  EXPECT_EQ(c.fixed_point.asin_max_error, 1e-3);
}

TEST_F(CodegenConfigFiles, ProfileIsRelativeToTheFileThatNamesIt) {
  const std::string path =
      write("sub/c.toml", std::string(kFull) + "profile = \"../profiles/full.csv\"\n");
  const EstimatorConfig c = load_config(path);
  EXPECT_EQ(c.fixed_point.profile, "../profiles/full.csv");
  EXPECT_EQ(c.fixed_point.profile_path, (dir_ / "profiles" / "full.csv").string());
  expect_error(std::string(kFull) + "profile = \"/abs/full.csv\"\n", kFixedPointLine + 7,
               "fixed_point.profile", "expected a path relative to the configuration file");
  expect_error(std::string(kFull) + "profile = \"\"\n", kFixedPointLine + 7,
               "fixed_point.profile", "expected a non-empty string");
}

// ---------------------------------------------------------------------------------------
// base = "<preset>"

TEST_F(CodegenConfigFiles, BaseOverridesOneArrayAndKeepsTheRest) {
  const EstimatorConfig c = load_config(write("c.toml", R"(base = "uav"
name = "c"
[mpo.quat]
N = [2, 3, 4, 5]
)"));
  EXPECT_EQ(c.name, "c");
  EXPECT_EQ(c.mpo.quat.N, (std::vector<int>{2, 3, 4, 5}));
  // Table 2 and eq. 83 stay for every other key of [mpo.quat], [mpo.euler], [ekf].
  EXPECT_EQ(c.mpo.quat.a, (std::vector<double>{0.99999, 0.9999, 0.9999, 0.99999}));
  EXPECT_EQ(c.mpo.R_quat, (std::vector<double>{1e-3, 1e-2, 1e-2, 1e-2}));
  EXPECT_EQ(c.mpo.euler.N, (std::vector<int>{1, 70, 100}));
  EXPECT_EQ(c.ekf.R_euler, (std::vector<double>{0.09, 0.99, 0.99}));
  EXPECT_NEAR(c.measurement.declination, 5.0 * kDeg, 1e-15);
  EXPECT_EQ(c.source, (dir_ / "c.toml").string());  // the configuration's file, not the preset's
}

TEST_F(CodegenConfigFiles, BaseArraysAreReplacedNotMerged) {
  const EstimatorConfig c = load_config(write("c.toml", R"(base = "ground"
name = "c"
[mpo.euler]
a = [0.1, 0.2, 0.3]
)"));
  EXPECT_EQ(c.mpo.euler.a, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(c.mpo.euler.N, (std::vector<int>{20, 20, 40}));  // Table 5
}

TEST_F(CodegenConfigFiles, BaseOverridesOneTableKey) {
  const EstimatorConfig c = load_config(write("c.toml", R"(base = "ground_tuned"
name = "c"
[mpo]
Np = 5
[gps]
speed_on_kmh = 5.0
)"));
  EXPECT_EQ(c.mpo.Np, 5);
  EXPECT_EQ(c.mpo.Q, Vec3(1e-2, 1e-2, 1e-2));  // the preset's, beside the override
  EXPECT_EQ(c.mpo.quat.N, (std::vector<int>{4, 4, 4, 4}));
  EXPECT_EQ(c.gps.speed_on_kmh, 5.0);  // a table the preset does not have
  EXPECT_EQ(c.gps.hysteresis_kmh, 0.5);
}

TEST_F(CodegenConfigFiles, WithoutANameTheBasesNameStays) {
  EXPECT_EQ(load_config(write("c.toml", "base = \"uav\"\n")).name, "uav");
}

TEST_F(CodegenConfigFiles, ErrorInTheOverrideNamesTheConfiguration) {
  const std::string text = "base = \"uav\"\nname = \"c\"\n[mpo.quat]\na = [0.5, 1.5, 0.5, 0.5]\n";
  expect_error(text, 4, "mpo.quat.a", "element 2 is 1.5");
  expect_error("base = \"uav\"\nname = \"c\"\n[mpo]\nNP = 3\n", 4, "mpo.NP", "unknown key");
}

// A finer gyro LSB in the configuration makes the preset's own range (300 deg/s) overflow
// int16; the loader blames the range key, so the message names the preset's file and line.
TEST_F(CodegenConfigFiles, ErrorAtAValueOfTheBaseNamesThePresetsFileAndLine) {
  const std::string path =
      write("c.toml", "base = \"uav\"\nname = \"c\"\n[sensor]\ngyro_lsb_dps = 0.001\n");
  try {
    load_config(path);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(same_file(e.file(), kPresetsDir / "uav.toml")) << e.what();
    EXPECT_EQ(e.line(), line_starting_with(kPresetsDir / "uav.toml", "gyro_range_dps"));
    EXPECT_EQ(e.key(), "sensor.gyro_range_dps");
    EXPECT_NE(std::string(e.what()).find("300000 counts"), std::string::npos) << e.what();
  }
}

TEST_F(CodegenConfigFiles, ErrorInsideAPresetNamesThePresetFile) {
  const std::string preset = write("presets/p.toml", std::string(kFull) + "headroom = 3\n");
  const std::string path = write("c.toml", "base = \"p\"\nname = \"c\"\n");
  try {
    load_config(path, (dir_ / "presets").string());
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), preset);
    EXPECT_EQ(e.line(), kFixedPointLine + 7);
    EXPECT_EQ(e.key(), "fixed_point.headroom");
  }
}

TEST_F(CodegenConfigFiles, ABadPresetValueTheConfigurationReplacesIsNeverRead) {
  const std::string preset =
      write("presets/p.toml", replaced(kFull, "headroom_bits = 2", "headroom_bits = 0"));
  const std::string presets = (dir_ / "presets").string();
  try {
    load_config(write("c.toml", "base = \"p\"\nname = \"c\"\n"), presets);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), preset);
    EXPECT_EQ(e.line(), kFixedPointLine + 2);
    EXPECT_EQ(e.key(), "fixed_point.headroom_bits");
  }
  const EstimatorConfig d = load_config(
      write("d.toml", "base = \"p\"\nname = \"d\"\n[fixed_point]\nheadroom_bits = 3\n"), presets);
  EXPECT_EQ(d.fixed_point.headroom_bits, 3);
  EXPECT_EQ(d.fixed_point.rounding, FixedRounding::floor);  // the preset's, beside it
}

TEST_F(CodegenConfigFiles, UnknownBaseListsThePresets) {
  expect_error("name = \"c\"\nbase = \"uav_tunned\"\n", 2, "base",
               "expected the name of a preset (broad_tuned, ground, ground_tuned, uav, "
               "uav_tuned), got the string \"uav_tunned\"");
  expect_error("name = \"c\"\nbase = 3\n", 2, "base", "expected a non-empty string, got 3");
  // A name can never reach outside the preset folder.
  expect_error("name = \"c\"\nbase = \"../presets/uav\"\n", 2, "base", "expected the name");
}

TEST_F(CodegenConfigFiles, BaseWithABaseIsAnError) {
  const std::string preset =
      write("presets/p.toml", "# a preset\nbase = \"q\"\n" + std::string(kFull));
  write("presets/q.toml", kFull);
  const std::string path = write("c.toml", "base = \"p\"\nname = \"c\"\n");
  try {
    load_config(path, (dir_ / "presets").string());
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), preset);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "base");
    EXPECT_NE(std::string(e.what()).find("one level only"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------
// Canonical text and hash.

// kFull rewritten: tables and keys in another order, comments, blank lines, other
// spellings of the same numbers, an inline table, and in another folder.
const char* const kFullReordered = R"(# the same configuration, written differently
[fixed_point]   # generator keys first
sincos_max_error = 0.00000001
asin_max_error   = 4.0e-8
atan2_max_error  = 3E-8
overflow = 'trap'
headroom_bits = +2
rounding = "floor"

[ekf.euler]
R = [ 0.01, 1e-2,
      0.0625, ]

[mpo.euler]
R = [3.107e-4, 3.107e-4, 2.609e-3]
N = [4, 4, 4]
a = [0.5, 5e-1, 0.50]

[estimator]
sample_rate_hz = 285.7140
form = "euler"
kind = "ekf"

[ekf]
P0_deg = [10, 10, 30]
Q = [0.0001, 0.0001, 0.0001]
quat = { R = [2.25e-3, 2.25e-3, 2.25e-3, 2.25e-3] }

[mpo]
Q = [1e-2, 1e-2, 1e-2]
Np = 3
quat.a = [0.5, 0.5, 0.5, 0.5]
quat.N = [4, 4, 4, 4]
quat.R = [2.242e-4, 2.242e-4, 2.242e-4, 2.242e-4]
)";

TEST_F(CodegenConfigFiles, CanonicalTextIgnoresCommentsOrderFormattingAndPath) {
  const EstimatorConfig a = load_config(write("a.toml", kFull));
  const EstimatorConfig b = load_config(
      write("elsewhere/b.toml", std::string("name = \"full\"\n") + kFullReordered));
  EXPECT_EQ(canonical_config_text(a), canonical_config_text(b));
  EXPECT_EQ(config_content_hash(a), config_content_hash(b));
  EXPECT_EQ(canonical_config_text(a).find(dir_.string()), std::string::npos);
  EXPECT_EQ(canonical_config_text(a).find('#'), std::string::npos);
}

// The same values through `base` or spelled out give the same hash.
TEST_F(CodegenConfigFiles, CanonicalTextIgnoresWhereAValueWasWritten) {
  std::ifstream in(kPresetsDir / "broad_tuned.toml");
  std::stringstream preset;
  preset << in.rdbuf();
  std::string spelled = preset.str();
  spelled.replace(spelled.find("name = \"broad_tuned\""), 20, "name = \"x\"");
  spelled += "\n[fixed_point]\nrounding = \"half_up\"\n";
  const EstimatorConfig a = load_config(write("a.toml", spelled));
  const EstimatorConfig b = load_config(
      write("b.toml", "base = \"broad_tuned\"\nname = \"x\"\n[fixed_point]\n"
                      "rounding = \"half_up\"\n"));
  EXPECT_EQ(config_content_hash(a), config_content_hash(b));
}

TEST_F(CodegenConfigFiles, CanonicalTextHasFixedLinesInSiUnits) {
  const std::string t = canonical_config_text(load_config(write("a.toml", kFull)));
  EXPECT_EQ(t.rfind("canonical = \"mpo-estimator-config/1\"\nname = \"full\"\n", 0), 0u);
  // 285.714 is not a double: the nearest one, to 17 significant digits.
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.17g", 285.714);
  EXPECT_NE(t.find(std::string("estimator.sample_rate_hz = ") + rate + "\n"), std::string::npos);
  EXPECT_NE(t.find("mpo.Np = 3\n"), std::string::npos);
  EXPECT_NE(t.find("mpo.quat.N = [4, 4, 4, 4]\n"), std::string::npos);
  EXPECT_NE(t.find("fixed_point.rounding = \"floor\"\n"), std::string::npos);
  EXPECT_NE(t.find("fixed_point.headroom_bits = 2\n"), std::string::npos);
  EXPECT_NE(t.find("fixed_point.overflow = \"trap\"\n"), std::string::npos);
  EXPECT_NE(t.find("sensor.gyro.max_count = 6000\n"), std::string::npos);  // ADIS16407 default
  EXPECT_NE(t.find("mounting.C_s_b = [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"), std::string::npos);
  EXPECT_EQ(t.back(), '\n');
  const std::string h = config_content_hash(load_config(write("a.toml", kFull)));
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(h, hex64(fnv1a_64(t)));
}

TEST_F(CodegenConfigFiles, OneUlpInTheFileChangesTheHash) {
  char bumped[64];
  std::snprintf(bumped, sizeof bumped, "sample_rate_hz = %.17g",
                std::nextafter(285.714, 1000.0));
  const EstimatorConfig a = load_config(write("a.toml", kFull));
  const EstimatorConfig b =
      load_config(write("b.toml", edited("sample_rate_hz = 285.714", bumped)));
  EXPECT_EQ(b.sample_rate_hz, std::nextafter(285.714, 1000.0));
  EXPECT_NE(canonical_config_text(a), canonical_config_text(b));
  EXPECT_NE(config_content_hash(a), config_content_hash(b));
}

// Every field of EstimatorConfig except the two paths: one ulp (or one count, or the other
// choice) changes the hash; the paths do not.
TEST_F(CodegenConfigFiles, EveryFieldIsInTheHash) {
  const EstimatorConfig base = load_config(write("a.toml", kFull));
  const std::string h0 = config_content_hash(base);
  auto ulp = [](double& v) { v = std::nextafter(v, HUGE_VAL); };
  const std::vector<std::pair<const char*, std::function<void(EstimatorConfig&)>>> changes = {
      {"name", [](EstimatorConfig& c) { c.name += "x"; }},
      {"kind", [](EstimatorConfig& c) { c.kind = EstimatorKind::mpo; }},
      {"form", [](EstimatorConfig& c) { c.form = Form::quat; }},
      {"sample_rate_hz", [&](EstimatorConfig& c) { ulp(c.sample_rate_hz); }},
      {"mpo.Np", [](EstimatorConfig& c) { c.mpo.Np += 1; }},
      {"mpo.Q.x", [&](EstimatorConfig& c) { ulp(c.mpo.Q.x()); }},
      {"mpo.Q.z", [&](EstimatorConfig& c) { ulp(c.mpo.Q.z()); }},
      {"mpo.gain_form", [](EstimatorConfig& c) { c.mpo.gain_form = GainForm::literal; }},
      {"mpo.quat.a", [&](EstimatorConfig& c) { ulp(c.mpo.quat.a[3]); }},
      {"mpo.quat.N", [](EstimatorConfig& c) { c.mpo.quat.N[0] += 1; }},
      {"mpo.R_quat", [&](EstimatorConfig& c) { ulp(c.mpo.R_quat[1]); }},
      {"mpo.euler.a", [&](EstimatorConfig& c) { ulp(c.mpo.euler.a[0]); }},
      {"mpo.euler.N", [](EstimatorConfig& c) { c.mpo.euler.N[2] += 1; }},
      {"mpo.R_euler", [&](EstimatorConfig& c) { ulp(c.mpo.R_euler[2]); }},
      {"ekf.Q", [&](EstimatorConfig& c) { ulp(c.ekf.Q.y()); }},
      {"ekf.R_quat", [&](EstimatorConfig& c) { ulp(c.ekf.R_quat[3]); }},
      {"ekf.R_euler", [&](EstimatorConfig& c) { ulp(c.ekf.R_euler[0]); }},
      {"ekf.P0_sigma", [&](EstimatorConfig& c) { ulp(c.ekf.P0_sigma.z()); }},
      {"ekf.p_max_multiple", [&](EstimatorConfig& c) { ulp(c.ekf.p_max_multiple); }},
      {"sensor.name", [](EstimatorConfig& c) { c.sensor.name = "other"; }},
      {"sensor.gyro.lsb", [&](EstimatorConfig& c) { ulp(c.sensor.gyro.lsb); }},
      {"sensor.gyro.min_count", [](EstimatorConfig& c) { c.sensor.gyro.min_count -= 1; }},
      {"sensor.accel.lsb", [&](EstimatorConfig& c) { ulp(c.sensor.accel.lsb); }},
      {"sensor.accel.max_count", [](EstimatorConfig& c) { c.sensor.accel.max_count += 1; }},
      {"sensor.mag.lsb", [&](EstimatorConfig& c) { ulp(c.sensor.mag.lsb); }},
      {"sensor.mag.max_count", [](EstimatorConfig& c) { c.sensor.mag.max_count -= 1; }},
      {"measurement.gravity", [&](EstimatorConfig& c) { ulp(c.measurement.gravity); }},
      {"measurement.accel_gate", [&](EstimatorConfig& c) { ulp(c.measurement.accel_gate); }},
      {"measurement.pitch_limit", [&](EstimatorConfig& c) { ulp(c.measurement.pitch_limit); }},
      {"measurement.declination", [&](EstimatorConfig& c) { ulp(c.measurement.declination); }},
      {"measurement.swing", [&](EstimatorConfig& c) { ulp(c.measurement.swing[4]); }},
      {"measurement.centripetal", [](EstimatorConfig& c) { c.measurement.centripetal = true; }},
      {"gps.speed_on_kmh", [&](EstimatorConfig& c) { ulp(c.gps.speed_on_kmh); }},
      {"gps.hysteresis_kmh", [&](EstimatorConfig& c) { ulp(c.gps.hysteresis_kmh); }},
      {"gps.max_age_s", [&](EstimatorConfig& c) { ulp(c.gps.max_age_s); }},
      {"mounting(0,0)", [&](EstimatorConfig& c) { ulp(c.mounting(0, 0)); }},
      {"mounting(2,1)", [&](EstimatorConfig& c) { ulp(c.mounting(2, 1)); }},
      {"magnetometer.offset", [&](EstimatorConfig& c) { ulp(c.magnetometer.offset.y()); }},
      {"magnetometer.soft_iron", [&](EstimatorConfig& c) { ulp(c.magnetometer.soft_iron(2, 0)); }},
      {"fixed_point.present", [](EstimatorConfig& c) { c.fixed_point.present = false; }},
      {"fixed_point.rounding",
       [](EstimatorConfig& c) { c.fixed_point.rounding = FixedRounding::half_up; }},
      {"fixed_point.headroom_bits", [](EstimatorConfig& c) { c.fixed_point.headroom_bits += 1; }},
      {"fixed_point.overflow",
       [](EstimatorConfig& c) { c.fixed_point.overflow = OverflowPolicy::saturate; }},
      {"fixed_point.atan2", [&](EstimatorConfig& c) { ulp(c.fixed_point.atan2_max_error); }},
      {"fixed_point.asin", [&](EstimatorConfig& c) { ulp(c.fixed_point.asin_max_error); }},
      {"fixed_point.sincos", [&](EstimatorConfig& c) { ulp(c.fixed_point.sincos_max_error); }},
      {"fixed_point.profile", [](EstimatorConfig& c) { c.fixed_point.profile = "p.csv"; }},
  };
  std::set<std::string> seen = {h0};
  for (const auto& [what, change] : changes) {
    EstimatorConfig c = base;
    change(c);
    const std::string h = config_content_hash(c);
    EXPECT_NE(h, h0) << what;
    EXPECT_TRUE(seen.insert(h).second) << what << " collides with another change";
  }
  EstimatorConfig moved = base;
  moved.source = "/somewhere/else.toml";
  moved.fixed_point.profile_path = "/somewhere/p.csv";
  EXPECT_EQ(config_content_hash(moved), h0);
}

// A [magnetometer] table that states the defaults leaves the canonical text (and so every
// generated file's hash) as it was before the table existed.
TEST_F(CodegenConfigFiles, DefaultMagnetometerCalibrationLeavesTheTextAlone) {
  const std::string t = canonical_config_text(load_config(write("a.toml", kFull)));
  EXPECT_EQ(t.find("magnetometer"), std::string::npos);
  const EstimatorConfig stated = load_config(write(
      "b.toml", kFull + std::string("\n[magnetometer]\noffset = [0, 0, 0]\n"
                                    "soft_iron = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n")));
  EXPECT_EQ(canonical_config_text(stated), t);
}

TEST(CodegenConfigStrings, EnumNamesMatchTheSchema) {
  EXPECT_STREQ(to_string(FixedRounding::half_up), "half_up");
  EXPECT_STREQ(to_string(FixedRounding::floor), "floor");
  EXPECT_STREQ(to_string(FixedRounding::half_even), "half_even");
  EXPECT_STREQ(to_string(OverflowPolicy::saturate), "saturate");
  EXPECT_STREQ(to_string(OverflowPolicy::trap), "trap");
}

// ---------------------------------------------------------------------------------------
// FNV-1a 64: the published vectors (Fowler, Noll, Vo; draft-eastlake-fnv test suite).

TEST(CodegenFnv1a64, PublishedVectors) {
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);  // the offset basis
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a_64("b"), 0xaf63df4c8601f1a5ULL);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ULL);
}

TEST(CodegenFnv1a64, HexIsSixteenLowercaseDigits) {
  EXPECT_EQ(hex64(0), "0000000000000000");
  EXPECT_EQ(hex64(0xcbf29ce484222325ULL), "cbf29ce484222325");
  EXPECT_EQ(hex64(0x0123456789abcdefULL), "0123456789abcdef");
  EXPECT_EQ(hex64(~0ULL), "ffffffffffffffff");
}

// Bytes above 0x7f are hashed as unsigned octets (char may be signed on the host).
TEST(CodegenFnv1a64, HighBytesAreUnsigned) {
  // One step by hand: (basis ^ 0xff) * prime mod 2^64.
  const unsigned long long expected = (0xcbf29ce484222325ULL ^ 0xffULL) * 0x100000001b3ULL;
  EXPECT_EQ(fnv1a_64(std::string(1, '\xff')), expected);
}

}  // namespace
