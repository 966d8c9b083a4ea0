// Progress line formatting (the terminal output itself is not tested: under
// CTest stderr is not a TTY, so the reporter stays silent there).
#include "output/progress.hpp"

#include <gtest/gtest.h>

namespace rs {
namespace {

TEST(Progress, FormatsCountPercentAndRate) {
  EXPECT_EQ(Progress::format_line("rtl", 12345, 67890, "fragments", 1.2e6, "cycles"),
            "[rtl] 12345/67890 fragments  18%  1.2 Mcycles/s");
}

TEST(Progress, ClampsPercentAndOmitsUnknowns) {
  EXPECT_EQ(Progress::format_line("model", 150, 100, "tris", -1.0, "tris"), "[model] 150/100 tris  100%");
  EXPECT_EQ(Progress::format_line("model", 7, 0, "tris", 950.0, "tris"), "[model] 7 tris  950 tris/s");
  EXPECT_EQ(Progress::format_line("x", 0, 10, "f", 3.4e9, "cycles"), "[x] 0/10 f  0%  3.4 Gcycles/s");
  EXPECT_EQ(Progress::format_line("x", 1, 3, "f", 25e3, "f"), "[x] 1/3 f  33%  25.0 kf/s");
}

TEST(Progress, FormatsTimeLeft) {
  EXPECT_EQ(Progress::format_line("case sliver", 3, 30, "cases", -1.0, "cases", 41.6), "[case sliver] 3/30 cases  10%  42 s left");
  EXPECT_EQ(Progress::format_line("x", 1, 2, "f", -1.0, "f", 187.0), "[x] 1/2 f  50%  3:07 left");
  EXPECT_EQ(Progress::format_line("x", 1, 2, "f", -1.0, "f", 3723.0), "[x] 1/2 f  50%  1:02:03 left");
}

TEST(Progress, SilentWhenNotATerminal) {
  testing::internal::CaptureStderr();
  {
    Progress p("rtl", 10);
    for (uint64_t i = 0; i <= 10; ++i) p.update(i, i * 100);
    p.finish();
    p.update(11);  // ignored after finish
  }
  const std::string err = testing::internal::GetCapturedStderr();
  // CaptureStderr redirects to a file, so isatty is false.
  EXPECT_EQ(err, "");
}

}  // namespace
}  // namespace rs
