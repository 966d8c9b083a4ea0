// The coverage collection (sim/coverage/coverage.hpp) and its summary (rs_coverage_summary).
//
// Collection: the counts of two models' files in one process add up per point, each process
// file holds the points counted, and the first process's <model>-all.dat every point. The
// summary, on a coverage file of known points: the lines (a line or branch point over a line),
// the toggles and the named cover points covered, each uncovered one listed with its reason
// or "no reason recorded", a file left out (a bench top) apart from the totals, and the exit
// code when a share is below the one required.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "coverage/coverage.hpp"
#include "test_files.hpp"

namespace rs::test {
namespace {

// A point as Verilator writes it: C '<\001name\002value ...>' count.
std::string point(const std::string& file, int line, const std::string& spans, const std::string& page,
                  const std::string& comment, const std::string& hier, unsigned long long count) {
  auto f = [](const std::string& k, const std::string& v) { return "\001" + k + "\002" + v; };
  return "C '" + f("f", file) + f("l", std::to_string(line)) + f("page", page) + f("o", comment) +
         (spans.empty() ? "" : f("S", spans)) + f("h", hier) + "' " + std::to_string(count) + "\n";
}

TEST(Coverage, CountsAddUpPerPointAndTheFirstProcessWritesEveryPoint) {
  TempDir dir;
  ASSERT_EQ(::setenv("RASTERSIM_COVERAGE_DIR", dir.path().c_str(), 1), 0);
  ASSERT_EQ(coverage::dir(), dir.path().string());
  const std::string a = point("rtl/rs_x.sv", 3, "3", "v_line/rs_x", "block", "TOP.x", 2);
  const std::string b = point("rtl/rs_x.sv", 7, "7", "v_line/rs_x", "block", "TOP.x", 0);
  for (int i = 0; i < 2; ++i) {
    const std::string f = coverage::scratch_file("m");
    write_file(f, "# SystemC::Coverage-3\n" + a + b);
    coverage::absorb("m", f);
    EXPECT_FALSE(std::filesystem::exists(f)) << "the scratch file is removed";
  }
  coverage::write_now();
  const std::string mine = read_file(dir.file("m-" + std::to_string(::getpid()) + ".dat"));
  const std::string all = read_file(dir.file("m-all.dat"));
  const std::string a4 = point("rtl/rs_x.sv", 3, "3", "v_line/rs_x", "block", "TOP.x", 4);
  EXPECT_EQ(mine, "# SystemC::Coverage-3\n" + a4) << "the points counted, summed over both models";
  EXPECT_EQ(all, "# SystemC::Coverage-3\n" + a4 + b) << "every point, counted or not";
}

TEST(Coverage, SummaryCountsAndExplainsWhatIsNotCovered) {
  TempDir dir;
  const std::string dat = write_file(
      dir.file("merged.dat"),
      "# SystemC::Coverage-3\n" + point("rtl/rs_x.sv", 3, "3-4", "v_line/rs_x", "block", "TOP.x", 2) +
          point("rtl/rs_x.sv", 7, "7", "v_branch/rs_x", "if", "TOP.x", 0) +
          point("rtl/rs_x.sv", 8, "8", "v_line/rs_x", "block", "TOP.x", 0) +
          point("rtl/rs_x.sv", 2, "", "v_toggle/rs_x", "a[0]", "TOP.x", 5) +
          point("rtl/rs_x.sv", 2, "", "v_toggle/rs_x", "a[1]", "TOP.x", 0) +
          point("rtl/rs_x.sv", 9, "9", "v_user/rs_x", "c_hit", "TOP.x.c_hit", 3) +
          point("rtl/rs_x.sv", 9, "9", "v_user/rs_x", "c_hit", "TOP.y.c_hit", 0) +
          point("rtl/rs_x.sv", 10, "10", "v_user/rs_x", "c_never", "TOP.x.c_never", 0) +
          point("tests/rtl/units/x.svh", 4, "4-5", "v_line/rs_units_top", "block", "TOP", 0));
  const std::string reasons =
      write_file(dir.file("reasons.txt"),
                 "# comment\npoint rs_x.c_never  impossible by design\nlines rs_x.sv:8-8 a test-only path\n"
                 "exclude x.svh  a bench top\n");
  const std::string md = dir.file("summary.md");
  const Cmd r = run_program(RS_COVERAGE_SUMMARY, q(dat) + " " + q(reasons) + " " + q(md));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("lines   2 / 4 (50.0 %)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("toggles 1 / 2 (50.0 %)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("points  1 / 2 (50.0 %)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("uncovered without a reason: 1"), std::string::npos) << r.out;
  const std::string s = read_file(md);
  EXPECT_NE(s.find("| rs_x.c_hit | 3 | 1 / 2 |"), std::string::npos) << s;
  EXPECT_NE(s.find("- point `rs_x.c_never` (rs_x.sv:10): impossible by design"), std::string::npos) << s;
  EXPECT_NE(s.find("- lines `rs_x.sv:7`: no reason recorded"), std::string::npos) << s;
  EXPECT_NE(s.find("- lines `rs_x.sv:8`: a test-only path"), std::string::npos) << s;
  EXPECT_NE(s.find("- x.svh (lines 0 / 2 (0.0 %), toggles 0 / 0 (100.0 %)): a bench top"), std::string::npos) << s;
  EXPECT_EQ(s.find("x.svh:4"), std::string::npos) << "a file left out lists no uncovered lines\n" << s;

  const Cmd low = run_program(RS_COVERAGE_SUMMARY, q(dat) + " " + q(reasons) + " " + q(md) + " --min-points 60");
  EXPECT_EQ(low.code, 3) << low.out;
  const Cmd bad = run_program(RS_COVERAGE_SUMMARY, q(dat) + " " + q(write_file(dir.file("bad.txt"), "dot x\n")) +
                                                       " " + q(md));
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("bad.txt:1: expected"), std::string::npos) << bad.out;
}

// Hostile paths: a FIFO as the coverage file is refused without blocking, the summary never
// replaces an input, a device stays a device, and a share must be a percentage.
TEST(Coverage, SummaryRefusesHostilePaths) {
  TempDir dir;
  const std::string dat = write_file(dir.file("merged.dat"), "# SystemC::Coverage-3\n" +
                                         point("rtl/rs_x.sv", 3, "3", "v_line/rs_x", "block", "TOP.x", 1));
  const std::string reasons = write_file(dir.file("reasons.txt"), "# none\n");
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto run = [&](const std::string& args) { return run_limited(RS_COVERAGE_SUMMARY, args, 30); };
  Cmd r = run(q(fifo) + " " + q(reasons) + " " + q(dir.file("s.md")));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is a FIFO, not a regular file"), std::string::npos) << r.out;
  r = run(q(dat) + " " + q(reasons) + " " + q(dat));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(read_file(dat).substr(0, 22), "# SystemC::Coverage-3\n") << "the input is left as it was";
  r = run(q(dat) + " " + q(reasons) + " /dev/null");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  for (const char* v : {"nan", "1e400", "95%", "-1"}) {
    r = run(q(dat) + " " + q(reasons) + " " + q(dir.file("s.md")) + " --min-lines " + v);
    EXPECT_EQ(r.code, 2) << v << ": " << r.out;
    EXPECT_NE(r.out.find("not a percentage from 0 to 100"), std::string::npos) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("s.md"))) << "a refused run writes nothing";
}

}  // namespace
}  // namespace rs::test
