// A staged output appears under its name only once committed.
#include <gtest/gtest.h>

#include <filesystem>

#include "staged_file.hpp"
#include "testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using mpo::testing::TempDir;
using mpo::verify::StagedFile;

TEST(StagedFile, IsWrittenToTmpAndRenamedOnCommit) {
  const TempDir dir("staged");
  const std::string path = (dir / "out.csv").string();
  StagedFile file(path);
  file.stream() << "a,b\n";
  EXPECT_TRUE(fs::exists(path + ".tmp"));
  EXPECT_FALSE(fs::exists(path));
  file.commit();
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(mpo::testing::read_text(path), "a,b\n");
}

TEST(StagedFile, WithoutCommitNothingIsLeft) {
  const TempDir dir("staged");
  const std::string path = (dir / "out.csv").string();
  { StagedFile file(path); }
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
