#include <gtest/gtest.h>

#include <cmath>

#include "report/thresholds.hpp"

namespace mpo::report {
namespace {

const char* const kValid = R"(schema = 1
[floors]
log_kinds = ["scenario", "broad"]
[bit_exact]
required = true
[finite]
required = true
[expectations]
required = true
[quantization_max_deg]
warn_above = 0.005
fail_above = 0.01
[quantization_rms_deg]
warn_above = 0.001
fail_above = 0.002
[saturations]
warn_above = 0
fail_above = 0
[unexpected_overflows]
warn_above = 0
fail_above = 0
[accuracy.broad_total_rmse_deg]
warn_above = 10.0
[accuracy.truth_rms_deg]
warn_above = 5.0
[reference_sensitivity]
ill_conditioned_share = 0.5
[euler_envelope]
pitch_limit_deg = 80.0
)";

std::string error_of(const std::string& text) {
  try {
    parse_thresholds(text, "bad.toml");
  } catch (const ThresholdsError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Thresholds, CommittedFileLoadsWithTheIssueFloors) {
  const Thresholds t = load_thresholds(default_thresholds_file());
  EXPECT_DOUBLE_EQ(t.quantization_max_deg.fail_above, 0.01);
  EXPECT_DOUBLE_EQ(t.quantization_rms_deg.fail_above, 0.002);
  EXPECT_DOUBLE_EQ(t.saturations.fail_above, 0);
  EXPECT_TRUE(t.bit_exact_required);
  EXPECT_EQ(t.broad_total_rmse_deg.fail_above, INFINITY);  // accuracy warns only
  EXPECT_EQ(t.floor_log_kinds, (std::vector<std::string>{"scenario", "broad"}));
  // Issue 17: ill-conditioned above half a floor, the Euler envelope at +-80 deg pitch.
  EXPECT_DOUBLE_EQ(t.ill_conditioned_share, 0.5);
  EXPECT_DOUBLE_EQ(t.euler_pitch_limit_deg, 80.0);
}

TEST(Thresholds, SensitivityShareAndEnvelopeAreBoundedAndRequired) {
  EXPECT_EQ(error_of(replaced(kValid, "ill_conditioned_share = 0.5", "ill_conditioned_share = -0.5")),
            "bad.toml:27: key 'reference_sensitivity.ill_conditioned_share': must be >= 0");
  EXPECT_EQ(error_of(replaced(kValid, "pitch_limit_deg = 80.0", "pitch_limit_deg = 95.0")),
            "bad.toml:29: key 'euler_envelope.pitch_limit_deg': must be at most 90");
  EXPECT_NE(error_of(replaced(kValid, "[euler_envelope]\npitch_limit_deg = 80.0\n", "")).find("key 'euler_envelope': missing table"),
            std::string::npos);
}

TEST(Thresholds, ValidTextParses) { EXPECT_EQ(error_of(kValid), "(no error)"); }

TEST(Thresholds, MisspelledKeyNamesFileLineAndKey) {
  const std::string bad = replaced(kValid, "fail_above = 0.01", "fail_abov = 0.01");
  EXPECT_EQ(error_of(bad), "bad.toml:12: key 'quantization_max_deg.fail_abov': unknown key");
}

TEST(Thresholds, WrongTypeNegativeAndInvertedLimitsAreRejected) {
  EXPECT_EQ(error_of(replaced(kValid, "warn_above = 0.001", "warn_above = \"low\"")),
            "bad.toml:14: key 'quantization_rms_deg.warn_above': must be a number");
  EXPECT_EQ(error_of(replaced(kValid, "warn_above = 0.001", "warn_above = -1")),
            "bad.toml:14: key 'quantization_rms_deg.warn_above': must be >= 0");
  EXPECT_EQ(error_of(replaced(kValid, "warn_above = 0.001", "warn_above = 0.003")),
            "bad.toml:14: key 'quantization_rms_deg.warn_above': must not exceed fail_above");
}

TEST(Thresholds, AccuracyIsWarnOnlyAndTablesAreRequired) {
  EXPECT_EQ(error_of(replaced(kValid, "warn_above = 5.0", "warn_above = 5.0\nfail_above = 9.0")),
            "bad.toml:26: key 'accuracy.truth_rms_deg.fail_above': unknown key");
  EXPECT_NE(error_of(replaced(kValid, "[finite]\nrequired = true\n", "")).find("key 'finite': missing table"),
            std::string::npos);
}

TEST(Thresholds, SyntaxErrorAndMissingFileNameTheFile) {
  EXPECT_EQ(error_of("schema = = 1\n").rfind("bad.toml:1: TOML syntax error", 0), 0u);
  try {
    load_thresholds("/nonexistent/thresholds.toml");
    FAIL() << "no error";
  } catch (const ThresholdsError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/thresholds.toml:0: cannot read the thresholds file");
  }
}

}  // namespace
}  // namespace mpo::report
