// Unit bench: rs_span against the model rs_span(): every span of every
// triangle (row, [x0, x1], start values, gradients) bit for bit and in order.
// Inputs are the model's rs_setup outputs for valid triangles: random ones and
// the directed stiff cases (huge triangles out to the guard band in a 4096 x
// 4096 viewport give 4096 rows and spans of 4096 pixels; slivers give rows
// with no pixel; horizontal and vertical edges and vertices on pixel centres
// test the top-left rule through the walkers); random input gaps and output
// stalls. Without stalls it walks one row per clock, loading a triangle in the
// clock of the last row of the one before.
#include "bench_common.hpp"

namespace rs::bench {
namespace {

StreamIo<fmt::setup_tri_t, fmt::span_t> span_io() {
  StreamIo<fmt::setup_tri_t, fmt::span_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::setup_tri_t* t) {
    u->span_valid_i = valid;
    if (t) put(u->span_tri_i, fmt::setup_beat_t::from_prim(*t));
  };
  io.in_ready = [](Units& u) { return bool(u->span_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->span_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->span_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::span_beat_t>(u->span_span_o).prim; };
  io.busy = [](Units& u) { return bool(u->span_busy_o); };
  return io;
}

class SpanBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  Units u_;  // one model for every run of the test: the units are empty between runs
  void run(const fmt::cfg_t& cfg, const std::vector<fmt::setup_tri_t>& in, uint64_t min_spans) {
    std::vector<fmt::span_t> want;
    uint64_t rows = 0;
    for (const fmt::setup_tri_t& t : in) rows += rs::rs_span(t, want);
    EXPECT_GE(want.size(), min_spans);
    Units& u = u_;
    StreamIo<fmt::setup_tri_t, fmt::span_t> io = span_io();
    uint64_t row_pulses = 0;
    io.on_clock = [&row_pulses](Units& units, bool, bool) -> std::string {
      row_pulses += units->span_row_o;
      return "";
    };
    RunLog<fmt::span_t> log = run_stream(u, io, in, GetParam(), DropOwner::Newest, want.size());
    expect_same_stream(want, log.out, "rs_span " + std::to_string(cfg.fb_w) + "x" + std::to_string(cfg.fb_h), log.ok);
    ASSERT_TRUE(log.ok);
    EXPECT_EQ(row_pulses, rows) << "row_o pulses against the model's rows walked";
    if (GetParam().none()) {
      // One row per clock: the next triangle is loaded in the clock of the last row of the one
      // before, so only the first load and the end of the run add a clock each.
      EXPECT_LE(log.cycles, rows + 2) << rows << " rows of " << in.size() << " triangles";
    }
  }
};

TEST_P(SpanBench, Viewport4096) {
  const fmt::cfg_t cfg = make_cfg(4096, 4096);
  std::vector<fmt::setup_tri_t> in = span_inputs(cfg, 0x5BA0, 25, 25);
  // The longest spans: 4096 pixels, and the most rows: 4096.
  std::vector<fmt::span_t> spans;
  for (const auto& t : in) rs::rs_span(t, spans);
  bool full_row = false;
  for (const auto& s : spans) full_row = full_row || (s.x0 == 0 && s.x1 == 4095);
  EXPECT_TRUE(full_row) << "no 4096-pixel span among the vectors";
  uint64_t most_rows = 0, rows = 0;
  for (const auto& t : in) {
    std::vector<fmt::span_t> scratch;
    const uint64_t r = rs::rs_span(t, scratch);
    most_rows = std::max(most_rows, r);
    rows += r;
  }
  EXPECT_EQ(most_rows, 4096u) << "no triangle walks every row";
  EXPECT_GT(rows, spans.size()) << "no row without a pixel";
  run(cfg, in, 2000);
}

TEST_P(SpanBench, Viewport640x480) {
  const fmt::cfg_t cfg = make_cfg(640, 480);
  run(cfg, span_inputs(cfg, 0x5BA1, 150, 150), 3000);
}

TEST_P(SpanBench, SmallViewports) {
  const std::pair<int, int> sizes[] = {{1, 1}, {37, 100}, {200, 3}, {64, 64}};
  uint64_t seed = 0x5BA2;
  for (auto [w, h] : sizes) {
    SCOPED_TRACE("viewport " + std::to_string(w) + "x" + std::to_string(h));
    const fmt::cfg_t cfg = make_cfg(w, h);
    run(cfg, span_inputs(cfg, seed++, 80, 80), 1);
  }
}

// Draws: state tokens between the triangles, each with its rows. A token
// leaves in order, unchanged, after every span of the triangle before it;
// the triangles behind it get its rows (start and gradient 0 for a disabled
// row, the others unchanged), bit for bit against the model.
TEST_P(SpanBench, StateTokensBetweenTriangles) {
  const fmt::cfg_t cfg = make_cfg(640, 480);
  Rng rng(0x5BA3);
  const std::vector<fmt::setup_beat_t> in = with_tokens<fmt::setup_beat_t>(span_inputs(cfg, 0x5BA4, 60, 60), rng, 3);
  std::vector<fmt::span_beat_t> want;
  fmt::draw_state_t st = draw_state_reset();
  std::vector<fmt::span_t> spans;
  for (const auto& b : in) {
    if (b.kind == fmt::beat_kind_e::BeatState) {
      st = b.state;
      want.push_back(fmt::span_beat_t::from_state(st));
      continue;
    }
    spans.clear();
    rs::rs_span(b.prim, spans, st);
    for (const auto& s : spans) want.push_back(fmt::span_beat_t::from_prim(s));
  }
  StreamIo<fmt::setup_beat_t, fmt::span_beat_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::setup_beat_t* b) {
    u->span_valid_i = valid;
    if (b) put(u->span_tri_i, *b);
  };
  io.in_ready = [](Units& u) { return bool(u->span_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->span_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->span_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::span_beat_t>(u->span_span_o); };
  io.busy = [](Units& u) { return bool(u->span_busy_o); };
  RunLog<fmt::span_beat_t> log = run_stream(u_, io, in, GetParam(), DropOwner::Newest, want.size());
  expect_same_stream(want, log.out, "rs_span with tokens", log.ok);
  ASSERT_TRUE(log.ok);
}

INSTANTIATE_TEST_SUITE_P(Stalls, SpanBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
