// mpo verify's JUnit XML (issue 17) read back with a real XML parser (tinyxml2): one test
// case per check, failures and warnings carrying their detail, counts that agree with
// summary.json's, text escaped so that a detail with markup in it survives.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include <tinyxml2.h>

#include "fixture.hpp"
#include "report/junit_xml.hpp"
#include "report/summary_json.hpp"
#include "report/verdicts.hpp"
#include "testing/temp_dir.hpp"

namespace mpo::report {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string property(const XMLElement* owner, const std::string& name) {
  const XMLElement* properties = owner->FirstChildElement("properties");
  if (!properties) return "";
  for (const XMLElement* p = properties->FirstChildElement("property"); p; p = p->NextSiblingElement("property"))
    if (name == p->Attribute("name")) return p->Attribute("value");
  return "";
}

struct Junit : ::testing::Test {
  verify::VerifyRun run = test::make_fixture();
  Thresholds thresholds = load_thresholds(default_thresholds_file());
  void SetUp() override {
    // A detail with markup, quotes and a control character, as a mismatch message may carry.
    run.runs[2].mismatch_message = "phi <0x1234> & \"0x1235\" 'words'\x01 end";
    run.runs[3].reference_sensitivity.seconds = 0.5;
  }
};

TEST_F(Junit, ReadByAnXmlParserItsCountsAgreeWithTheSummary) {
  const std::vector<verify::Check> checks = evaluate_checks(run, thresholds);
  const nlohmann::json summary =
      summary_json(run, checks, thresholds, collect_provenance(run, MPO_REPORT_SOURCE_DIR, thresholds, nullptr));
  const std::string xml = junit_xml(run, checks);
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const XMLElement* root = doc.FirstChildElement("testsuites");
  ASSERT_NE(root, nullptr);

  const int pass = summary["check_counts"]["pass"], warn = summary["check_counts"]["warn"],
            fail = summary["check_counts"]["fail"];
  EXPECT_EQ(root->IntAttribute("tests"), pass + warn + fail);
  EXPECT_EQ(root->IntAttribute("failures"), fail);
  EXPECT_GT(fail, 0);  // the fixture fails: the root's result says so
  std::map<std::string, int> seen;
  int cases = 0, suites = 0, failures = 0;
  for (const XMLElement* s = root->FirstChildElement("testsuite"); s; s = s->NextSiblingElement("testsuite")) {
    ++suites;
    EXPECT_EQ(property(s, "overall_verdict"), summary["verdict"].get<std::string>());
    int in_suite = 0, failed_in_suite = 0;
    for (const XMLElement* c = s->FirstChildElement("testcase"); c; c = c->NextSiblingElement("testcase")) {
      ++cases, ++in_suite;
      const std::string verdict = property(c, "verdict");
      ++seen[verdict];
      const XMLElement* failure = c->FirstChildElement("failure");
      EXPECT_EQ(failure != nullptr, verdict == "fail") << c->Attribute("name");
      if (failure) ++failures, ++failed_in_suite;
      if (verdict == "warn") {
        EXPECT_NE(c->FirstChildElement("system-out"), nullptr) << c->Attribute("name");
      }
    }
    EXPECT_EQ(s->IntAttribute("tests"), in_suite);
    EXPECT_EQ(s->IntAttribute("failures"), failed_in_suite);
  }
  EXPECT_EQ(suites, static_cast<int>(run.runs.size()));  // one per configuration and log
  EXPECT_EQ(cases, static_cast<int>(summary["checks"].size()));
  EXPECT_EQ(failures, fail);
  EXPECT_EQ(seen["pass"], pass);
  EXPECT_EQ(seen["warn"], warn);
  EXPECT_EQ(seen["fail"], fail);
  EXPECT_DOUBLE_EQ(root->DoubleAttribute("time"), 1.5);  // the fixture's wall time
}

TEST_F(Junit, AFailureCarriesTheCheckDetailAndTheRunTime) {
  const std::vector<verify::Check> checks = evaluate_checks(run, thresholds);
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(junit_xml(run, checks).c_str()), tinyxml2::XML_SUCCESS);
  const XMLElement* root = doc.FirstChildElement("testsuites");
  const XMLElement* mismatch = nullptr;
  for (const XMLElement* s = root->FirstChildElement("testsuite"); s; s = s->NextSiblingElement("testsuite"))
    if (std::string(s->Attribute("name")) == "ekf_euler_test / uav") mismatch = s;
  ASSERT_NE(mismatch, nullptr);
  const XMLElement* bit_exact = mismatch->FirstChildElement("testcase");
  ASSERT_STREQ(bit_exact->Attribute("name"), "bit_exact");
  EXPECT_STREQ(bit_exact->Attribute("classname"), "mpo_verify.ekf_euler_test.uav");
  const XMLElement* failure = bit_exact->FirstChildElement("failure");
  ASSERT_NE(failure, nullptr);
  EXPECT_STREQ(failure->GetText(), "phi <0x1234> & \"0x1235\" 'words'? end");  // the control character replaced
  // The fixture's implementations take 0.01 + 0.02 + 0.03 s on every run.
  EXPECT_NEAR(mismatch->DoubleAttribute("time"), 0.06, 5e-4);
  EXPECT_NEAR(bit_exact->DoubleAttribute("time"), 0.06, 5e-4);
}

TEST_F(Junit, ALogNameWithDotsStaysOneNameInTheClassname) {
  for (auto& l : run.logs)
    if (l.name == "uav") l.name = "flight.2026-12-21";
  for (auto& r : run.runs)
    if (r.log == "uav") r.log = "flight.2026-12-21";
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(junit_xml(run, evaluate_checks(run, thresholds)).c_str()), tinyxml2::XML_SUCCESS);
  bool seen = false;
  for (const XMLElement* s = doc.FirstChildElement("testsuites")->FirstChildElement("testsuite"); s;
       s = s->NextSiblingElement("testsuite"))
    if (std::string(s->Attribute("name")) == "ekf_euler_test / flight.2026-12-21") {
      EXPECT_STREQ(s->FirstChildElement("testcase")->Attribute("classname"), "mpo_verify.ekf_euler_test.flight_2026-12-21");
      seen = true;
    }
  EXPECT_TRUE(seen);
}

TEST_F(Junit, WrittenWholeOrNotAtAll) {
  const mpo::testing::TempDir dir("junit");
  const std::filesystem::path file = dir.path() / "verify.xml";
  const std::vector<verify::Check> checks = evaluate_checks(run, thresholds);
  write_junit(file.string(), run, checks);
  EXPECT_EQ(mpo::testing::read_text(file), junit_xml(run, checks));
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
  EXPECT_THROW(write_junit((dir.path() / "no_such_folder" / "verify.xml").string(), run, checks), std::runtime_error);
}

}  // namespace
}  // namespace mpo::report
