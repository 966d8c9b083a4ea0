// Unit benches of the frame-buffer writers: rs_color_write against the model
// rs_color_write() and rs_clear against rs_clear(), through their write
// ports (address and data of every write, clock by clock), with the memory
// image the writes leave compared with the model's frame buffer.
//
// rs_color_write: random fragments, repeated pixels among them, random gaps
// on the input and random stalls (stall_i): it takes a fragment exactly when
// not stalled, writes it in that clock with its pixel's flag bit as the
// write mask of the colour flag word, and never writes otherwise.
// rs_clear: viewports from 1x1 to 4096x4096: one flag word (a tile of
// CLEAR_TILE_DIM x CLEAR_TILE_DIM pixels) per clock, tile row by tile row,
// done (ready_o) with the last one, exactly ceil(W / DIM) x ceil(H / DIM)
// clocks, nothing outside the viewport's tiles, nothing while no clear is
// requested, a second clear right after the first starts again at tile
// (0, 0), and the clear values kept until the next clear.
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
    f.attr[fmt::ATTR_Z] = rng() & ((uint64_t(1) << fmt::DEPTH_BITS) - 1);
    {
      const uint64_t m = (uint64_t(1) << fmt::COLOR_BITS) - 1;
      set_colour(f, {rng() & m, rng() & m, rng() & m, rng() & m});
    }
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
  const std::vector<fmt::frag_t> frags = random_frags(rng, 3000);
  // Draws with other colour write masks every few hundred fragments (every
  // mask once at least, none and all among them), as state tokens.
  std::vector<fmt::frag_beat_t> in;
  std::vector<fmt::draw_state_t> state_of;  // the draw of each beat
  fmt::draw_state_t st = draw_state_reset();
  for (size_t i = 0; i < frags.size(); ++i) {
    if (i % 150 == 0 && i > 0) {
      st.draw_id = st.draw_id + 1;
      st.color_write = (st.draw_id * 7) % (1u << fmt::COLOR_CHANNELS);
      in.push_back(fmt::frag_beat_t::from_state(st));
      state_of.push_back(st);
    }
    in.push_back(fmt::frag_beat_t::from_prim(frags[i]));
    state_of.push_back(st);
  }
  std::mt19937 stall_rng(plan.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);

  std::map<uint64_t, uint32_t> rtl_mem;    // what the writes leave
  std::map<uint64_t, uint64_t> rtl_flags;  // and in the colour flag words (word * channels + channel), from a clear on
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
    const bool token = in[next].kind == fmt::beat_kind_e::BeatState;
    const uint64_t mask = state_of[next].color_write;
    ASSERT_EQ(bool(u_->cw_ready_o), token || !stall) << "clock " << u_.cycle() << ": a token needs no memory port";
    ASSERT_EQ(bool(u_->cw_wr_en_o), offer && !token && !stall && mask != 0) << "clock " << u_.cycle();
    if (u_->cw_wr_en_o) {
      const fmt::frag_t& f = in[next].prim;
      const size_t a = FrameBuffer::addr(f.x, f.y);
      ASSERT_EQ(uint64_t(u_->cw_wr_addr_o), a) << "beat " << next;
      ASSERT_EQ(uint32_t(u_->cw_wr_data_o), pack_rgba8(f)) << "beat " << next << ": " << f.describe();
      for (size_t c = 0; c < FrameBuffer::CH; ++c) {
        const uint32_t byte = ((mask >> c) & 1) ? (1u << fmt::COLOR_BITS) - 1 : 0;
        ASSERT_EQ((uint32_t(u_->cw_wr_mask_o) >> (c * fmt::COLOR_BITS)) & ((1u << fmt::COLOR_BITS) - 1), byte)
            << "beat " << next << ": channel " << c << "'s byte enable";
        static_assert(fmt::CLEAR_WORD_BITS == 64, "a channel's flag word is two 32-bit words of the port");
        const uint64_t flags = uint64_t(u_->cw_wr_flags_o[2 * c]) | uint64_t(u_->cw_wr_flags_o[2 * c + 1]) << 32;
        ASSERT_EQ(flags, ((mask >> c) & 1) ? uint64_t(1) << FrameBuffer::tile_bit(a) : 0u)
            << "beat " << next << ": channel " << c << ": the pixel's flag bit alone, if enabled";
        if ((mask >> c) & 1) {
          const uint32_t keep = ~(uint32_t((1u << fmt::COLOR_BITS) - 1) << (c * fmt::COLOR_BITS));
          uint32_t& m = rtl_mem[a];
          m = (m & keep) | (uint32_t(u_->cw_wr_data_o) & ~keep);
        }
        rtl_flags[FrameBuffer::tile_word(a) * FrameBuffer::CH + c] |= flags;
      }
    }
    stalled_offers += offer && stall && !token;
    if (offer && (token || !stall)) {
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
  rs_clear(make_cfg(int(uint64_t(1) << fmt::FB_DIM_BITS), int(kRows)), fb);
  for (size_t i = 0; i < in.size(); ++i)
    if (in[i].kind == fmt::beat_kind_e::BeatPrim) rs_color_write(in[i].prim, fb, state_of[i]);
  size_t overwritten = frags.size() - rtl_mem.size();
  for (const auto& [addr, data] : rtl_mem) {
    // The enabled channels of the writes (the others were never written: the model's word has 0 there too).
    ASSERT_EQ(data, fb.color[addr]) << "address " << addr;
  }
  // The flags the writes set, word by word, against the model's after a clear.
  for (size_t w = 0; w < fb.color_flags.size(); ++w) {
    const auto it = rtl_flags.find(w);
    ASSERT_EQ(it == rtl_flags.end() ? 0 : it->second, fb.color_flags[w]) << "colour flag word " << w;
  }
  EXPECT_GT(overwritten, 100u) << "pixels written twice: the later write must win";
  if (plan.out_stall > 0) {
    EXPECT_GT(stalled_offers, 100u) << "the stalls met offered fragments";
  }
  if (plan.none()) {
    EXPECT_EQ(clocks, in.size()) << "one beat a clock";
  }
}

INSTANTIATE_TEST_SUITE_P(Stalls, ColorWriteBench, ::testing::ValuesIn(stall_plans()), plan_name);

// One clear of the viewport in cfg: the flag words written in order, and the clocks it took.
struct ClearRun {
  std::vector<uint64_t> words;
  uint64_t clocks = 0;
};

ClearRun run_clear(Units& u, const fmt::cfg_t& cfg, uint64_t limit) {
  ClearRun r;
  put(u->clr_cfg_i, cfg);
  u->clr_valid_i = 1;
  for (;;) {
    u.settle();
    ++r.clocks;
    EXPECT_TRUE(u->clr_wr_en_o) << "a clear requested writes every clock";
    EXPECT_TRUE(u->clr_busy_o);
    r.words.push_back(u->clr_wr_addr_o);
    const bool done = u->clr_ready_o;
    u.edge();
    if (done || r.clocks > limit) break;
  }
  u->clr_valid_i = 0;
  return r;
}

uint64_t tiles(uint64_t pixels) { return (pixels + fmt::CLEAR_TILE_DIM - 1) / fmt::CLEAR_TILE_DIM; }

// The fast clear: one flag word (a tile) per clock, tile row by tile row,
// done (ready_o) with the last one, exactly ceil(W / DIM) x ceil(H / DIM)
// clocks; the words are exactly those the model's rs_clear zeroes, each
// once, nothing outside the viewport's tiles; nothing while no clear is
// requested; a second clear right after the first starts again at tile
// (0, 0); the clear values of the clear are kept (color_o, depth_o) until
// the next clear, whatever the render state does meanwhile.
TEST(ClearBench, ZeroesTheViewportsTilesOneWordAClock) {
  Units u;
  Rng rng(0xC1EA);
  const std::pair<uint64_t, uint64_t> sizes[] = {{1, 1},   {7, 9},    {8, 8},   {9, 7},     {17, 3},   {160, 120},
                                                 {640, 480}, {4096, 2}, {3, 300}, {1, 57}, {4095, 17}, {4096, 4096}};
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
    const uint64_t want_clocks = tiles(w) * tiles(h);
    // The model's clear over a frame buffer whose flags are all set: exactly
    // the words it zeroed, tile row by tile row, each once.
    FrameBuffer fb(h);
    const uint64_t model_words = rs_clear(cfg, fb);
    EXPECT_EQ(model_words, want_clocks);
    EXPECT_EQ(fb.clear_color, uint32_t(cfg.clear_color));
    EXPECT_EQ(fb.clear_depth, uint32_t(cfg.clear_depth));
    std::vector<uint64_t> want;
    for (uint64_t a = 0; a < fb.depth_flags.size(); ++a) {
      for (size_t c = 0; c < FrameBuffer::CH; ++c) EXPECT_EQ(fb.depth_flags[a], fb.color_flags[a * FrameBuffer::CH + c]);
      if (fb.depth_flags[a] == 0) want.push_back(a);
    }
    // Twice in a row: the second starts at (0, 0) again.
    for (int pass = 0; pass < 2; ++pass) {
      SCOPED_TRACE("clear " + std::to_string(pass + 1));
      const ClearRun r = run_clear(u, cfg, want_clocks + 10);
      ASSERT_EQ(r.clocks, want_clocks) << "one tile a clock, done with the last";
      EXPECT_EQ(r.words, want);
      u.settle();
      EXPECT_EQ(uint32_t(u->clr_color_o), uint32_t(cfg.clear_color));
      EXPECT_EQ(uint32_t(u->clr_depth_o), uint32_t(cfg.clear_depth));
    }
    // Another render state without a clear: the kept clear values stay.
    fmt::cfg_t other = cfg;
    other.clear_color = ~cfg.clear_color & 0xFFFFFFFFu;
    other.clear_depth = ~cfg.clear_depth & ((uint64_t(1) << fmt::DEPTH_BITS) - 1);
    put(u->clr_cfg_i, other);
    for (int i = 0; i < 3; ++i) {
      u.settle();
      EXPECT_EQ(uint32_t(u->clr_color_o), uint32_t(cfg.clear_color));
      EXPECT_EQ(uint32_t(u->clr_depth_o), uint32_t(cfg.clear_depth));
      u.edge();
    }
  }
}

}  // namespace
}  // namespace rs::bench
