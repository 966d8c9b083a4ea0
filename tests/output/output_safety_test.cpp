// What an output may replace: never a file the run reads (by device and
// inode, through hard and symbolic links), never a device node, FIFO or
// socket; a symbolic link is followed to its file and stays a link; and a
// second stop signal removes every staging folder and file before the
// program ends.
#include "output/output_dir.hpp"

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <set>
#include <string>

#include "interrupt.hpp"
#include "../test_files.hpp"

namespace rs {
namespace {

using test::lstat_of;
using test::names_in;
using test::read_file;
using test::write_file;

namespace fs = std::filesystem;

// Everything in `dir`, hidden entries included (a leftover staging name shows).
std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The message of the OutputPathError that `make` throws ("" if none).
template <typename F>
std::string refusal(F&& make) {
  try {
    make();
  } catch (const OutputPathError& e) {
    return e.what();
  }
  return "";
}

// A socket file at `p`, bound and closed (the file stays).
void make_socket(const fs::path& p) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  ASSERT_LT(p.string().size(), sizeof a.sun_path);
  std::strcpy(a.sun_path, p.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0) << std::strerror(errno);
  ::close(fd);
}

TEST(InputFiles, KnowAFileByItsInodeUnderAnyName) {
  test::TempDir tmp;
  write_file(tmp.file("in.tri"), "x");
  fs::create_hard_link(tmp.file("in.tri"), tmp.file("hard.tri"));
  fs::create_symlink("in.tri", tmp.file("soft.tri"));
  write_file(tmp.file("other.tri"), "x");
  InputFiles in;
  in.add(tmp.file("soft.tri"), "the --triangles file this run reads");
  in.add(tmp.file("missing.tri"), "a texture image that x.tri names");  // names nothing: skipped
  for (const char* name : {"in.tri", "hard.tri", "soft.tri"}) {
    struct stat st;
    ASSERT_EQ(::stat(tmp.file(name).c_str(), &st), 0);
    EXPECT_NE(in.which(st.st_dev, st.st_ino).find("the --triangles file this run reads"), std::string::npos) << name;
  }
  struct stat st;
  ASSERT_EQ(::stat(tmp.file("other.tri").c_str(), &st), 0);
  EXPECT_EQ(in.which(st.st_dev, st.st_ino), "");
}

TEST(OutputFile, NeverReplacesAnInputUnderAnyName) {
  test::TempDir tmp;
  write_file(tmp.file("in.tri"), "input");
  fs::create_hard_link(tmp.file("in.tri"), tmp.file("hard.tri"));
  fs::create_symlink(tmp.file("in.tri"), tmp.file("soft.tri"));
  InputFiles in;
  in.add(tmp.file("in.tri"), "the --triangles file this run reads");
  for (const std::string& name : {std::string("in.tri"), std::string("hard.tri"), std::string("soft.tri"),
                                  std::string("./in.tri")}) {
    SCOPED_TRACE(name);
    const std::string why = refusal([&] { OutputFile f(tmp.path() / name, in); });
    EXPECT_NE(why.find("the --triangles file this run reads"), std::string::npos) << why;
  }
  EXPECT_EQ(read_file(tmp.file("in.tri")), "input");
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"in.tri", "hard.tri", "soft.tri"}));

  // Known only after the run read it: refused then, before anything is published.
  OutputFile late(tmp.file("hard.tri"));
  write_file(late.path(), "output");
  EXPECT_THROW(late.add_inputs(in), OutputPathError);
}

TEST(OutputFile, CommitChecksForAnInputAgain) {
  test::TempDir tmp;
  write_file(tmp.file("in.tri"), "input");
  InputFiles in;
  in.add(tmp.file("in.tri"), "a texture image that x.tri names");
  OutputFile f(tmp.file("out.tri"), in);
  write_file(f.path(), "output");
  // The input appears at the output's path while the run goes on.
  fs::create_hard_link(tmp.file("in.tri"), tmp.file("out.tri"));
  EXPECT_THROW(f.commit(), OutputPathError);
  EXPECT_EQ(read_file(tmp.file("out.tri")), "input");
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"in.tri", "out.tri"})) << "the staging file is gone";
}

TEST(OutputFile, RefusesAFifoASocketAndABlockDevice) {
  test::TempDir tmp;
  ASSERT_EQ(::mkfifo(tmp.file("fifo").c_str(), 0644), 0);
  make_socket(tmp.path() / "sock");
  bool block = false;
  if (::geteuid() == 0) block = ::mknod(tmp.file("disk").c_str(), S_IFBLK | 0600, makedev(7, 0)) == 0;
  for (const auto& [name, kind] : {std::pair<std::string, std::string>{"fifo", "a FIFO"}, {"sock", "a socket"},
                                   {"disk", "a block device"}}) {
    if (name == "disk" && !block) continue;
    SCOPED_TRACE(name);
    const std::string why = refusal([&] { OutputFile f(tmp.path() / name); });
    EXPECT_NE(why.find(tmp.file(name)), std::string::npos) << why;
    EXPECT_NE(why.find(kind), std::string::npos) << why;
    // Also through a link to it.
    fs::create_symlink(name, tmp.path() / (name + ".link"));
    EXPECT_NE(refusal([&] { OutputFile f(tmp.path() / (name + ".link")); }).find(kind), std::string::npos);
  }
  EXPECT_TRUE(S_ISFIFO(lstat_of(tmp.path() / "fifo").st_mode));
  EXPECT_TRUE(S_ISSOCK(lstat_of(tmp.path() / "sock").st_mode));
  if (block) {
    EXPECT_TRUE(S_ISBLK(lstat_of(tmp.path() / "disk").st_mode));
  }
  for (const auto& n : entries(tmp.path())) EXPECT_EQ(n.find("staging"), std::string::npos) << n;
}

// A character device is written into on commit, and stays the device; its
// staging file is in the temporary directory, not beside the device.
TEST(OutputFile, WritesIntoACharacterDevice) {
  if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
  test::TempDir tmp;
  const fs::path dev = tmp.path() / "null";
  ASSERT_EQ(::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << std::strerror(errno);
  {
    OutputFile f(dev);
    EXPECT_TRUE(f.is_device());
    EXPECT_NE(fs::path(f.path()).parent_path(), tmp.path());
    write_file(f.path(), "a triangle dump");
    EXPECT_TRUE(f.commit());
    EXPECT_FALSE(fs::exists(f.path()));
  }
  {
    OutputFile f(dev);  // nothing to write: the device is left alone
    std::remove(f.path().c_str());
    EXPECT_FALSE(f.commit());
  }
  const struct stat st = lstat_of(dev);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
  EXPECT_EQ(entries(tmp.path()), std::set<std::string>{"null"});
}

// A link is followed: the file it names is replaced (staged beside that
// file), the link stays as it was; a dangling link's file is made.
TEST(OutputFile, FollowsASymbolicLink) {
  test::TempDir tmp;
  fs::create_directories(tmp.path() / "real");
  fs::create_directory_symlink("real", tmp.path() / "linked");  // a linked folder on the way
  write_file(tmp.path() / "real" / "target.tri", "old");
  fs::create_symlink("../linked/target.tri", tmp.path() / "real" / "link.tri");
  fs::create_symlink("made.tri", tmp.path() / "dangling.tri");
  {
    OutputFile f(tmp.path() / "real" / "link.tri");
    EXPECT_TRUE(fs::equivalent(f.target(), tmp.path() / "real" / "target.tri")) << f.target();
    EXPECT_TRUE(fs::equivalent(fs::path(f.path()).parent_path(), tmp.path() / "real")) << f.path();
    write_file(f.path(), "new");
    EXPECT_TRUE(f.commit());
  }
  EXPECT_TRUE(fs::is_symlink(tmp.path() / "real" / "link.tri"));
  EXPECT_EQ(fs::read_symlink(tmp.path() / "real" / "link.tri"), "../linked/target.tri");
  EXPECT_EQ(read_file(tmp.path() / "real" / "target.tri"), "new");
  {
    OutputFile f(tmp.path() / "dangling.tri");
    write_file(f.path(), "made");
    EXPECT_TRUE(f.commit());
  }
  EXPECT_TRUE(fs::is_symlink(tmp.path() / "dangling.tri"));
  EXPECT_EQ(read_file(tmp.path() / "made.tri"), "made");
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"real", "linked", "dangling.tri", "made.tri"}));
  EXPECT_EQ(entries(tmp.path() / "real"), (std::set<std::string>{"target.tri", "link.tri"}));
}

TEST(OutputDir, NeverReplacesAFolderHoldingAnInput) {
  test::TempDir tmp;
  const fs::path run = tmp.path() / "run";
  fs::create_directories(run / "sub");
  write_file(run / "stats.json", "{}");
  write_file(run / "sub" / "in.tri", "input");
  fs::create_hard_link(run / "sub" / "in.tri", tmp.path() / "elsewhere.tri");
  InputFiles in;
  in.add(tmp.path() / "elsewhere.tri", "the --triangles file this run reads");
  const auto ours = [](const std::string&) { return true; };
  // Even with overwrite, which would delete everything in it.
  const std::string why = refusal([&] { OutputDir d(run, ours, true, in); });
  EXPECT_NE(why.find((run / "sub" / "in.tri").string()), std::string::npos) << why;
  EXPECT_NE(why.find("the --triangles file this run reads"), std::string::npos) << why;
  // Known only later: refused then.
  {
    OutputDir d(run, ours, true);
    EXPECT_THROW(d.add_inputs(in), OutputPathError);
  }
  EXPECT_EQ(read_file(run / "sub" / "in.tri"), "input");
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"run", "elsewhere.tri"}));
}

TEST(OutputDir, ALinkToAnInputInTheFolderIsNotTheInput) {
  test::TempDir tmp;
  const fs::path run = tmp.path() / "run";
  fs::create_directories(run);
  write_file(tmp.file("in.tri"), "input");
  fs::create_symlink(tmp.file("in.tri"), run / "in.tri");
  InputFiles in;
  in.add(tmp.file("in.tri"), "the --triangles file this run reads");
  {
    OutputDir d(run, {}, true, in);  // the link goes with the folder; the file it names stays
    write_file(d.path("stats.json"), "{}");
    d.commit();
  }
  EXPECT_EQ(entries(run), std::set<std::string>{"stats.json"});
  EXPECT_EQ(read_file(tmp.file("in.tri")), "input");
}

TEST(Staging, RemoveStagingNowRemovesWhatIsStagedAndNothingPublished) {
  test::TempDir tmp;
  OutputDir published(tmp.path() / "done");
  write_file(published.path("stats.json"), "{}");
  published.commit();
  OutputFile file_done(tmp.path() / "done.tri");
  write_file(file_done.path(), "x");
  file_done.commit();

  OutputDir staged(tmp.path() / "run");
  for (int k = 0; k < 300; ++k) write_file(staged.path("frame_" + std::to_string(k) + ".png"), "x");
  OutputFile staged_file(tmp.path() / "dump.tri");
  write_file(staged_file.path(), "x");
  remove_staging_now();
  EXPECT_EQ(entries(tmp.path()), (std::set<std::string>{"done", "done.tri"}));
  EXPECT_EQ(entries(tmp.path() / "done"), std::set<std::string>{"stats.json"});
}

// A second stop signal more than a second after the first, in a step that
// does not look at the first (here: one that only waits), ends the program
// at once, and its staging folder and file are gone. The third signal makes
// sure one comes more than a whole second of the clock after the first.
TEST(Staging, ASecondStopSignalLeavesNoStaging) {
  test::TempDir tmp;
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    install_stop_handlers();
    OutputDir dir(tmp.path() / "out");
    write_file(dir.path("color.png"), "x");
    write_file(dir.path("stats.json"), "{}");
    OutputFile dump(tmp.path() / "dump.tri");
    write_file(dump.path(), "x");
    if (::write(ready[1], "r", 1) != 1) ::_exit(90);
    for (int k = 0; k < 200; ++k) ::usleep(50000);  // 10 s, deaf to the first signal
    ::_exit(91);
  }
  ::close(ready[1]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::close(ready[0]);
  EXPECT_EQ(entries(tmp.path()).size(), 2u) << "a staging folder and a staging file";
  ::kill(child, SIGTERM);
  ::usleep(1500000);
  ::kill(child, SIGTERM);
  ::usleep(1000000);
  ::kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by the handler's _exit";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_EQ(entries(tmp.path()), std::set<std::string>{});
}

}  // namespace
}  // namespace rs
