#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "fixture.hpp"
#include "report/verdicts.hpp"
#include "report/write_report.hpp"
#include "report_writer.hpp"

namespace mpo::report {
namespace {

namespace fs = std::filesystem;

struct WriteReport : ::testing::Test {
  test::TempDir temp;
  fs::path dir = temp.path() / "report";
  std::unique_ptr<plot::Renderer> renderer;
  void SetUp() override {
    std::string why;
    renderer = test::try_renderer(why);
    if (!renderer && std::getenv("CI") != nullptr && std::string(std::getenv("CI")) == "true") FAIL() << why;
    if (!renderer) GTEST_SKIP() << "no off-screen renderer here: " << why;
  }
};

TEST_F(WriteReport, WritesIndexSummaryAndEveryReferencedFigure) {
  test::write_fixture_report(dir, *renderer);
  const std::string html = test::read_text(dir / "index.html");
  EXPECT_FALSE(nlohmann::json::parse(test::read_text(dir / "summary.json")).empty());
  const std::regex img("<img src=\"([^\"]+)\"");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it, ++images)
    EXPECT_GT(fs::file_size(dir / (*it)[1].str()), 1000u) << (*it)[1];
  EXPECT_EQ(images, 16);  // 2 log overviews, 4 runs x (attitude, error, fixed - double), 2 headroom charts
  EXPECT_TRUE(test::leftovers(dir).empty());
  // For looking at the fixture's report by eye: MPO_REPORT_TEST_KEEP=/some/new/folder.
  if (const char* keep = std::getenv("MPO_REPORT_TEST_KEEP")) fs::copy(dir, keep, fs::copy_options::recursive);
}

TEST_F(WriteReport, ReplacesAnOldReport) {
  fs::create_directories(dir / "figures");
  std::ofstream(dir / "index.html") << "old";
  std::ofstream(dir / "figures" / "stale.png") << "old";
  test::write_fixture_report(dir, *renderer);
  EXPECT_NE(test::read_text(dir / "index.html"), "old");
  EXPECT_FALSE(fs::exists(dir / "figures" / "stale.png"));
  EXPECT_TRUE(test::leftovers(dir).empty());
}

TEST_F(WriteReport, AFailedWriteLeavesTheOldReportIntact) {
  test::write_fixture_report(dir, *renderer);
  const std::string before = test::read_text(dir / "index.html");
  test::FailingRenderer failing;
  try {
    test::write_fixture_report(dir, failing);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("renderer failed on purpose"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(dir.string() + ": report not written", 0), 0u) << e.what();
  }
  EXPECT_EQ(test::read_text(dir / "index.html"), before);
  EXPECT_TRUE(test::leftovers(dir).empty());
}

TEST_F(WriteReport, CreatesMissingParentFolders) {
  const fs::path nested = temp.path() / "reports" / "today";
  test::write_fixture_report(nested, *renderer);
  EXPECT_TRUE(fs::is_regular_file(nested / "index.html"));
}

TEST_F(WriteReport, AnUnwritableLocationThrowsNamingIt) {
  std::ofstream(temp.path() / "a_file") << "x";
  const fs::path inside_file = temp.path() / "a_file" / "report";
  try {
    test::write_fixture_report(inside_file, *renderer);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(inside_file.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_text(temp.path() / "a_file"), "x");
}

TEST_F(WriteReport, AReadOnlyParentThrowsAndKeepsTheOldReport) {
  if (geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders; covered by the failing renderer";
  test::write_fixture_report(dir, *renderer);
  const std::string before = test::read_text(dir / "index.html");
  fs::permissions(temp.path(), fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(test::write_fixture_report(dir, *renderer), std::runtime_error);
  fs::permissions(temp.path(), fs::perms::owner_all);
  EXPECT_EQ(test::read_text(dir / "index.html"), before);
}

}  // namespace
}  // namespace mpo::report
