// OutputDir and OutputFile: files appear all together on commit() and not
// at all otherwise; the folder is replaced as a whole, and refused where it
// holds what rastersim did not write.
#include "output/output_dir.hpp"

#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../test_files.hpp"

namespace rs {
namespace {

using test::lstat_of;
using test::names_in;
using test::read_file;
using test::write_file;

namespace fs = std::filesystem;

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
    write_file(out.path("color.png"), "x");
    write_file(out.path("stats.json"), "{}");
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_TRUE(names_in(tmp.path()).empty());
}

// Files rastersim writes, for the tests of an existing final directory.
bool ours(const std::string& n) { return n == "color.png" || n == "stats.json" || n == "diff.png"; }

TEST(OutputDir, WithoutCommitLeavesAnExistingFinalDirectoryUntouched) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  fs::create_directory(final_dir);
  write_file((final_dir / "color.png").string(), "old");
  {
    OutputDir out(final_dir, ours);
    write_file(out.path("color.png"), "new");
  }
  EXPECT_EQ(read_file(final_dir / "color.png"), "old");
  EXPECT_EQ(names_in(tmp.path()), std::set<std::string>{"run"});
}

TEST(OutputDir, UnwindingAfterAFailureRemovesStaging) {
  test::TempDir tmp;
  try {
    OutputDir out(tmp.path() / "run");
    write_file(out.path("half.png"), "partial");
    throw std::runtime_error("render failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(names_in(tmp.path()).empty());
}

TEST(OutputDir, CommitMovesFilesAndRemovesStaging) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  OutputDir out(final_dir);
  write_file(out.path("color.png"), "c");
  write_file(out.path("stats.json"), "s");
  const fs::path staging = out.staging_dir();
  out.commit();
  EXPECT_TRUE(out.committed());
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(names_in(final_dir), (std::set<std::string>{"color.png", "stats.json"}));
  EXPECT_EQ(read_file(final_dir / "color.png"), "c");
  EXPECT_EQ(read_file(final_dir / "stats.json"), "s");
  EXPECT_EQ(names_in(tmp.path()), std::set<std::string>{"run"});
}

// The folder is replaced as a whole: an older run's file that this run did
// not write is gone.
TEST(OutputDir, CommitReplacesTheFolderAsAWhole) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  fs::create_directory(final_dir);
  write_file((final_dir / "diff.png").string(), "an older run's evidence");
  write_file((final_dir / "color.png").string(), "old");
  OutputDir out(final_dir, ours);
  write_file(out.path("color.png"), "new");
  write_file(out.path("stats.json"), "s");
  EXPECT_EQ(out.staged_names(), (std::vector<std::string>{"color.png", "stats.json"}));
  out.commit();
  EXPECT_EQ(names_in(final_dir), (std::set<std::string>{"color.png", "stats.json"}));
  EXPECT_EQ(read_file(final_dir / "color.png"), "new");
  EXPECT_EQ(names_in(tmp.path()), std::set<std::string>{"run"}) << "the old folder is deleted, nothing beside it";
}

// Anything rastersim does not write is refused at once, naming it, and the
// folder is left as it was; with overwrite, the folder is replaced whole.
TEST(OutputDir, AFolderWithOtherThingsIsRefusedUnlessOverwrite) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  fs::create_directories(final_dir / "sub");
  write_file((final_dir / "color.png").string(), "old");
  try {
    OutputDir out(final_dir, ours);
    FAIL() << "a folder with a subfolder was accepted";
  } catch (const OutputPathError& e) {
    EXPECT_NE(std::string(e.what()).find("'sub'"), std::string::npos) << e.what();
  }
  fs::remove(final_dir / "sub");
  write_file((final_dir / "notes.txt").string(), "mine");
  EXPECT_THROW(OutputDir(final_dir, ours), OutputPathError);
  EXPECT_THROW(OutputDir{final_dir}, OutputPathError) << "without a list of ours, everything is foreign";
  EXPECT_EQ(names_in(final_dir), (std::set<std::string>{"color.png", "notes.txt"}));
  EXPECT_EQ(names_in(tmp.path()), std::set<std::string>{"run"});
  OutputDir out(final_dir, ours, /*overwrite=*/true);
  write_file(out.path("stats.json"), "s");
  out.commit();
  EXPECT_EQ(names_in(final_dir), std::set<std::string>{"stats.json"});
}

// A file put into the folder while the run went on is not deleted by the commit.
TEST(OutputDir, CommitChecksTheFolderAgain) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  OutputDir out(final_dir, ours);
  write_file(out.path("color.png"), "new");
  fs::create_directory(final_dir);
  write_file((final_dir / "late.txt").string(), "put there meanwhile");
  EXPECT_THROW(out.commit(), OutputPathError);
  EXPECT_EQ(read_file(final_dir / "late.txt"), "put there meanwhile");
}

// No directory is made before the commit: a run that fails creates nothing.
TEST(OutputDir, NothingIsCreatedOnTheWayBeforeCommit) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "a" / "b" / "run";
  {
    OutputDir out(final_dir);
    EXPECT_EQ(out.staging_dir().parent_path(), tmp.path()) << "staged in the deepest existing directory";
    write_file(out.path("x.txt"), "x");
  }
  EXPECT_TRUE(names_in(tmp.path()).empty());
}

TEST(OutputDir, RefusesALinkAndTheCurrentDirectory) {
  test::TempDir tmp;
  fs::create_directory(tmp.path() / "real");
  fs::create_directory_symlink(tmp.path() / "real", tmp.path() / "link");
  EXPECT_THROW(OutputDir(tmp.path() / "link"), OutputPathError);
  EXPECT_THROW(OutputDir("."), OutputPathError);
  EXPECT_THROW(OutputDir(".."), OutputPathError);
  EXPECT_THROW(OutputDir(""), OutputPathError);
}

// ---- OutputFile

TEST(OutputFile, StagedBesideAndRenamedIntoPlace) {
  test::TempDir tmp;
  const fs::path dst = tmp.path() / "d.tri";
  write_file(dst.string(), "old");
  {
    OutputFile f(dst);
    EXPECT_EQ(fs::path(f.path()).parent_path(), tmp.path());
    EXPECT_EQ(fs::path(f.path()).filename().string().front(), '.');
    write_file(f.path(), "new");
    EXPECT_EQ(read_file(dst), "old") << "not before the commit";
    EXPECT_TRUE(f.commit());
  }
  EXPECT_EQ(read_file(dst), "new");
  EXPECT_EQ(names_in(tmp.path()), std::set<std::string>{"d.tri"});
}

TEST(OutputFile, WithoutCommitLeavesNothing) {
  test::TempDir tmp;
  {
    OutputFile f(tmp.path() / "x" / "y" / "w.fst");
    write_file(f.path(), "partial");
  }
  EXPECT_TRUE(names_in(tmp.path()).empty());
}

TEST(OutputFile, CommitCreatesParentsOrRemovesAStaleFile) {
  test::TempDir tmp;
  {
    OutputFile f(tmp.path() / "x" / "y" / "w.fst");
    write_file(f.path(), "w");
    EXPECT_TRUE(f.commit());
  }
  EXPECT_EQ(read_file(tmp.path() / "x" / "y" / "w.fst"), "w");
  // The run had nothing to write (it removed its staging file): the older file goes.
  OutputFile g(tmp.path() / "x" / "y" / "w.fst");
  fs::remove(g.path());
  EXPECT_FALSE(g.commit());
  EXPECT_FALSE(fs::exists(tmp.path() / "x" / "y" / "w.fst"));
}

TEST(OutputFile, RefusesADirectoryOrAPathBelowAFile) {
  test::TempDir tmp;
  write_file((tmp.path() / "file").string(), "x");
  EXPECT_THROW(OutputFile(tmp.path()), OutputPathError);
  try {
    OutputFile f(tmp.path() / "file" / "w.fst");
    FAIL() << "a path below a file was accepted";
  } catch (const OutputPathError& e) {
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
}

TEST(OutputDir, CommitCreatesNestedFinalDirectory) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "a" / "b" / "run";
  OutputDir out(final_dir);
  write_file(out.path("x.txt"), "x");
  out.commit();
  EXPECT_EQ(read_file(final_dir / "x.txt"), "x");
}

TEST(OutputDir, TrailingSlashNamesTheSameDirectory) {
  test::TempDir tmp;
  OutputDir out(tmp.path().string() + "/run/");
  EXPECT_EQ(out.final_dir(), tmp.path() / "run");
  write_file(out.path("x.txt"), "x");
  out.commit();
  EXPECT_EQ(read_file(tmp.path() / "run" / "x.txt"), "x");
}

TEST(OutputDir, CommitWithNoFilesCreatesAnEmptyDirectory) {
  test::TempDir tmp;
  OutputDir out(tmp.path() / "run");
  out.commit();
  EXPECT_TRUE(fs::is_directory(tmp.path() / "run"));
  EXPECT_EQ(names_in(tmp.path()), std::set<std::string>{"run"});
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

TEST(OutputDir, FinalPathThatIsAFileFailsAtOnceWithPathAndReason) {
  test::TempDir tmp;
  const fs::path final_dir = tmp.path() / "run";
  write_file(final_dir.string(), "not a directory");
  try {
    OutputDir out(final_dir);
    FAIL() << "a regular file was taken as the output folder";
  } catch (const OutputPathError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(final_dir.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("Not a directory"), std::string::npos) << msg;
  }
  EXPECT_EQ(names_in(tmp.path()), std::set<std::string>{"run"});
}

TEST(OutputDir, UncreatableParentFailsWithPathAndReason) {
  test::TempDir tmp;
  const fs::path blocker = tmp.path() / "file";
  write_file(blocker.string(), "x");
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
