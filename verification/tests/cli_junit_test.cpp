// `mpo verify --junit FILE` end to end (issue 17): the file a CI system reads, parsed with a
// real XML parser (tinyxml2), has one test case per check of summary.json, the same
// failures, and a bad path is refused before any work.
#ifdef MPO_HAVE_GENERATED
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include <tinyxml2.h>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;
using mpo::clitest::CliRun;
using mpo::clitest::contains;
using mpo::clitest::read_text;
using mpo::clitest::run_mpo;
using mpo::clitest::TempDir;

namespace {

TEST(CliJunit, OneTestCasePerCheckOfTheSummary) {
  TempDir dir;
  const CliRun run = run_mpo({"verify", "--config", "mpo_quat_uav_tuned", "--config", "ekf_euler_uav_tuned", "--log",
                              "edge_standstill", "--short", "--short-seconds", "5", "--report", (dir / "report").string(),
                              "--junit", (dir / "verify.xml").string()},
                             dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.out, "JUnit XML: ")) << run.out;
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "report/summary.json"));
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((dir / "verify.xml").c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const tinyxml2::XMLElement* root = doc.FirstChildElement("testsuites");
  ASSERT_NE(root, nullptr);
  EXPECT_EQ(root->IntAttribute("tests"), static_cast<int>(summary["checks"].size()));
  EXPECT_EQ(root->IntAttribute("failures"), summary["check_counts"]["fail"].get<int>());
  int suites = 0, cases = 0;
  for (const auto* s = root->FirstChildElement("testsuite"); s; s = s->NextSiblingElement("testsuite")) {
    ++suites;
    for (const auto* c = s->FirstChildElement("testcase"); c; c = c->NextSiblingElement("testcase")) ++cases;
  }
  EXPECT_EQ(suites, 2);  // two configurations on one log
  EXPECT_EQ(cases, static_cast<int>(summary["checks"].size()));
}

TEST(CliJunit, AJunitFileInAMissingFolderIsRefusedBeforeRunning) {
  TempDir dir;
  const CliRun run = run_mpo({"verify", "--config", "mpo_quat_uav_tuned", "--log", "edge_standstill", "--short",
                              "--short-seconds", "5", "--junit", (dir / "nowhere/verify.xml").string()},
                             dir.path());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_TRUE(contains(run.err, "--junit")) << run.describe();
  EXPECT_FALSE(contains(run.out, "mpo verify:")) << "refused before running: " << run.out;
}

}  // namespace
#endif  // MPO_HAVE_GENERATED
