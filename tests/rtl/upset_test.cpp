// The assertions inside the units fire on the state they guard against, and only then.
//
// The verilated rs_upset_top holds the units whose assertions watch their own registers
// (rs_fifo, rs_stream_reg, rs_span, rs_interp, rs_clipper, rs_divider, rs_qdiv, rs_clear,
// rs_depth, rs_rop, rs_tex_addr). Each test drives one unit with a few legal beats twice: once as they are, which
// must pass without a message, and once with an upset (rs_upset_top writes a wrong value into
// one of the unit's registers between two edges), after which the unit's assertion must fire
// with its message. rs_depth's clear over a fragment is an input no upset is needed for. The
// context does not abort on an error (fatalOnError(false)): a failing assertion is counted and
// its message printed on stdout.
#include <gtest/gtest.h>
#include <verilated.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "Vrs_upset.h"
#include "../../sim/harness/ports.hpp"
#include "rs_formats.hpp"

namespace rs::bench {
namespace {

using port::put;

class Upset {
 public:
  Upset() {
    ctx_ = std::make_unique<VerilatedContext>();
    ctx_->fatalOnError(false);
    top_ = std::make_unique<Vrs_upset>(ctx_.get(), "TOP");
    top_->clk_i = 0;
    top_->rst_ni = 0;
    top_->eval();
    tick(3);
    top_->rst_ni = 1;
    top_->eval();
  }
  ~Upset() {
    // Verilator 5.006 unregisters a model's scopes from the thread's current context.
    Verilated::threadContextp(ctx_.get());
    top_->final();
    top_.reset();
  }
  Upset(const Upset&) = delete;
  Upset& operator=(const Upset&) = delete;

  Vrs_upset* operator->() { return top_.get(); }
  // Clocks with the inputs as they are: each a rising edge (the units' flops, the assertions)
  // and a falling one (rs_upset_top's upsets), after which the outputs are settled.
  void tick(int n = 1) {
    for (int i = 0; i < n; ++i) {
      top_->clk_i = 1;
      top_->eval();
      top_->clk_i = 0;
      top_->eval();
    }
  }
  // Inputs changed: their outputs settled, without a clock.
  void settle() { top_->eval(); }
  int errors() const { return ctx_->errorCount(); }

 private:
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Vrs_upset> top_;
};

// Offers a beat on a unit's input until the unit takes it (at most 100 clocks).
template <typename Set, typename Ready>
void send(Upset& u, Set&& set, Ready&& ready) {
  set(true);
  u.settle();
  for (int i = 0; i < 100 && !ready(); ++i) u.tick();
  ASSERT_TRUE(ready()) << "the unit never took the beat";
  u.tick();
  set(false);
  u.settle();
}

// Runs the stimulus on a fresh model, without and then with the upset, and checks that the
// assertion fires only with it, printing `message`: "INSTANCE: TEXT", the unit's instance in
// rs_upset_top (the assertion's block may add a level below it) and the assertion's text.
void expect_trip(const std::function<void(Upset&, bool upset)>& stimulus, const std::string& message) {
  const size_t colon = message.find(": ");
  const std::string where = "Assertion failed in TOP.rs_upset_top." + message.substr(0, colon);
  const std::string text = message.substr(colon + 2);
  for (const bool upset : {false, true}) {
    SCOPED_TRACE(upset ? "with the upset" : "without the upset");
    int errors = 0;
    ::testing::internal::CaptureStdout();
    {
      Upset u;
      stimulus(u, upset);
      errors = u.errors();
    }
    const std::string out = ::testing::internal::GetCapturedStdout();
    if (upset) {
      EXPECT_GT(errors, 0) << "no assertion fired";
      const size_t at = out.find(where);
      EXPECT_NE(at, std::string::npos) << "expected \"" << where << "\" in:\n" << out;
      EXPECT_NE(out.find(text, at == std::string::npos ? 0 : at), std::string::npos)
          << "expected \"" << text << "\" in:\n" << out;
    } else {
      EXPECT_EQ(errors, 0) << out;
    }
  }
}

TEST(UnitAssertions, FifoCountAndPointersApart) {
  expect_trip(
      [](Upset& u, bool upset) {
        u->fifo_ready_i = 0;
        for (uint32_t d = 1; d <= 2; ++d) {
          send(u, [&](bool v) { u->fifo_valid_i = v; u->fifo_data_i = d; }, [&] { return u->fifo_ready_o != 0; });
        }
        u->upset_fifo_i = upset;
        u.tick();
        u->upset_fifo_i = 0;
        u->fifo_ready_i = 1;
        u.tick(4);
      },
      "u_fifo: rs_fifo: 2 beats counted between read pointer 0 and write pointer 3");
}

TEST(UnitAssertions, StreamRegisterDropsAWaitingBeat) {
  expect_trip(
      [](Upset& u, bool upset) {
        u->sreg_ready_i = 0;
        send(u, [&](bool v) { u->sreg_valid_i = v; u->sreg_data_i = 0x5a5a; }, [&] { return u->sreg_ready_o != 0; });
        u.tick();  // the beat waits a clock: compared from now on
        u->upset_sreg_i = upset;
        u.tick();
        u->upset_sreg_i = 0;
        u.tick(2);
        u->sreg_ready_i = 1;
        u.tick(2);
      },
      "u_sreg: rs_stream_reg: a waiting beat was dropped or replaced");
}

// A box of 41 rows and 11 columns whose walkers step their remainders by 1 of 4 a row.
fmt::setup_tri_t walked_box() {
  fmt::setup_tri_t t{};
  t.tri_id = 7;
  t.x0 = 0;
  t.x1 = 10;
  t.y0 = 0;
  t.y1 = 40;
  t.edges[0] = {.kind = fmt::edge_kind_e::EdgeLo, .div = 4, .q = 0, .r = 0, .dq = 0, .dr = 1};
  t.edges[1] = {.kind = fmt::edge_kind_e::EdgeHi, .div = 4, .q = 10, .r = 0, .dq = 0, .dr = 1};
  t.edges[2] = {.kind = fmt::edge_kind_e::EdgeRow, .div = 0, .q = 0, .r = 0, .dq = 0, .dr = 0};
  return t;
}

TEST(UnitAssertions, SpanWalkerRemainderReachesItsDivisor) {
  expect_trip(
      [](Upset& u, bool upset) {
        u->span_ready_i = 1;
        const auto beat = fmt::setup_beat_t::from_prim(walked_box());
        send(u, [&](bool v) { u->span_valid_i = v; put(u->span_beat_i, beat); }, [&] { return u->span_ready_o != 0; });
        u.tick(3);
        u->upset_span_i = upset;
        u.tick();
        u->upset_span_i = 0;
        u.tick(60);
      },
      "u_span: rs_span: triangle 7 row 4: edge 0's remainder 4 or step 1 is not below its divisor 4");
}

TEST(UnitAssertions, InterpolatorCounterPastTheSpan) {
  expect_trip(
      [](Upset& u, bool upset) {
        u->interp_ready_i = 1;
        fmt::span_t s{};
        s.tri_id = 9;
        s.y = 3;
        s.x0 = 0;
        s.x1 = 20;
        const auto beat = fmt::span_beat_t::from_prim(s);
        send(u, [&](bool v) { u->interp_valid_i = v; put(u->interp_beat_i, beat); },
             [&] { return u->interp_ready_o != 0; });
        u.tick(2);
        u->upset_interp_i = upset;
        u.tick();
        u->upset_interp_i = 0;
        u.tick(30);
      },
      "u_interp: rs_interp: triangle 9 row 3: the X counter 21 is past the span's end 20");
}

// A triangle with one vertex in front of the near plane (z < -w): clipped to a quad.
fmt::clip_beat_t near_crossing() {
  constexpr int64_t one = int64_t(1) << fmt::CLIP_FRAC_BITS;
  fmt::clip_tri_t t{};
  t.tri_id = 5;
  t.v[0].x = 0;
  t.v[0].y = 0;
  t.v[0].z = 0;
  t.v[0].w = one;
  t.v[1].x = one / 2;
  t.v[1].y = 0;
  t.v[1].z = 0;
  t.v[1].w = one;
  t.v[2].x = 0;
  t.v[2].y = one / 2;
  t.v[2].z = -3 * one;
  t.v[2].w = one;
  return fmt::clip_beat_t::from_prim(t);
}

void clip_one(Upset& u, bool upset_m, bool upset_w) {
  u->clip_ready_i = 1;
  const auto beat = near_crossing();
  u->upset_clip_m_i = upset_m;
  u->upset_clip_w_i = upset_w;
  send(u, [&](bool v) { u->clip_valid_i = v; put(u->clip_beat_i, beat); }, [&] { return u->clip_ready_o != 0; });
  u.tick(200);
  u->upset_clip_m_i = 0;
  u->upset_clip_w_i = 0;
}

TEST(UnitAssertions, ClipperPolygonPastItsVertices) {
  expect_trip([](Upset& u, bool upset) { clip_one(u, upset, false); },
              std::string("u_clipper: rs_clipper: triangle 5, plane 1: the polygon grows past ") +
                  std::to_string(fmt::CLIP_MAX_VERTS) + " vertices");
}

TEST(UnitAssertions, ClipperVertexOutBehindTheWPlane) {
  expect_trip([](Upset& u, bool upset) { clip_one(u, false, upset); },
              std::string("u_clipper: rs_clipper: triangle 5 leaves with vertex 0 at w = 0, below ") +
                  std::to_string(fmt::CLIP_W_MIN));
}

TEST(UnitAssertions, DividerRemainderAtTheDivisor) {
  expect_trip(
      [](Upset& u, bool upset) {
        u->div_ready_i = 1;
        send(u, [&](bool v) { u->div_valid_i = v; u->div_num_i = 100000; u->div_den_i = 7; },
             [&] { return u->div_ready_o != 0; });
        u->upset_div_i = upset;
        u.tick();
        u->upset_div_i = 0;
        u.tick(20);
      },
      "u_div: rs_divider: partial remainder 7 is not below the divisor 7");
}

TEST(UnitAssertions, PipelinedDividerEstimateOffByMoreThanOne) {
  expect_trip(
      [](Upset& u, bool upset) {
        u->qd_ready_i = 1;
        u->upset_qd_i = upset;  // at every falling edge: whatever reaches the correction step
        send(u, [&](bool v) { u->qd_valid_i = v; u->qd_num_i = 100000; u->qd_den_i = 7; },
             [&] { return u->qd_ready_o != 0; });
        u.tick(20);
        u->upset_qd_i = 0;
      },
      "u_qdiv: rs_qdiv: dividend 0: the estimate's remainder 14 is not in [-7, 2 x 7)");
}

TEST(UnitAssertions, ClearPastTheViewportsTiles) {
  expect_trip(
      [](Upset& u, bool upset) {
        fmt::cfg_t c{};
        c.fb_w = 64;  // 8 x 2 tiles
        c.fb_h = 16;
        put(u->clr_cfg_i, c);
        u->clr_valid_i = 1;
        u.tick(3);
        u->upset_clr_i = upset;
        u.tick();
        u->upset_clr_i = 0;
        for (int i = 0; i < 40 && !u->clr_ready_o; ++i) u.tick();
        u->clr_valid_i = 0;
        u.tick();
      },
      "u_clear: rs_clear: tile (8, 0) is outside the viewport's last tile (7, 1)");
}

TEST(UnitAssertions, DepthClearOverAFragment) {
  expect_trip(
      [](Upset& u, bool clear_over) {
        fmt::frag_t f{};
        f.x = 1;
        f.y = 1;
        const auto beat = fmt::frag_beat_t::from_prim(f);
        u->depth_ready_i = 0;  // the fragment stays in the second stage
        send(u, [&](bool v) { u->depth_valid_i = v; put(u->depth_beat_i, beat); },
             [&] { return u->depth_ready_o != 0; });
        if (!clear_over) {  // the legal order: the fragment leaves, then the clear
          u->depth_ready_i = 1;
          u.tick(2);
        }
        u->depth_flush_i = 1;
        u.tick();
        u->depth_flush_i = 0;
        u->depth_ready_i = 1;
        u.tick(3);
      },
      "u_depth: rs_depth: a clear overlaps a fragment in the depth test");
}

// A draw that blends, then fragments at pixel (5, 5): the second waits on the first's write.
void blend_twice(Upset& u, bool upset_live, bool upset_addr) {
  u->rop_ready_i = 1;
  fmt::draw_state_t st = fmt::DRAW_STATE_RESET;
  st.blend.en = 1;
  const auto token = fmt::frag_beat_t::from_state(st);
  send(u, [&](bool v) { u->rop_valid_i = v; put(u->rop_beat_i, token); }, [&] { return u->rop_ready_o != 0; });
  fmt::frag_t f{};
  f.tri_id = 2;
  f.x = 5;
  f.y = 5;
  const auto beat = fmt::frag_beat_t::from_prim(f);
  u->upset_rop_live_i = upset_live;  // at the edge after the first is taken
  u->upset_rop_addr_i = upset_addr;
  send(u, [&](bool v) { u->rop_valid_i = v; put(u->rop_beat_i, beat); }, [&] { return u->rop_ready_o != 0; });
  u->upset_rop_live_i = 0;
  u->upset_rop_addr_i = 0;
  send(u, [&](bool v) { u->rop_valid_i = v; put(u->rop_beat_i, beat); }, [&] { return u->rop_ready_o != 0; });
  u.tick(8);
}

TEST(UnitAssertions, RopTableLosesAFragmentInFlight) {
  expect_trip([](Upset& u, bool upset) { blend_twice(u, upset, false); },
              "u_rop: rs_rop: live slots 0000 of the in-flight table are not one run from 0 to 1");
}

TEST(UnitAssertions, RopReadsAPixelWhoseWriteIsPending) {
  expect_trip([](Upset& u, bool upset) { blend_twice(u, false, upset); },
              "u_rop: rs_rop: pixel (5, 5) read while a write of it is pending");
}

TEST(UnitAssertions, TexelWordOutsideItsLevel) {
  expect_trip(
      [](Upset& u, bool upset) {
        fmt::tex_desc_t d{};
        d.base = 64;
        d.log2_w = 2;  // 4 x 4 texels: 4 words a bank, [64, 68)
        d.log2_h = 2;
        d.levels = 1;
        u->tex_desc_wr_en_i = 1;
        u->tex_desc_wr_idx_i = 0;
        put(u->tex_desc_wr_i, d);
        u.tick();
        u->tex_desc_wr_en_i = 0;
        fmt::tex_req_t r{};
        r.sampler.filter = fmt::tex_filter_e::TexBilinear;  // a footprint in all four banks
        r.sampler.tex = 0;
        r.coord.u = int64_t(1) << (fmt::TEX_COORD_FRAC_BITS - 1);
        r.coord.v = int64_t(1) << (fmt::TEX_COORD_FRAC_BITS - 1);
        u->tex_ready_i = 0;  // the footprint stays offered
        send(u, [&](bool v) { u->tex_valid_i = v; put(u->tex_req_i, r); }, [&] { return u->tex_ready_o != 0; });
        u->upset_tex_i = upset;
        u.tick();
        u->upset_tex_i = 0;
        u->tex_ready_i = 1;
        u.tick(3);
      },
      "u_tex: rs_tex_addr: bank 0 reads word 68, outside its level's [64, 68)");
}

}  // namespace
}  // namespace rs::bench
