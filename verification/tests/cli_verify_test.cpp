// End-to-end tests of `mpo verify` (issue 4): a passing run exits 0 and writes its report;
// a failing check makes it exit non-zero naming the check; bad thresholds, logs,
// configurations and report folders are refused with the name of what is wrong, before
// anything is written and without touching an older report. Logs are shortened to keep
// each test to a few seconds.
#ifdef MPO_HAVE_GENERATED
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;
using mpo::clitest::CliRun;
using mpo::clitest::contains;
using mpo::clitest::read_text;
using mpo::clitest::run_mpo;
using mpo::clitest::TempDir;
using mpo::clitest::write_text;

namespace {


const std::vector<std::string> kShortRun = {"verify", "--config", "mpo_quat_uav_tuned", "--log", "edge_standstill",
                                            "--short", "--short-seconds", "5"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::string committed_thresholds() { return read_text(fs::path(MPO_SOURCE_DIR) / "verification/report/thresholds.toml"); }

TEST(CliVerify, APassingRunExitsZeroAndWritesTheReport) {
  TempDir dir;
  const CliRun run = run_mpo(with(kShortRun, {"--report", (dir / "report").string()}), dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.out, "bit-exact (generated code = bit-true model, every word of every sample): 1/1 runs")) << run.out;
  EXPECT_TRUE(contains(run.out, "report: ")) << run.out;
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "report/summary.json"));
  ASSERT_EQ(summary["runs"].size(), 1u);
  EXPECT_EQ(summary["runs"][0]["configuration"], "mpo_quat_uav_tuned");
  EXPECT_EQ(summary["runs"][0]["bit_exact"], true);
  EXPECT_TRUE(fs::exists(dir / "report/index.html"));
  EXPECT_TRUE(run.err.empty()) << "progress must stay off when stderr is not a terminal: " << run.err;
}

// The same run against thresholds that no fixed-point code can meet: the quantization
// check fails, the exit code says so and the message names the check, run and log.
TEST(CliVerify, AFailingCheckExitsNonZeroNamingIt) {
  TempDir dir;
  std::string strict = committed_thresholds();
  const std::string from = "[quantization_max_deg]\nwarn_above = 0.005\nfail_above = 0.01";
  ASSERT_TRUE(contains(strict, from)) << "the committed thresholds changed; update this test";
  strict.replace(strict.find(from), from.size(), "[quantization_max_deg]\nwarn_above = 0\nfail_above = 1e-9");
  // Half of a 1e-9 deg floor would call every run ill-conditioned (issue 17): not here.
  const std::string share = "ill_conditioned_share = 0.5";
  ASSERT_TRUE(contains(strict, share)) << "the committed thresholds changed; update this test";
  strict.replace(strict.find(share), share.size(), "ill_conditioned_share = 1e9");
  write_text(dir / "strict.toml", strict);
  // edge scenarios carry no floors (warn only): use the field test, where they apply.
  const CliRun run = run_mpo({"verify", "--config", "mpo_quat_uav_tuned", "--log", "ground", "--short", "--short-seconds", "5",
                              "--thresholds", (dir / "strict.toml").string()},
                             dir.path());
  EXPECT_NE(run.exit_code, 0) << run.describe();
  EXPECT_FALSE(run.signaled) << run.describe();
  EXPECT_TRUE(contains(run.err, "quantization_max [mpo_quat_uav_tuned / ground]")) << run.describe();
  EXPECT_TRUE(contains(run.out, "FAIL quantization_max")) << run.out;
}

TEST(CliVerify, BadThresholdsAreRefusedBeforeAnyWorkNamingFileLineAndKey) {
  TempDir dir;
  std::string bad = committed_thresholds();
  const std::string from = "fail_above = 0.002";
  ASSERT_TRUE(contains(bad, from));
  bad.replace(bad.find(from), from.size(), "fail_above = \"tight\"");
  write_text(dir / "bad.toml", bad);
  const CliRun run = run_mpo(with(kShortRun, {"--thresholds", (dir / "bad.toml").string(), "--report", (dir / "r").string()}),
                             dir.path());
  EXPECT_NE(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.err, "bad.toml:")) << run.describe();
  EXPECT_TRUE(contains(run.err, "quantization_rms_deg.fail_above")) << run.describe();
  EXPECT_FALSE(contains(run.out, "mpo verify:")) << "refused before running: " << run.out;
  EXPECT_FALSE(fs::exists(dir / "r"));
}

TEST(CliVerify, UnknownLogsAndConfigurationsAreRefusedByName) {
  TempDir dir;
  const CliRun log = run_mpo({"verify", "--config", "mpo_quat_uav_tuned", "--log", "nowhere.csv"}, dir.path());
  EXPECT_NE(log.exit_code, 0);
  EXPECT_TRUE(contains(log.err, "nowhere.csv")) << log.describe();
  const CliRun config = run_mpo({"verify", "--config", "mpo_quat_mars", "--log", "ground"}, dir.path());
  EXPECT_NE(config.exit_code, 0);
  EXPECT_TRUE(contains(config.err, "mpo_quat_mars")) << config.describe();
  // A TOML of its own is verified too: cli_verify_external_test.cpp.
}

TEST(CliVerify, AReportThatCannotBeWrittenFailsAndKeepsWhatWasThere) {
  TempDir dir;
  write_text(dir / "blocker", "not a folder\n");
  const CliRun run = run_mpo(with(kShortRun, {"--report", (dir / "blocker/report").string()}), dir.path());
  EXPECT_NE(run.exit_code, 0) << run.describe();
  EXPECT_FALSE(run.signaled) << run.describe();
  EXPECT_TRUE(contains(run.err, "blocker")) << run.describe();
  EXPECT_EQ(read_text(dir / "blocker"), "not a folder\n");
}

}  // namespace
#endif  // MPO_HAVE_GENERATED
