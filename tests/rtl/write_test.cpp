// Unit benches of the frame-buffer writers: rs_color_write against the model
// rs_color_write() and rs_clear against rs_clear(), through their write
// ports (address and data of every write, clock by clock), with the memory
// image the writes leave compared with the model's frame buffer.
//
// rs_color_write: random fragments, repeated pixels among them, random gaps
// on the input and random stalls (stall_i): it takes a fragment exactly when
// not stalled, writes it in that clock, and never writes otherwise.
// rs_clear: viewports from 1x1 to 4096 wide: one pixel per clock row by row,
// done (ready_o) with the last one, exactly W * H clocks, nothing outside
// the viewport, nothing while no clear is requested, and a second clear
// right after the first starts again at pixel (0, 0).
#include "bench_common.hpp"

#include <map>
#include <set>

namespace rs::bench {
namespace {

constexpr uint64_t kRows = 64;  // the fragments' rows: a small model frame buffer

std::vector<fmt::frag_t> random_frags(Rng& rng, size_t n) {
  std::vector<fmt::frag_t> v;
  std::uniform_int_distribution<uint64_t> X(0, (uint64_t(1) << fmt::FB_DIM_BITS) - 1), Y(0, kRows - 1);
  for (size_t i = 0; i < n; ++i) {
    fmt::frag_t f;
    if (i > 0 && rng() % 5 == 0) {  // the same pixel again: the later write wins
      f = v[rng() % v.size()];
    } else {
      f.x = rng() % 4 == 0 ? (rng() % 2 ? 0 : X.max()) : X(rng);
      f.y = Y(rng);
    }
    f.tri_id = rng() & ((uint64_t(1) << fmt::TRI_ID_BITS) - 1);
    f.z = rng() & ((uint64_t(1) << fmt::DEPTH_BITS) - 1);
    for (auto& c : f.rgba) c = rng() & ((uint64_t(1) << fmt::COLOR_BITS) - 1);
    v.push_back(f);
  }
  return v;
}

class ColorWriteBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  Units u_;
};

TEST_P(ColorWriteBench, WritesEveryFragmentWhenNotStalled) {
  const StallPlan& plan = GetParam();
  Rng rng(0xC0102);
  const std::vector<fmt::frag_t> in = random_frags(rng, 3000);
  std::mt19937 stall_rng(plan.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);

  std::map<uint64_t, uint32_t> rtl_mem;  // what the writes leave
  size_t next = 0, stalled_offers = 0;
  bool offer = false;
  uint64_t clocks = 0;
  while (next < in.size()) {
    ASSERT_LT(++clocks, 100000u) << "stuck at fragment " << next;
    if (!offer) offer = !(plan.in_gap > 0 && u01(stall_rng) < plan.in_gap);
    const bool stall = plan.out_stall > 0 && u01(stall_rng) < plan.out_stall;
    u_->cw_valid_i = offer;
    u_->cw_stall_i = stall;
    put(u_->cw_frag_i, in[next]);
    u_.settle();
    ASSERT_EQ(bool(u_->cw_ready_o), !stall) << "clock " << u_.cycle();
    ASSERT_EQ(bool(u_->cw_wr_en_o), offer && !stall) << "clock " << u_.cycle();
    if (u_->cw_wr_en_o) {
      const fmt::frag_t& f = in[next];
      ASSERT_EQ(uint64_t(u_->cw_wr_addr_o), FrameBuffer::addr(f.x, f.y)) << "fragment " << next;
      ASSERT_EQ(uint32_t(u_->cw_wr_data_o), pack_rgba8(f)) << "fragment " << next << ": " << f.describe();
      rtl_mem[u_->cw_wr_addr_o] = u_->cw_wr_data_o;
    }
    stalled_offers += offer && stall;
    if (offer && !stall) {
      ++next;
      offer = false;
    }
    u_.edge();
  }
  u_->cw_valid_i = 0;
  u_->cw_stall_i = 0;
  u_.settle();
  EXPECT_FALSE(u_->cw_wr_en_o);

  FrameBuffer fb(kRows);
  for (const fmt::frag_t& f : in) rs_color_write(f, fb);
  size_t overwritten = in.size() - rtl_mem.size();
  for (const auto& [addr, data] : rtl_mem) ASSERT_EQ(data, fb.color[addr]) << "address " << addr;
  EXPECT_GT(overwritten, 100u) << "pixels written twice: the later write must win";
  if (plan.out_stall > 0) {
    EXPECT_GT(stalled_offers, 100u) << "the stalls met offered fragments";
  }
  if (plan.none()) {
    EXPECT_EQ(clocks, in.size()) << "one fragment a clock";
  }
}

INSTANTIATE_TEST_SUITE_P(Stalls, ColorWriteBench, ::testing::ValuesIn(stall_plans()), plan_name);

// One clear of the viewport in cfg: the addresses written in order, and the clocks it took.
struct ClearRun {
  std::vector<uint64_t> addrs;
  uint64_t clocks = 0;
};

ClearRun run_clear(Units& u, const fmt::cfg_t& cfg) {
  ClearRun r;
  put(u->clr_cfg_i, cfg);
  u->clr_valid_i = 1;
  for (;;) {
    u.settle();
    ++r.clocks;
    EXPECT_TRUE(u->clr_wr_en_o) << "a clear requested writes every clock";
    EXPECT_TRUE(u->clr_busy_o);
    EXPECT_EQ(uint32_t(u->clr_color_o), uint32_t(cfg.clear_color));
    EXPECT_EQ(uint32_t(u->clr_depth_o), uint32_t(cfg.clear_depth));
    r.addrs.push_back(u->clr_wr_addr_o);
    const bool done = u->clr_ready_o;
    u.edge();
    if (done || r.clocks > cfg.fb_w * cfg.fb_h + 10) break;
  }
  u->clr_valid_i = 0;
  return r;
}

TEST(ClearBench, FillsTheViewportOnePixelAClock) {
  Units u;
  Rng rng(0xC1EA);
  const std::pair<uint64_t, uint64_t> sizes[] = {{1, 1}, {17, 3}, {160, 120}, {4096, 2}, {3, 300}, {1, 57}};
  for (auto [w, h] : sizes) {
    SCOPED_TRACE("viewport " + std::to_string(w) + "x" + std::to_string(h));
    fmt::cfg_t cfg = make_cfg(int(w), int(h));
    cfg.clear_color = rng() & ((uint64_t(1) << (4 * fmt::COLOR_BITS)) - 1);  // RGBA
    cfg.clear_depth = rng() & ((uint64_t(1) << fmt::DEPTH_BITS) - 1);
    // Idle clocks first: no clear requested, nothing written.
    put(u->clr_cfg_i, cfg);
    for (int i = 0; i < 5; ++i) {
      u.settle();
      ASSERT_FALSE(u->clr_wr_en_o);
      ASSERT_FALSE(u->clr_busy_o);
      u.edge();
    }
    // Twice in a row: the second starts at (0, 0) again.
    for (int pass = 0; pass < 2; ++pass) {
      SCOPED_TRACE("clear " + std::to_string(pass + 1));
      const ClearRun r = run_clear(u, cfg);
      ASSERT_EQ(r.clocks, w * h) << "one pixel a clock, done with the last";
      // The model's clear over a frame buffer of sentinels: exactly the
      // addresses it changed, row by row, each once.
      FrameBuffer fb(h);
      std::fill(fb.color.begin(), fb.color.end(), ~uint32_t(cfg.clear_color));
      std::fill(fb.depth.begin(), fb.depth.end(), ~uint32_t(cfg.clear_depth));
      rs_clear(cfg, fb);
      std::vector<uint64_t> want;
      for (uint64_t a = 0; a < fb.color.size(); ++a)
        if (fb.color[a] == uint32_t(cfg.clear_color)) {
          EXPECT_EQ(fb.depth[a], uint32_t(cfg.clear_depth));
          want.push_back(a);
        }
      EXPECT_EQ(r.addrs, want);
    }
  }
}

}  // namespace
}  // namespace rs::bench
