#include <gtest/gtest.h>

#include <cmath>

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
  run.runs[3].angle[0].max_abs_deg = 0.5;  // paper preset: warn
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

}  // namespace
}  // namespace mpo::report
