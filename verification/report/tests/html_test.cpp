#include <gtest/gtest.h>

#include "fixture.hpp"
#include "report/html.hpp"
#include "report/html_report.hpp"
#include "report/verdicts.hpp"

namespace mpo::report {
namespace {

TEST(Html, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(escape_html("<a href=\"x\">Tom & 'Jerry'</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; &#39;Jerry&#39;&lt;/a&gt;");
  EXPECT_EQ(html_table({"<h>"}, {{Cell("<td>", "fail")}}),
            "<table><thead><tr><th>&lt;h&gt;</th></tr></thead><tbody>\n<tr><td class=\"fail\">&lt;td&gt;</td></tr>\n</tbody></table>\n");
}

TEST(Html, NumbersShowNaNAsNotAvailable) {
  EXPECT_EQ(fmt(0.0123456, 3), "0.0123");
  EXPECT_EQ(fmt(NAN), "n/a");
  EXPECT_EQ(fmt(INFINITY), "inf");
}

struct Page : ::testing::Test {
  verify::VerifyRun run = test::make_fixture();
  Thresholds thresholds = load_thresholds(default_thresholds_file());
  std::string page() {
    const auto checks = evaluate_checks(run, thresholds);
    return html_report(run, checks, thresholds, collect_provenance(run, MPO_REPORT_SOURCE_DIR, thresholds, nullptr), {});
  }
};

TEST_F(Page, UserTextIsEscapedAndNoScriptAppears) {
  run.runs[2].mismatch_message = "<script>alert(1)</script>";
  const std::string html = page();
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("fixed-wing UAV &lt;simulated&gt; &amp; &quot;windy&quot;"), std::string::npos);
}

TEST_F(Page, VerdictTableComesFirstAndNamesTheFailingChecks) {
  const std::string html = page();
  const auto verdicts = html.find("Overall verdict: fail");
  ASSERT_NE(verdicts, std::string::npos);
  EXPECT_LT(verdicts, html.find("id=\"bit-exact\""));
  EXPECT_NE(html.find("bit_exact [ekf_euler_test / uav]"), std::string::npos);
  EXPECT_NE(html.find("quantization_max [mpo_quat_test_tuned / 02_undisturbed_slow_rotation_B]"), std::string::npos);
  EXPECT_NE(html.find("mean (1 trials)"), std::string::npos);  // BROAD means by group
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing external
}

TEST_F(Page, APassingRunSaysPass) {
  run.runs[2].bit_exact = true;
  run.runs[1].angle[2].max_abs_deg = run.runs[1].rotation_max_deg = 0.004;  // the floors judge the rotation
  run.runs[3].saturations = 0;
  EXPECT_NE(page().find("Overall verdict: pass"), std::string::npos);
}

}  // namespace
}  // namespace mpo::report
