// The largest stream rastersim advertises, through the program as a user
// runs it: three triangles over a 4096 x 4096 viewport (50 M fragments) with
// --engine both completes bit exact, with the checker's memory bounded by the
// pipeline (its queued beats, and the process's peak memory against the RTL
// alone on the same stream).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "../cli_run.hpp"
#include "frames_common.hpp"

namespace rs::test {
namespace {

using nlohmann::json;

json stats_of(const std::string& dir) {
  json j;
  std::ifstream(dir + "/stats.json") >> j;
  return j;
}

TEST(CliMemory, FullScreen4096BothBitExactInBoundedMemory) {
  constexpr uint64_t N = 4096;
  TempDir tmp;
  const std::string tri = tmp.file("full.tri");
  {
    // Three triangles over the whole viewport, nearest last, each drawn over
    // the one before it (depth less: every fragment passes).
    std::ofstream f(tri);
    f << "viewport " << N << " " << N << "\n";
    const double z[3] = {0.8, 0.5, 0.2};
    const char* rgba[3] = {"1 0 0 1", "0 1 0 1", "0 0 1 1"};
    for (int k = 0; k < 3; ++k)
      f << "tri -1 -1 " << z[k] << " 1  3 -1 " << z[k] << " 1  -1 3 " << z[k] << " 1  " << rgba[k] << " "
        << rgba[k] << " " << rgba[k] << "\n";
  }
  const Cmd both = run_program(RASTERSIM_EXE, "render --quiet --engine both --triangles " + q(tri) + " --out " +
                                                  q(tmp.file("both")));
  ASSERT_EQ(both.code, 0) << both.out;
  // The RTL alone on the first of the triangles: its memory is its
  // buffers' and the frame's, whatever it draws (a third of the time).
  const std::string one = tmp.file("one.tri");
  {
    std::ifstream in(tri);
    std::ofstream out(one);
    std::string line;
    for (int k = 0; k < 2 && std::getline(in, line); ++k) out << line << "\n";
  }
  const Cmd rtl = run_program(RASTERSIM_EXE, "render --quiet --engine rtl --triangles " + q(one) + " --out " +
                                                 q(tmp.file("rtl")));
  ASSERT_EQ(rtl.code, 0) << rtl.out;
  const json b = stats_of(tmp.file("both")), r = stats_of(tmp.file("rtl"));
  EXPECT_TRUE(b["bit_exact"].get<bool>());
  EXPECT_EQ(b["fragments"].get<uint64_t>(), 3 * N * N);
  // The queues: one span's beats on the five streams behind the span FIFO,
  // the spans of the triangles the RTL has taken (a span a row of each of
  // the clipper's pieces, on two streams: at most all of the stream's), a
  // pipeline's worth in flight. Five beats a fragment before.
  const uint64_t queued = b["checker_peak_queued_beats"].get<uint64_t>();
  const uint64_t rows = b["model"]["rows"].get<uint64_t>();
  EXPECT_LE(rows, 3 * 4 * N);
  EXPECT_LE(queued, 5 * N + 2 * rows + 256);
  // The whole process against the RTL alone: the checker's model (its frame
  // buffer and monitor images) and its frame, but nothing that grows with
  // a triangle. (Each of them grew by about 2.4 KB a fragment before: the
  // stream was killed for memory at 24 GB.)
  const double ratio = double(b["peak_rss_bytes"].get<uint64_t>()) / double(r["peak_rss_bytes"].get<uint64_t>());
  EXPECT_LE(ratio, 1.5) << "both " << b["peak_rss_bytes"] << " bytes, rtl " << r["peak_rss_bytes"];
  std::printf("peak memory: both %.0f MiB, rtl %.0f MiB (%.2fx); checker's most queued beats %llu\n",
              b["peak_rss_bytes"].get<double>() / 1048576.0, r["peak_rss_bytes"].get<double>() / 1048576.0, ratio,
              (unsigned long long)queued);
}

}  // namespace
}  // namespace rs::test
