// OutputDir: files appear in the final directory all together on commit()
// and not at all otherwise.
#include "output/output_dir.hpp"

#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "temp_dir.hpp"

namespace rs {
namespace {

namespace fs = std::filesystem;

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  ASSERT_TRUE(out) << path;
  out << text;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Names of everything in `dir`, hidden entries included: a leftover staging
// directory is exactly what some tests look for.
std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST(OutputDir, StagingIsAHiddenSiblingOfTheFinalDirectory) {
  test::TempDir tmp;
  OutputDir out(tmp.path() / "run");
  EXPECT_EQ(out.staging_dir().parent_path(), tmp.path());
  EXPECT_EQ(out.staging_dir().filename().string().front(), '.');
  EXPECT_TRUE(fs::is_directory(out.staging_dir()));
  EXPECT_EQ(fs::path(out.path("a.txt")).parent_path(), out.staging_dir());
  // The final directory does not exist until commit.
  EXPECT_FALSE(fs::exists(tmp.path() / "run"));
}

TEST(OutputDir, WithoutCommitLeavesNothingBehind) {
  test::TempDir tmp;
  fs::path staging;
  {
    OutputDir out(tmp.path() / "run");
    staging = out.staging_dir();
    write_text(out.path("color.png"), "x");
    write_text(out.path("stats.json"), "{}");
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_TRUE(entries(tmp.path()).empty());
}

TEST(OutputDir, WithoutCommitLeavesAnExistingFinalDirectoryUntouched) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  fs::create_directory(final_dir);
  write_text((final_dir / "color.png").string(), "old");
  {
    OutputDir out(final_dir);
    write_text(out.path("color.png"), "new");
  }
  EXPECT_EQ(read_text(final_dir / "color.png"), "old");
  EXPECT_EQ(entries(tmp.path()), std::set<std::string>{"run"});
}

TEST(OutputDir, UnwindingAfterAFailureRemovesStaging) {
  test::TempDir tmp;
  try {
    OutputDir out(tmp.path() / "run");
    write_text(out.path("half.png"), "partial");
    throw std::runtime_error("render failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(entries(tmp.path()).empty());
}

TEST(OutputDir, CommitMovesFilesAndRemovesStaging) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  OutputDir out(final_dir);
  write_text(out.path("color.png"), "c");
  write_text(out.path("stats.json"), "s");
  const fs::path staging = out.staging_dir();
  out.commit();
  EXPECT_TRUE(out.committed());
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(entries(final_dir), (std::set<std::string>{"color.png", "stats.json"}));
  EXPECT_EQ(read_text(final_dir / "color.png"), "c");
  EXPECT_EQ(read_text(final_dir / "stats.json"), "s");
  EXPECT_EQ(entries(tmp.path()), std::set<std::string>{"run"});
}

TEST(OutputDir, CommitKeepsUnrelatedFilesAndReplacesSameNamedOnes) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  fs::create_directory(final_dir);
  write_text((final_dir / "notes.txt").string(), "mine");
  write_text((final_dir / "color.png").string(), "old");
  OutputDir out(final_dir);
  write_text(out.path("color.png"), "new");
  out.commit();
  EXPECT_EQ(entries(final_dir), (std::set<std::string>{"color.png", "notes.txt"}));
  EXPECT_EQ(read_text(final_dir / "notes.txt"), "mine");
  EXPECT_EQ(read_text(final_dir / "color.png"), "new");
}

TEST(OutputDir, CommitCreatesNestedFinalDirectory) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "a" / "b" / "run";
  OutputDir out(final_dir);
  write_text(out.path("x.txt"), "x");
  out.commit();
  EXPECT_EQ(read_text(final_dir / "x.txt"), "x");
}

TEST(OutputDir, TrailingSlashNamesTheSameDirectory) {
  test::TempDir tmp;
  OutputDir out(tmp.path().string() + "/run/");
  EXPECT_EQ(out.final_dir(), tmp.path() / "run");
  write_text(out.path("x.txt"), "x");
  out.commit();
  EXPECT_EQ(read_text(tmp.path() / "run" / "x.txt"), "x");
}

TEST(OutputDir, CommitWithNoFilesCreatesAnEmptyDirectory) {
  test::TempDir tmp;
  OutputDir out(tmp.path() / "run");
  out.commit();
  EXPECT_TRUE(fs::is_directory(tmp.path() / "run"));
  EXPECT_EQ(entries(tmp.path()), std::set<std::string>{"run"});
}

TEST(OutputDir, RejectsNamesWithDirectoryParts) {
  test::TempDir tmp;
  OutputDir out(tmp.path() / "run");
  EXPECT_THROW(out.path(""), std::invalid_argument);
  EXPECT_THROW(out.path("."), std::invalid_argument);
  EXPECT_THROW(out.path(".."), std::invalid_argument);
  EXPECT_THROW(out.path("sub/x.png"), std::invalid_argument);
  EXPECT_THROW(out.path("../x.png"), std::invalid_argument);
}

TEST(OutputDir, CommitTwiceAndPathAfterCommitAreLogicErrors) {
  test::TempDir tmp;
  OutputDir out(tmp.path() / "run");
  out.commit();
  EXPECT_THROW(out.commit(), std::logic_error);
  EXPECT_THROW(out.path("x.png"), std::logic_error);
}

TEST(OutputDir, FinalPathThatIsAFileFailsWithPathAndReason) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  write_text(final_dir.string(), "not a directory");
  OutputDir out(final_dir);
  write_text(out.path("x.txt"), "x");
  try {
    out.commit();
    FAIL() << "commit into a regular file succeeded";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(final_dir.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("Not a directory"), std::string::npos) << msg;
  }
  EXPECT_FALSE(out.committed());
}

TEST(OutputDir, UncreatableParentFailsWithPathAndReason) {
  test::TempDir tmp;
  const fs::path blocker = tmp.path() / "file";
  write_text(blocker.string(), "x");
  try {
    OutputDir out(blocker / "run");
    FAIL() << "staging under a regular file succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(blocker.string()), std::string::npos) << e.what();
  }
}

TEST(OutputDir, ConcurrentRunsGetSeparateStaging) {
  test::TempDir tmp;
  OutputDir a(tmp.path() / "run");
  OutputDir b(tmp.path() / "run");
  EXPECT_NE(a.staging_dir(), b.staging_dir());
}

}  // namespace
}  // namespace rs
