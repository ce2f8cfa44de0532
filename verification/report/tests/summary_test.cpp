#include <gtest/gtest.h>

#include <cmath>

#include "fixture.hpp"
#include "report/summary_json.hpp"
#include "report/verdicts.hpp"

namespace mpo::report {
namespace {

struct Summary : ::testing::Test {
  verify::VerifyRun run = test::make_fixture();
  Thresholds thresholds = load_thresholds(default_thresholds_file());
  nlohmann::json parsed() {
    const auto checks = evaluate_checks(run, thresholds);
    const auto text = summary_json(run, checks, thresholds, collect_provenance(run, MPO_REPORT_SOURCE_DIR, thresholds, nullptr)).dump(2);
    return nlohmann::json::parse(text);  // what a reader of the file gets
  }
};

TEST_F(Summary, HasBitExactPerConfigurationAndLogAndAVerdictPerCheck) {
  const auto j = parsed();
  EXPECT_EQ(j["schema_version"], kSummarySchemaVersion);
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["bit_exact"]["ekf_euler_test"]["uav"], false);
  EXPECT_EQ(j["bit_exact"]["mpo_quat_test_tuned"]["uav"], true);
  EXPECT_EQ(j["bit_exact"].size(), 2u);
  for (const auto& [configuration, logs] : j["bit_exact"].items()) EXPECT_EQ(logs.size(), 2u) << configuration;
  ASSERT_FALSE(j["checks"].empty());
  for (const auto& c : j["checks"]) EXPECT_TRUE(c["verdict"] == "pass" || c["verdict"] == "warn" || c["verdict"] == "fail");
  EXPECT_EQ(j["check_counts"]["fail"], 2);
  EXPECT_EQ(j["failing_checks"].size(), 2u);
}

TEST_F(Summary, CarriesTheRunNumbers) {
  const auto j = parsed();
  const auto& r = j["runs"][2];
  EXPECT_EQ(r["first_mismatch_sample"], 17);
  EXPECT_EQ(r["mismatch_signal"], "state phi");
  EXPECT_DOUBLE_EQ(j["runs"][1]["quantization"]["heading"]["max_abs_deg"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(r["paper_fixed"]["roll"]["sd_deg"].get<double>(), 0.4);
  EXPECT_TRUE(r["broad_fixed"].is_null());
  EXPECT_DOUBLE_EQ(j["runs"][3]["broad_fixed"]["total_rmse_deg"].get<double>(), 2.5);
  EXPECT_EQ(j["runs"][0]["signals"].size(), 6u);
  EXPECT_DOUBLE_EQ(j["runs"][0]["implementations"]["generated"]["samples_per_second"].get<double>(), 2000 / 0.03);
  EXPECT_EQ(j["configurations"][0]["operations"]["mul"], 139);
  EXPECT_EQ(j["provenance"]["configuration_hashes"]["ekf_euler_test"], "0123456789abcdef");
  EXPECT_EQ(j["provenance"]["thresholds_sha256"].get<std::string>().size(), 64u);
}

// Issue 17: the reference's own sensitivity per run, and why a run's floors only warn.
TEST_F(Summary, CarriesTheReferenceSensitivityAndTheFloorConditions) {
  run.runs[1].reference_sensitivity = {0.006, 0.0004, 0.25};
  run.runs[1].reference_pitch_max_abs_deg = 12.5;
  run.configurations[1].floors_apply = true;
  run.runs[3].reference_pitch_max_abs_deg = 85.0;  // Euler form, beyond +-80 deg
  const auto j = parsed();
  const auto& ill = j["runs"][1];
  EXPECT_DOUBLE_EQ(ill["reference_sensitivity"]["rotation_max_deg"].get<double>(), 0.006);
  EXPECT_DOUBLE_EQ(ill["reference_sensitivity"]["rotation_rms_deg"].get<double>(), 0.0004);
  EXPECT_DOUBLE_EQ(ill["reference_pitch_max_abs_deg"].get<double>(), 12.5);
  EXPECT_EQ(ill["ill_conditioned"], true);
  EXPECT_EQ(ill["outside_euler_envelope"], false);
  ASSERT_EQ(ill["floors_warn_only_because"].size(), 1u);
  EXPECT_EQ(ill["floors_warn_only_because"][0].get<std::string>().rfind("ill-conditioned: ", 0), 0u);
  EXPECT_EQ(j["runs"][3]["outside_euler_envelope"], true);
  EXPECT_EQ(j["runs"][0]["ill_conditioned"], false);
  EXPECT_EQ(j["runs"][0]["floors_warn_only_because"].size(), 0u);
  // The ill-conditioned run's 0.02 deg warns: only the mismatch fails now.
  EXPECT_EQ(j["check_counts"]["fail"], 1);
}

TEST_F(Summary, NaNAndInfinityBecomeNull) {
  run.runs[0].spectral_radius_max = NAN;
  run.runs[0].signals[0].headroom_bits = INFINITY;
  const auto j = parsed();
  EXPECT_TRUE(j["runs"][0]["spectral_radius"]["max"].is_null());
  EXPECT_TRUE(j["runs"][0]["signals"][0]["headroom_bits"].is_null());
  EXPECT_TRUE(j["checks"][0]["value"].is_null());  // bit_exact is boolean: no value
  EXPECT_DOUBLE_EQ(j["runs"][0]["spectral_radius"]["min"].get<double>(), 0.90);
}

}  // namespace
}  // namespace mpo::report
