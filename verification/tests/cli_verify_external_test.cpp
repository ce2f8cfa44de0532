// End-to-end tests of `mpo verify --config my.toml` on configurations that are not compiled
// into mpo (issue 17): one of the user's own is generated, compiled, cached and verified
// bit-exact like a compiled-in one, and reused on the second run; a missing compiler, a
// configuration the generator refuses and two configurations of one name are refused with
// messages that say what, before any report is written. Every test has its own
// temporary folder and cache folder.
#ifdef MPO_HAVE_GENERATED
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_test_support.hpp"
#include "testing/scoped_environment.hpp"

namespace fs = std::filesystem;
using mpo::clitest::CliRun;
using mpo::clitest::contains;
using mpo::clitest::list_names;
using mpo::clitest::read_text;
using mpo::clitest::run_mpo;
using mpo::clitest::TempDir;
using mpo::clitest::write_text;
using mpo::testing::ScopedEnvironment;

namespace {

constexpr double kCompileTimeout = 900.0;  // a first run compiles the step (about a minute at -O3)

// codegen/configs/mpo_quat_uav_tuned.toml with `from` replaced by `to`.
std::string committed_with(const std::string& from, const std::string& to) {
  std::string toml = read_text(fs::path(MPO_SOURCE_DIR) / "codegen/configs/mpo_quat_uav_tuned.toml");
  const std::size_t at = toml.find(from);
  EXPECT_NE(at, std::string::npos) << "the committed configuration changed; update this test: " << from;
  return at == std::string::npos ? toml : toml.replace(at, from.size(), to);
}

// The user's own: another name and another weight, so neither matches what is compiled in.
std::string retuned_copy(const std::string& name) {
  return committed_with("name = \"mpo_quat_uav_tuned\"", "name = \"" + name + "\"") + "\n[mpo]\nQ = [1.2e-2, 1.2e-2, 1.2e-2]\n";
}

std::vector<std::string> verify_args(const fs::path& toml, const fs::path& cache, std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"verify",  "--config",        toml.string(), "--log",       "ground",
                                   "--short", "--short-seconds", "5",           "--cache-dir", cache.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::vector<fs::path> objects_in(const fs::path& cache) {
  std::vector<fs::path> objects;
  for (const std::string& name : list_names(cache)) objects.push_back(cache / name);
  return objects;
}

TEST(CliVerifyExternal, AConfigurationOfItsOwnIsVerifiedBitExactAndReusedFromTheCache) {
  TempDir dir;
  write_text(dir / "my_quat.toml", retuned_copy("my_quat"));
  const CliRun first = run_mpo(verify_args(dir / "my_quat.toml", dir / "cache", {"--report", (dir / "report").string()}),
                               dir.path(), kCompileTimeout);
  ASSERT_EQ(first.exit_code, 0) << first.describe();
  EXPECT_TRUE(contains(first.err, "my_quat (" + (dir / "my_quat.toml").string() + "): compiled the generated code in "))
      << first.describe();
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "report/summary.json"));
  ASSERT_EQ(summary["runs"].size(), 1u);
  EXPECT_EQ(summary["runs"][0]["configuration"], "my_quat");
  EXPECT_EQ(summary["runs"][0]["bit_exact"], true);
  EXPECT_EQ(summary["configurations"][0]["source_file"], (dir / "my_quat.toml").string());
  EXPECT_GT(summary["configurations"][0]["host_state_bytes"].get<int>(), 0);
  const std::vector<fs::path> objects = objects_in(dir / "cache");
  ASSERT_EQ(objects.size(), 1u) << "one object and nothing partial";
  EXPECT_EQ(objects[0].extension(), ".so");
  const fs::file_time_type compiled_at = fs::last_write_time(objects[0]);

  const CliRun second = run_mpo(verify_args(dir / "my_quat.toml", dir / "cache"), dir.path(), kCompileTimeout);
  ASSERT_EQ(second.exit_code, 0) << second.describe();
  EXPECT_TRUE(contains(second.err, "reused the compiled code in " + objects[0].string())) << second.describe();
  EXPECT_TRUE(contains(second.out, "1/1 runs")) << second.out;
  EXPECT_EQ(objects_in(dir / "cache"), objects);
  EXPECT_EQ(fs::last_write_time(objects[0]), compiled_at);
}

TEST(CliVerifyExternal, NoCompilerIsRefusedNamingWhatWasTried) {
  TempDir dir;
  write_text(dir / "my_quat.toml", retuned_copy("my_quat"));
  const ScopedEnvironment no_compiler("MPO_CXX", "/nonexistent/c++");
  const CliRun run = run_mpo(verify_args(dir / "my_quat.toml", dir / "cache", {"--report", (dir / "report").string()}),
                             dir.path());
  EXPECT_NE(run.exit_code, 0) << run.describe();
  EXPECT_FALSE(run.signaled) << run.describe();
  EXPECT_TRUE(contains(run.err, (dir / "my_quat.toml").string() + ": configuration 'my_quat'")) << run.describe();
  EXPECT_TRUE(contains(run.err, "no C++ compiler")) << run.describe();
  EXPECT_TRUE(contains(run.err, "/nonexistent/c++ (MPO_CXX)")) << run.describe();
  EXPECT_TRUE(contains(run.err, "$CXX")) << run.describe();
  EXPECT_FALSE(fs::exists(dir / "report"));
  EXPECT_TRUE(objects_in(dir / "cache").empty());
}

TEST(CliVerifyExternal, AConfigurationTheGeneratorRefusesIsRefusedNamingItsFile) {
  TempDir dir;
  write_text(dir / "my_bad.toml", committed_with("headroom_bits = 1 ", "headroom_bits = 99 "));
  const CliRun run = run_mpo(verify_args(dir / "my_bad.toml", dir / "cache", {"--report", (dir / "report").string()}), dir.path());
  EXPECT_NE(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.err, (dir / "my_bad.toml").string())) << run.describe();
  EXPECT_TRUE(contains(run.err, "headroom_bits")) << run.describe();
  EXPECT_FALSE(fs::exists(dir / "report"));
}

// The compiled-in mpo_quat_uav_tuned and a retuned copy that kept its name: the report
// could not tell them apart.
TEST(CliVerifyExternal, TwoConfigurationsOfOneNameAreRefused) {
  TempDir dir;
  write_text(dir / "retuned.toml", retuned_copy("mpo_quat_uav_tuned"));
  const CliRun run = run_mpo({"verify", "--config", "mpo_quat_uav_tuned", "--config", (dir / "retuned.toml").string(), "--log",
                              "ground", "--cache-dir", (dir / "cache").string()},
                             dir.path());
  EXPECT_NE(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.err, (dir / "retuned.toml").string())) << run.describe();
  EXPECT_TRUE(contains(run.err, "configuration 'mpo_quat_uav_tuned'")) << run.describe();
  EXPECT_TRUE(contains(run.err, "a name of its own")) << run.describe();
}

}  // namespace
#endif  // MPO_HAVE_GENERATED
