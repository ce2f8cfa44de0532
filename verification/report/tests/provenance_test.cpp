#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "fixture.hpp"
#include "report/provenance.hpp"

namespace mpo::report {
namespace {

// FIPS 180-2 appendix B.1, and the empty message.
TEST(Sha256, KnownVectorsAndFiles) {
  EXPECT_EQ(verify::sha256_bytes(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(verify::sha256_bytes("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  test::TempDir temp;
  std::ofstream(temp.path() / "abc.txt", std::ios::binary) << "abc";
  EXPECT_EQ(verify::sha256_file((temp.path() / "abc.txt").string()), verify::sha256_bytes("abc"));
  try {
    verify::sha256_file((temp.path() / "missing.h5").string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5"), std::string::npos);
  }
}

TEST(Provenance, GitRevisionVersionsLogsAndDate) {
  const auto run = test::make_fixture();
  const auto thresholds = load_thresholds(default_thresholds_file());
  const Provenance p = collect_provenance(run, MPO_REPORT_SOURCE_DIR, thresholds, nullptr);
  if (std::system("command -v git >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::regex_match(p.git_revision, std::regex("[0-9a-f]{40}"))) << p.git_revision;
    EXPECT_TRUE(p.git_dirty.has_value());
  }
  EXPECT_TRUE(std::regex_match(p.date_utc, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << p.date_utc;
  EXPECT_FALSE(p.host.empty());
  ASSERT_EQ(p.logs.size(), 2u);
  EXPECT_EQ(p.logs[0].sha256, std::string(64, 'a'));
  EXPECT_EQ(p.configuration_hashes.size(), 2u);
  std::map<std::string, std::string> versions(p.versions.begin(), p.versions.end());
  for (const char* name : {"compiler", "Eigen", "HDF5", "FreeType", "libpng", "toml++", "nlohmann json"})
    EXPECT_TRUE(std::regex_match(versions[name], std::regex(R"(.*\d+\.\d+.*)"))) << name << ": " << versions[name];
  EXPECT_EQ(versions["renderer"], "none");
}

TEST(Provenance, OutsideGitTheRevisionIsUnknown) {
  test::TempDir temp;
  const auto thresholds = load_thresholds(default_thresholds_file());
  const Provenance p = collect_provenance(test::make_fixture(), temp.path(), thresholds, nullptr);
  EXPECT_EQ(p.git_revision, "unknown");
  EXPECT_FALSE(p.git_dirty.has_value());
}

}  // namespace
}  // namespace mpo::report
