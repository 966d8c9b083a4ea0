// Unit bench: rs_interp against the model rs_interp(): every fragment of every
// span (x, y, every attribute rounded and clamped) bit for bit and in order.
// Inputs: the model's rs_span outputs for random triangles, directed spans
// (4096 pixels long, single pixels at the far corner, rounding ties, clamping
// below 0 and above full scale, 48-bit wrap of the accumulators) and random
// spans with any start and gradient; random input gaps and output stalls.
// Without stalls, one fragment per clock and no clock lost between spans.
#include "bench_common.hpp"

namespace rs::bench {
namespace {

constexpr int64_t kHalf = int64_t(1) << (fmt::ATTR_FRAC_BITS - 1);
constexpr int64_t kAttrMax = (int64_t(1) << (fmt::ATTR_BITS - 1)) - 1;
constexpr int64_t kLsb = int64_t(1) << fmt::ATTR_FRAC_BITS;  // one output LSB in plane units
constexpr int64_t kLast = fmt::MAX_FB_DIM - 1;               // the last pixel of a row or column
constexpr int kColor = int(fmt::COLOR_BITS);                 // a colour row's UNORM bits
constexpr int64_t kColorMax = (int64_t(1) << kColor) - 1;

StreamIo<fmt::span_t, fmt::frag_t> interp_io() {
  StreamIo<fmt::span_t, fmt::frag_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::span_t* s) {
    u->interp_valid_i = valid;
    if (s) put(u->interp_span_i, fmt::span_beat_t::from_prim(*s));
  };
  io.in_ready = [](Units& u) { return bool(u->interp_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->interp_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->interp_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::interp_beat_t>(u->interp_frag_o).prim.frag; };
  io.busy = [](Units& u) { return bool(u->interp_busy_o); };
  return io;
}

// A span with start and gradient {Z, R, G, B, A}; every other row of the
// attribute table gets the values of R, G, B, A in turn.
fmt::span_t span(uint64_t id, uint64_t y, uint64_t x0, uint64_t x1, std::array<int64_t, 5> start,
                 std::array<int64_t, 5> grad) {
  fmt::span_t s;
  s.tri_id = id;
  s.y = y;
  s.x0 = x0;
  s.x1 = x1;
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
    s.start[k] = start[1 + k % 4];
    s.grad[k] = grad[1 + k % 4];
  }
  s.start[fmt::ATTR_Z] = start[0];
  s.grad[fmt::ATTR_Z] = grad[0];
  for (size_t c = 0; c < 4; ++c) {
    s.start[COLOR_ROWS[c]] = start[1 + c];
    s.grad[COLOR_ROWS[c]] = grad[1 + c];
  }
  return s;
}

std::vector<fmt::span_t> directed() {
  std::vector<fmt::span_t> v;
  const int64_t zfull = ((int64_t(1) << fmt::DEPTH_BITS) - 1) << fmt::ATTR_FRAC_BITS;
  const int64_t cfull = ((int64_t(1) << fmt::COLOR_BITS) - 1) << fmt::ATTR_FRAC_BITS;
  // 4096 pixels, ramps up and down over the full range, and ramps that overshoot both ends.
  v.push_back(span(1, 0, 0, kLast, {0, 0, cfull, 0, cfull}, {zfull / kLast, cfull / kLast, -cfull / kLast, 17, 0}));
  v.push_back(span(2, kLast, 0, kLast, {zfull, cfull, 0, cfull / 2, 0},
                   {-zfull / kLast, -cfull / kLast, cfull / kLast, 0, 1}));
  v.push_back(span(3, 17, 0, kLast, {-zfull, -cfull, -1, -kHalf - 1, 2 * cfull},
                   {2 * zfull / kLast, 2 * cfull / kLast, 1, 1, -cfull / 1000}));
  // Single pixels at the corners and the far corner.
  v.push_back(span(0xFFFFFFFFu, kLast, kLast, kLast, {zfull, cfull, cfull, cfull, cfull}, {1, 1, 1, 1, 1}));
  v.push_back(span(5, 0, 0, 0, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}));
  v.push_back(span(6, kLast, 0, 0, {kHalf, kHalf - 1, -kHalf, -kHalf - 1, kHalf}, {0, 0, 0, 0, 0}));
  // Rounding ties: v = k + 1/2 rounds up, k + 1/2 - 2^-16 down; at and beyond full scale.
  for (int64_t k : {int64_t(0), int64_t(1), int64_t(254), int64_t(255), int64_t(256)}) {
    const int64_t tie = k * kLsb + kHalf;
    v.push_back(span(10 + uint64_t(k), 7, 100, 103, {(k << 24) + kHalf, tie, tie - 1, tie + 1, tie},
                     {kLsb, -1, 1, 0, -kLsb}));
  }
  v.push_back(span(20, 9, 10, 12, {zfull + kHalf - 1, cfull + kHalf - 1, cfull + kHalf, 0, 0},
                   {1, 1, -1, -kHalf, -kHalf + 1}));
  // The ATTR_BITS accumulators wrap, in the model as in the RTL.
  v.push_back(span(21, 3, 1000, 1063, {kAttrMax - 5, -kAttrMax, kAttrMax, 0, -kAttrMax},
                   {1, -1, kAttrMax, -kAttrMax, kAttrMax / 3}));
  // Back-to-back one-pixel and two-pixel spans (the next span loads as the last fragment leaves).
  for (uint64_t i = 0; i < 20; ++i)
    v.push_back(span(30 + i, i, 2 * i, 2 * i + (i % 2), {int64_t(i) << 20, 0, 0, 0, 0}, {1, 2, 3, 4, 5}));
  return v;
}

std::vector<fmt::span_t> random_spans(Rng& rng, int n) {
  std::vector<fmt::span_t> v;
  auto s48 = [&]() { return fmt::sign_extend(rng(), fmt::ATTR_BITS); };
  for (int i = 0; i < n; ++i) {
    fmt::span_t s;
    s.tri_id = rng() & 0xFFFFFFFFu;
    s.y = rng() % uint64_t(fmt::MAX_FB_DIM);
    s.x0 = rng() % uint64_t(fmt::MAX_FB_DIM);
    const uint64_t len = rng() % 8 == 0 ? rng() % 600 : rng() % 24;
    s.x1 = std::min<uint64_t>(uint64_t(kLast), s.x0 + len);
    for (auto& b : s.tex_b) b = s48();  // passed on, in a draw that textures
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
      switch (rng() % 4) {
        case 0:  // anything
          s.start[k] = std::clamp(s48(), -kAttrMax, kAttrMax);
          s.grad[k] = s48();
          break;
        case 1:  // small gradients around the UNORM range
          s.start[k] = int64_t(rng() % (uint64_t(1) << 41)) - (int64_t(1) << 36);
          s.grad[k] = int64_t(rng() % (1 << 20)) - (1 << 19);
          break;
        default:  // within range, as a triangle gives
          s.start[k] = int64_t(rng() % (uint64_t(1) << (fmt::ATTR_OUT_BITS[k] + fmt::ATTR_FRAC_BITS)));
          s.grad[k] = int64_t(rng() % uint64_t(kLsb)) - kHalf;
          break;
      }
    }
    v.push_back(s);
  }
  return v;
}

class InterpBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  Units u_;  // one model for every run of the test: the units are empty between runs
  void run(const std::vector<fmt::span_t>& in, const std::string& what) {
    std::vector<fmt::frag_t> want;
    for (const fmt::span_t& s : in) rs::rs_interp(s, want);
    Units& u = u_;
    RunLog<fmt::frag_t> log = run_stream(u, interp_io(), in, GetParam(), DropOwner::Newest, want.size());
    expect_same_stream(want, log.out, what, log.ok);
    ASSERT_TRUE(log.ok);
    if (GetParam().none() && !log.out_cycle.empty()) {
      // One fragment per clock from the first to the last: no clock lost between spans.
      const uint64_t first = log.out_cycle.front();
      for (size_t i = 0; i < log.out_cycle.size(); ++i)
        ASSERT_EQ(log.out_cycle[i], first + i) << "fragment " << i << " of " << log.out_cycle.size();
    }
  }
};

TEST_P(InterpBench, Directed) { run(directed(), "rs_interp directed"); }

// Draws: state tokens between the spans, each with its rows. A token is
// taken as the last fragment of the span before it leaves and leaves in
// order, unchanged; the spans behind it get its rows (0 for a disabled row,
// the others unchanged), bit for bit against the model.
TEST_P(InterpBench, StateTokensBetweenSpans) {
  Rng rng(0x1A7E);
  std::vector<fmt::span_t> spans = directed();
  const std::vector<fmt::span_t> more = random_spans(rng, 300);
  spans.insert(spans.end(), more.begin(), more.end());
  const std::vector<fmt::span_beat_t> in = with_tokens<fmt::span_beat_t>(spans, rng, 4);
  std::vector<fmt::interp_beat_t> want;
  fmt::draw_state_t st = draw_state_reset();
  std::vector<fmt::interp_frag_t> frags;
  for (const auto& b : in) {
    if (b.kind == fmt::beat_kind_e::BeatState) {
      st = b.state;
      want.push_back(fmt::interp_beat_t::from_state(st));
      continue;
    }
    frags.clear();
    rs::rs_interp(b.prim, frags, st);  // with the texture planes where the draw textures
    for (const auto& f : frags) want.push_back(fmt::interp_beat_t::from_prim(f));
  }
  StreamIo<fmt::span_beat_t, fmt::interp_beat_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::span_beat_t* b) {
    u->interp_valid_i = valid;
    if (b) put(u->interp_span_i, *b);
  };
  io.in_ready = [](Units& u) { return bool(u->interp_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->interp_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->interp_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::interp_beat_t>(u->interp_frag_o); };
  io.busy = [](Units& u) { return bool(u->interp_busy_o); };
  Units u;
  RunLog<fmt::interp_beat_t> log = run_stream(u, io, in, GetParam(), DropOwner::Newest, want.size());
  expect_same_stream(want, log.out, "rs_interp with tokens", log.ok);
  ASSERT_TRUE(log.ok);
  if (GetParam().none()) {
    // One beat a clock from the first to the last, a token's included: no clock lost around a token.
    ASSERT_EQ(log.out_cycle.size(), want.size());
    for (size_t i = 0; i < log.out_cycle.size(); ++i)
      ASSERT_EQ(log.out_cycle[i], log.out_cycle.front() + i) << "beat " << i << " of " << log.out_cycle.size();
  }
}

TEST_P(InterpBench, RandomSpans) {
  Rng rng(0x1E7E);
  run(random_spans(rng, 1500), "rs_interp random spans");
}

TEST_P(InterpBench, TriangleSpans) {
  // The spans of random triangles in a small viewport, as rs_span gives them.
  const fmt::cfg_t cfg = make_cfg(96, 80);
  std::vector<fmt::span_t> spans;
  for (const fmt::setup_tri_t& t : span_inputs(cfg, 0x1E7F, 150, 150)) rs::rs_span(t, spans);
  EXPECT_GT(spans.size(), 2000u);
  run(spans, "rs_interp triangle spans");
}

// The model's output rounding at hand-computed values.
TEST(InterpModel, Rounding) {
  EXPECT_EQ(rs::rs_interp_to_unorm(kHalf, kColor), 1u);
  EXPECT_EQ(rs::rs_interp_to_unorm(kHalf - 1, kColor), 0u);
  EXPECT_EQ(rs::rs_interp_to_unorm(-kHalf, kColor), 0u);
  EXPECT_EQ(rs::rs_interp_to_unorm(-kHalf - 1, kColor), 0u);
  EXPECT_EQ(rs::rs_interp_to_unorm(kColorMax * kLsb + kHalf - 1, kColor), uint32_t(kColorMax));
  EXPECT_EQ(rs::rs_interp_to_unorm(kColorMax * kLsb + kHalf, kColor), uint32_t(kColorMax));  // 256 clamps
  EXPECT_EQ(rs::rs_interp_to_unorm(kAttrMax, fmt::DEPTH_BITS), (uint64_t(1) << fmt::DEPTH_BITS) - 1);
  EXPECT_EQ(rs::rs_interp_to_unorm(-kAttrMax, fmt::DEPTH_BITS), 0u);
}

INSTANTIATE_TEST_SUITE_P(Stalls, InterpBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
