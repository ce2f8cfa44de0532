#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "fixture.hpp"
#include "report/verdicts.hpp"

namespace mpo::report {
namespace {

const Limit kQuant{0.005, 0.01};

TEST(Judge, LimitsAreExclusiveAndNaNFails) {
  EXPECT_EQ(judge(0.005, kQuant, false), Verdict::pass);
  EXPECT_EQ(judge(0.0050001, kQuant, false), Verdict::warn);
  EXPECT_EQ(judge(0.01, kQuant, false), Verdict::warn);
  EXPECT_EQ(judge(0.0100001, kQuant, false), Verdict::fail);
  EXPECT_EQ(judge(NAN, kQuant, false), Verdict::fail);
  EXPECT_EQ(judge(0, Limit{0, 0}, false), Verdict::pass);
  EXPECT_EQ(judge(1, Limit{0, 0}, false), Verdict::fail);
}

TEST(Judge, WarnOnlyNeverFails) {
  EXPECT_EQ(judge(1.0, kQuant, true), Verdict::warn);
  EXPECT_EQ(judge(NAN, kQuant, true), Verdict::warn);
  EXPECT_EQ(judge(0.001, kQuant, true), Verdict::pass);
}

TEST(Overall, WorstVerdictWins) {
  EXPECT_EQ(overall_verdict({}), Verdict::pass);
  std::vector<Check> checks(3);
  EXPECT_EQ(overall_verdict(checks), Verdict::pass);
  checks[1].verdict = Verdict::warn;
  EXPECT_EQ(overall_verdict(checks), Verdict::warn);
  checks[2].verdict = Verdict::fail;
  EXPECT_EQ(overall_verdict(checks), Verdict::fail);
}

TEST(EvaluateChecks, FixtureFailsExactlyTheMismatchAndTheFloor) {
  const auto checks = evaluate_checks(test::make_fixture(), load_thresholds(default_thresholds_file()));
  const auto failing = failing_checks(checks);
  ASSERT_EQ(failing.size(), 2u);
  EXPECT_EQ(failing[0].rfind("quantization_max [mpo_quat_test_tuned / 02_undisturbed_slow_rotation_B]: ", 0), 0u);
  EXPECT_EQ(failing[1].rfind("bit_exact [ekf_euler_test / uav]: ekf_euler_test / uav: sample 17", 0), 0u);
  EXPECT_EQ(overall_verdict(checks), Verdict::fail);
}

TEST(EvaluateChecks, FloorsOnlyWarnForPaperPresetsAndOtherLogKinds) {
  auto run = test::make_fixture();
  const Thresholds t = load_thresholds(default_thresholds_file());
  run.runs[3].rotation_max_deg = 0.5;      // paper preset: warn
  run.logs[1].kind = "csv";                // floors do not apply to CSV logs: the 0.02 deg warns
  const auto checks = evaluate_checks(run, t);
  int saturation_warnings = 0;
  for (const auto& c : checks) {
    if (c.name == "quantization_max" && c.log != "uav") {
      EXPECT_EQ(c.verdict, Verdict::warn) << c.configuration;
    }
    if (c.name == "saturations" && c.verdict == Verdict::warn) ++saturation_warnings;
  }
  EXPECT_EQ(saturation_warnings, 1);
  EXPECT_EQ(failing_checks(checks).size(), 1u);  // the mismatch only
}

TEST(EvaluateChecks, FailedExpectationAndUnexpectedOverflowFail) {
  auto run = test::make_fixture();
  run.runs[0].expectations = {{"finite through pitch 90", false, "NaN at 3.2 s"}, {"bounded", true, "12 deg"}};
  run.runs[0].unexpected_overflows = 1;
  const auto failing = failing_checks(evaluate_checks(run, load_thresholds(default_thresholds_file())));
  ASSERT_EQ(failing.size(), 4u);
  EXPECT_EQ(failing[0], "unexpected_overflows [mpo_quat_test_tuned / uav]: 1 unexpected overflows");
  EXPECT_EQ(failing[1], "expectation: finite through pitch 90 [mpo_quat_test_tuned / uav]: NaN at 3.2 s");
}

// A known failure warns naming its reason; a listed check that holds warns too, so that
// the entry is removed once fixed; anything not listed still fails.
TEST(EvaluateChecks, KnownFailuresWarnWithTheirReasonAndStaleOnesAreFlagged) {
  auto run = test::make_fixture();
  Thresholds t = load_thresholds(default_thresholds_file());
  t.known_failures = {{"mpo_quat_test_tuned", {"02_undisturbed_slow_rotation_B"}, {"quantization_max"}, "a reason"},
                      {"mpo_quat_test_tuned", {"uav"}, {"saturations"}, "fixed long ago"}};
  const auto checks = evaluate_checks(run, t);
  int seen = 0;
  for (const auto& c : checks) {
    if (c.configuration != "mpo_quat_test_tuned") continue;
    if (c.name == "quantization_max" && c.log == "02_undisturbed_slow_rotation_B") {
      EXPECT_EQ(c.verdict, Verdict::warn);
      EXPECT_NE(c.detail.find("known failure (a reason)"), std::string::npos) << c.detail;
      ++seen;
    }
    if (c.name == "saturations" && c.log == "uav") {
      EXPECT_EQ(c.verdict, Verdict::warn);
      EXPECT_NE(c.detail.find("but holds: remove it"), std::string::npos) << c.detail;
      ++seen;
    }
  }
  EXPECT_EQ(seen, 2);
  const auto failing = failing_checks(checks);
  ASSERT_EQ(failing.size(), 1u);  // the mismatch, which no entry covers
  EXPECT_EQ(failing[0].rfind("bit_exact [ekf_euler_test / uav]", 0), 0u);
}

TEST(Thresholds, KnownFailuresAreCheckedKeyByKey) {
  const std::string base = "schema = 1\n[floors]\nlog_kinds = [\"scenario\"]\n[bit_exact]\nrequired = true\n[finite]\nrequired = true\n"
                           "[expectations]\nrequired = true\n[quantization_max_deg]\nwarn_above = 0.005\nfail_above = 0.01\n"
                           "[quantization_rms_deg]\nwarn_above = 0.001\nfail_above = 0.002\n[saturations]\nwarn_above = 0\nfail_above = 0\n"
                           "[unexpected_overflows]\nwarn_above = 0\nfail_above = 0\n[accuracy.broad_total_rmse_deg]\nwarn_above = 10\n"
                           "[accuracy.truth_rms_deg]\nwarn_above = 5\n[reference_sensitivity]\nill_conditioned_share = 0.5\n"
                           "[euler_envelope]\npitch_limit_deg = 80\n";
  EXPECT_TRUE(parse_thresholds(base, "t.toml").known_failures.empty());
  const std::string entry = "[[known_failures]]\nconfiguration = \"c\"\nlogs = [\"l\"]\nchecks = [\"saturations\"]\nreason = \"r\"\n";
  EXPECT_EQ(parse_thresholds(base + entry, "t.toml").known_failures.size(), 1u);
  for (const auto& [bad, key] : std::vector<std::pair<std::string, std::string>>{
           {"[[known_failures]]\nconfiguration = \"c\"\nlogs = [\"l\"]\nchecks = [\"speed\"]\nreason = \"r\"\n", "checks"},
           {"[[known_failures]]\nconfiguration = \"c\"\nlogs = []\nchecks = [\"saturations\"]\nreason = \"r\"\n", "logs"},
           {"[[known_failures]]\nconfiguration = \"c\"\nlogs = [\"l\"]\nchecks = [\"saturations\"]\n", "reason"}}) {
    try {
      parse_thresholds(base + bad, "t.toml");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const ThresholdsError& e) {
      EXPECT_NE(std::string(e.what()).find("known_failures[0]." + key), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("t.toml:", 0), 0u) << e.what();
    }
  }
}

// Issue 17: the floors judge the rotation. Roll and heading 0.0232 deg apart, equal and
// opposite, near pitch 90 deg with the rotation within 7.7e-5 deg (the case a user met on a
// BROAD trial) passes; the per-angle numbers are named in the detail as information.
TEST(EvaluateChecks, QuantizationFloorsJudgeTheRotationNotTheAngles) {
  auto run = test::make_fixture();
  verify::RunResult& r = run.runs[0];  // mpo_quat_test_tuned on uav: floors apply
  r.angle[0] = {0.0232, 0.0011};
  r.angle[2] = {0.0232, 0.0011};
  r.rotation_max_deg = 7.7e-5;
  r.rotation_rms_deg = 2e-5;
  const auto checks = evaluate_checks(run, load_thresholds(default_thresholds_file()));
  int seen = 0;
  for (const auto& c : checks) {
    if (c.configuration != r.configuration || c.log != r.log || c.name.rfind("quantization_", 0) != 0) continue;
    EXPECT_EQ(c.verdict, Verdict::pass) << c.name << ": " << c.detail;
    const bool max = c.name == "quantization_max";
    EXPECT_NE(c.detail.find(max ? "roll 0.0232" : "roll 0.0011"), std::string::npos) << c.detail;
    EXPECT_DOUBLE_EQ(c.value, max ? 7.7e-5 : 2e-5);
    ++seen;
  }
  EXPECT_EQ(seen, 2);
}

const Check& check_named(const std::vector<Check>& checks, const std::string& name, const verify::RunResult& r) {
  for (const auto& c : checks)
    if (c.name == name && c.configuration == r.configuration && c.log == r.log) return c;
  throw std::runtime_error("no check " + name);
}

// Issue 17: a run whose reference moves more than half a floor under +-1 LSB of its own
// state is ill-conditioned: its quantization floors warn naming both numbers; just below
// that share they fail as before. Bit-exactness stays required.
TEST(EvaluateChecks, IllConditionedRunsWarnNamingBothNumbers) {
  const Thresholds t = load_thresholds(default_thresholds_file());
  auto run = test::make_fixture();
  verify::RunResult& r = run.runs[1];  // mpo_quat_test_tuned on BROAD: 0.02 deg, above the floor
  r.reference_sensitivity.rotation_max_deg = 0.0051;
  r.reference_sensitivity.rotation_rms_deg = 0.0004;
  r.bit_exact = false;
  auto checks = evaluate_checks(run, t);
  const Check& q = check_named(checks, "quantization_max", r);
  EXPECT_EQ(q.verdict, Verdict::warn);
  EXPECT_NE(q.detail.find("rotation 0.02 deg"), std::string::npos) << q.detail;
  EXPECT_NE(q.detail.find("ill-conditioned: the double reference itself moves 0.0051 deg max"), std::string::npos) << q.detail;
  EXPECT_EQ(check_named(checks, "bit_exact", r).verdict, Verdict::fail);

  r.reference_sensitivity.rotation_max_deg = 0.0049;  // below half the floor: the floor fails
  checks = evaluate_checks(run, t);
  EXPECT_EQ(check_named(checks, "quantization_max", r).verdict, Verdict::fail);
  EXPECT_TRUE(floor_conditions(run, r, t).ill_conditioned.empty());

  r.reference_sensitivity.rotation_rms_deg = 0.0011;  // the RMS above half its floor is enough
  checks = evaluate_checks(run, t);
  EXPECT_EQ(check_named(checks, "quantization_max", r).verdict, Verdict::warn);
  EXPECT_FALSE(floor_conditions(run, r, t).ill_conditioned.empty());
}

// Issue 17: an Euler-form run whose reference pitch leaves +-80 deg is outside the envelope
// of the paper's vehicle forms: its floors (quantization, saturations) warn with that
// reason; at 79 deg they fail. A quaternion run is judged whatever its pitch, and an
// unexpected overflow fails everywhere.
TEST(EvaluateChecks, EulerRunsOutsideTheEnvelopeWarn) {
  const Thresholds t = load_thresholds(default_thresholds_file());
  auto run = test::make_fixture();
  run.configurations[1].floors_apply = true;  // ekf_euler_test as if tuned
  verify::RunResult& euler = run.runs[3];     // on the BROAD trial, 3 saturations
  euler.rotation_max_deg = 0.1;
  euler.unexpected_overflows = 1;
  euler.reference_pitch_max_abs_deg = 84.9;
  run.runs[1].reference_pitch_max_abs_deg = 89.0;  // the quaternion run's 0.02 deg still fails
  auto checks = evaluate_checks(run, t);
  for (const char* name : {"quantization_max", "saturations"}) {
    const Check& c = check_named(checks, name, euler);
    EXPECT_EQ(c.verdict, Verdict::warn) << name;
    EXPECT_NE(c.detail.find("outside the Euler envelope: the reference's pitch reaches 84.9 deg, beyond +-80 deg"),
              std::string::npos)
        << c.detail;
  }
  EXPECT_EQ(check_named(checks, "unexpected_overflows", euler).verdict, Verdict::fail);
  EXPECT_EQ(check_named(checks, "quantization_max", run.runs[1]).verdict, Verdict::fail);

  euler.reference_pitch_max_abs_deg = 79.0;
  checks = evaluate_checks(run, t);
  EXPECT_EQ(check_named(checks, "quantization_max", euler).verdict, Verdict::fail);
  EXPECT_EQ(check_named(checks, "saturations", euler).verdict, Verdict::fail);
}

// The paper's presets barely correct: their bounds on the error against truth warn, while
// finiteness stays required; a tuned configuration fails either.
TEST(EvaluateChecks, AccuracyExpectationsAreRequiredOfTunedConfigurationsOnly) {
  auto run = test::make_fixture();
  const Thresholds t = load_thresholds(default_thresholds_file());
  const std::vector<verify::Expectation> failed = {{"finite", false, "NaN", false}, {"error below 2 deg", false, "9 deg", true}};
  for (auto& r : run.runs) r.expectations = failed;
  const auto checks = evaluate_checks(run, t);
  for (const auto& c : checks) {
    if (c.name.rfind("expectation: ", 0) != 0) continue;
    const bool tuned = c.configuration == "mpo_quat_test_tuned";
    const Verdict want = c.name == "expectation: finite" || tuned ? Verdict::fail : Verdict::warn;
    EXPECT_EQ(c.verdict, want) << c.name << " on " << c.configuration;
  }
}

}  // namespace
}  // namespace mpo::report
