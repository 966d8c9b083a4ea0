// Blending through the whole core (rs_rop between rs_depth and
// rs_color_write): the transparency scene RTL against the model beat for beat
// at every boundary, with and without stalls; every blend factor over written
// and cleared pixels against the exact rational result; fragments of one pixel
// back to back blend in stream order (the read-modify-write interlock), the
// same whether the triangles are one draw or several; a draw that does not
// blend costs no cycle and no destination read, and one that blends without
// conflicts goes through at one fragment a clock.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core_sim.hpp"
#include "frames_common.hpp"
#include "host/scenes.hpp"
#include "stage_checker.hpp"

namespace rs::test {
namespace {

using fmt::blend_factor_e;

// A rectangle of pixels [x0, x1) x [y0, y1) of a w x h viewport as two
// triangles of one constant colour (8-bit channels, so that the colour rows
// interpolate to exactly these values), at depth z (NDC).
void add_rect(ClipStream& s, int x0, int y0, int x1, int y1, uint32_t rgba, double z = 0.0) {
  auto ndc_x = [&](int x) { return 2.0 * x / s.width - 1.0; };
  auto ndc_y = [&](int y) { return 1.0 - 2.0 * y / s.height; };  // row 0 at the top
  const glm::vec4 c(float(rgba & 0xFF) / 255.0f, float((rgba >> 8) & 0xFF) / 255.0f,
                    float((rgba >> 16) & 0xFF) / 255.0f, float(rgba >> 24) / 255.0f);
  const glm::dvec4 p00(ndc_x(x0), ndc_y(y0), z, 1), p10(ndc_x(x1), ndc_y(y0), z, 1), p01(ndc_x(x0), ndc_y(y1), z, 1),
      p11(ndc_x(x1), ndc_y(y1), z, 1);
  for (const auto& tri : {std::array{p00, p10, p11}, std::array{p00, p11, p01}}) {
    ClipTriangle t;
    for (int k = 0; k < 3; ++k) {
      t.v[k].pos = tri[size_t(k)];
      t.v[k].rgba = c;
      derive_surface_values(t.v[k]);
    }
    s.tris.push_back(t);
  }
}

// The exact result of one channel: (s f_s + d f_d) / 255 rounded to nearest
// (no ties), clamped to 255; computed here from the rational, apart from the
// units' integer steps.
uint32_t exact_channel(uint32_t s, uint32_t fs, uint32_t d, uint32_t fd) {
  const uint64_t x = uint64_t(s) * fs + uint64_t(d) * fd;  // the numerator over 255
  uint64_t q = x / 255;
  if (2 * (x - 255 * q) > 255) ++q;  // remainder above one half
  return uint32_t(q > 255 ? 255 : q);
}
uint32_t exact_factor(blend_factor_e f, uint32_t a_s, uint32_t a_d) {
  switch (f) {
    case blend_factor_e::BlendOne: return 255;
    case blend_factor_e::BlendSrcAlpha: return a_s;
    case blend_factor_e::BlendOneMinusSrcAlpha: return 255 - a_s;
    case blend_factor_e::BlendDstAlpha: return a_d;
    case blend_factor_e::BlendOneMinusDstAlpha: return 255 - a_d;
    default: return 0;
  }
}
uint32_t exact_blend(const BlendDraw& b, uint32_t src, uint32_t dst) {
  if (!b.en) return src;
  const uint32_t a_s = src >> 24, a_d = dst >> 24;
  uint32_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const uint32_t s = (src >> (8 * c)) & 0xFF, d = (dst >> (8 * c)) & 0xFF;
    const blend_factor_e fs = c == 3 ? b.src_a : b.src_rgb, fd = c == 3 ? b.dst_a : b.dst_rgb;
    out |= exact_channel(s, exact_factor(fs, a_s, a_d), d, exact_factor(fd, a_s, a_d)) << (8 * c);
  }
  return out;
}

TEST(FramesBlend, TransparencyRtlEqualsModelWithAndWithoutStalls) {
  const Input in = scene_input("transparency", 160, 120);
  const Result model = run_model(in);
  ASSERT_GT(model.counts.blended, 1000u);
  ASSERT_LT(model.counts.blended, model.counts.depth_pass);  // the opaque draws' fragments are not
  expect_rtl_equals_model_under_stalls(in, model);  // the counts include the fragments blended
}

// Band k of the viewport is blended with state k over a destination that is
// written (the left half, by an opaque draw) or cleared (the right half: the
// clear colour, read through the fast clear's flags); every pixel is the
// exact rational result, in the model and through the RTL.
TEST(FramesBlend, EveryFactorOverWrittenAndClearedPixelsIsExactlyRounded) {
  using enum blend_factor_e;
  const std::vector<BlendDraw> states = {
      BlendDraw::alpha(),
      BlendDraw::additive(),
      {true, BlendOne, BlendZero, BlendOne, BlendZero},
      {true, BlendZero, BlendOne, BlendZero, BlendOne},
      {true, BlendDstAlpha, BlendOneMinusDstAlpha, BlendOne, BlendZero},
      {true, BlendOneMinusDstAlpha, BlendDstAlpha, BlendZero, BlendOne},
      {true, BlendSrcAlpha, BlendOne, BlendOneMinusDstAlpha, BlendSrcAlpha},
      {true, BlendOneMinusSrcAlpha, BlendSrcAlpha, BlendDstAlpha, BlendOneMinusSrcAlpha},
  };
  const uint32_t dst_written = 0xB4D2641Eu, clear = 0x5A10F0C8u;
  const int band = 4, W = 64, H = band * int(states.size());
  ClipStream s;
  s.width = W;
  s.height = H;
  DrawState opaque;
  opaque.depth_test = false;
  s.first_state() = opaque;
  add_rect(s, 0, 0, W / 2, H, dst_written);
  std::vector<uint32_t> src(states.size());
  for (size_t k = 0; k < states.size(); ++k) {
    DrawState st = opaque;
    st.blend = states[k];
    s.begin_draw(st);
    src[k] = 0x01000000u * uint32_t(37 + 29 * k) + 0x00010101u * uint32_t(200 - 23 * k) + uint32_t(k * 11);
    add_rect(s, 0, band * int(k), W, band * int(k + 1), src[k]);
  }
  Input in = hardware_input(s);
  in.cfg.clear_color = clear;
  const Result model = run_model(in);
  Result rtl;
  try {
    rtl = run_rtl_checked(in);
  } catch (const StageMismatch& m) {
    FAIL() << m.what();
  }
  expect_same_frame(model.frame, rtl.frame);
  size_t checked = 0;
  for (size_t k = 0; k < states.size(); ++k)
    for (int y = band * int(k); y < band * int(k + 1); ++y)
      for (int x = 0; x < W; ++x) {
        const uint32_t want = exact_blend(states[k], src[k], x < W / 2 ? dst_written : clear);
        ASSERT_EQ(model.frame.color[model.frame.index(x, y)], want) << "state " << k << " at " << x << "," << y;
        ++checked;
      }
  EXPECT_EQ(checked, size_t(W) * H);
  EXPECT_EQ(model.counts.blended, size_t(W) * H);
}

// 40 squares of one pixel over the same pixel, back to back in one draw,
// each a different colour and alpha: the fragments of one pixel follow each
// other a few clocks apart, so each must wait for the one before it to be
// written (the interlock), and the result is the composite in stream order.
ClipStream stacked_quads(size_t n) {
  ClipStream s;
  s.width = 16;
  s.height = 8;
  DrawState st;
  st.depth_test = false;
  st.depth_write = false;
  st.blend = BlendDraw::alpha();
  s.first_state() = st;
  for (size_t i = 0; i < n; ++i)
    add_rect(s, 5, 3, 6, 4, 0x01000000u * uint32_t(40 + 5 * i) + 0x00000001u * uint32_t(250 - 6 * i) +
                                0x00000100u * uint32_t(17 * i % 256) + 0x00010000u * uint32_t((90 + 31 * i) % 256));
  return s;
}

TEST(FramesBlend, OverlappingFragmentsOfOnePixelBlendInStreamOrder) {
  const size_t n = 40;
  const ClipStream s = stacked_quads(n);
  const Input in = hardware_input(s);
  // The composite, quad after quad, over the clear colour.
  uint32_t want = uint32_t(in.cfg.clear_color);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec4& c = s.tris[2 * i].v[0].rgba;
    const uint32_t src = uint32_t(std::lround(c.r * 255)) | uint32_t(std::lround(c.g * 255)) << 8 |
                         uint32_t(std::lround(c.b * 255)) << 16 | uint32_t(std::lround(c.a * 255)) << 24;
    want = exact_blend(BlendDraw::alpha(), src, want);
  }
  const Result model = run_model(in);
  EXPECT_EQ(model.frame.color[model.frame.index(5, 3)], want);
  EXPECT_EQ(model.counts.blended, n) << "one fragment a quad";
  for (const StallPlan& p : {StallPlan{}, stalls_of(0.2, 0.4, 3)}) {
    SCOPED_TRACE("stalls " + std::to_string(p.input_gap) + "/" + std::to_string(p.output_stall));
    CoreSim sim(in.cfg);
    sim.clear();
    StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
    const uint64_t locks0 = sim.rop_interlocks();
    try {
      sim.draw(in.beats, &checker, p);
      checker.finish();
    } catch (const StageMismatch& m) {
      FAIL() << m.what();
    }
    EXPECT_GT(sim.rop_interlocks() - locks0, n) << "the same pixels back to back wait for each other";
    expect_same_frame(model.frame, sim.frame());
  }
}

// The same triangles as one draw or split over several draws of the same
// state give the same frame (a token between them drains nothing that matters).
TEST(FramesBlend, OneDrawEqualsTheSameTrianglesSplitOverSeveralDraws) {
  const ClipStream one = stacked_quads(24);
  ClipStream split = one;
  split.draws.clear();
  for (size_t t = 0; t < one.tris.size(); t += 3) split.draws.push_back({one.draws.at(0).state, t});
  ASSERT_EQ(split.draws.size(), 16u);
  const Input a = hardware_input(one), b = hardware_input(split);
  ASSERT_GT(b.beats.size(), a.beats.size());
  Result ra, rb;
  try {
    ra = run_rtl_checked(a, stalls_of(0.2, 0.3, 5));
    rb = run_rtl_checked(b, stalls_of(0.3, 0.2, 6));
  } catch (const StageMismatch& m) {
    FAIL() << m.what();
  }
  EXPECT_EQ(ra.frame.color, rb.frame.color);
  EXPECT_EQ(ra.counts.blended, rb.counts.blended);
}

// A draw that does not blend passes rs_rop by (no clock, no destination
// read: the unit is never busy); the same fill blended, with no two fragments
// of one pixel near each other, takes at most rs_rop's latency more.
TEST(FramesBlend, NoBlendCostsNothingAndBlendingWithoutConflictsGoesAtOneAClock) {
  ClipStream plain;
  plain.width = 128;
  plain.height = 64;
  plain.first_state().depth_test = false;
  add_rect(plain, 0, 0, 128, 64, 0x80FF8040u);
  ClipStream blended = plain;
  blended.draws.at(0).state.blend = BlendDraw::alpha();
  const int rop = unit_index("rs_rop");
  ASSERT_GE(rop, 0);
  auto run = [&](const ClipStream& s, uint64_t& busy, uint64_t& locks) {
    const Input in = hardware_input(s);
    CoreSim sim(in.cfg);
    sim.clear();
    const auto t0 = sim.tap_counts();
    const uint64_t l0 = sim.rop_interlocks();
    const uint64_t c = sim.draw(in.beats);
    busy = (sim.tap_counts() - t0).busy[size_t(rop)];
    locks = sim.rop_interlocks() - l0;
    EXPECT_EQ(sim.counts().fragments, 128u * 64u);
    return c;
  };
  uint64_t busy_plain = 0, busy_blend = 0, locks_plain = 0, locks_blend = 0;
  const uint64_t c_plain = run(plain, busy_plain, locks_plain);
  const uint64_t c_blend = run(blended, busy_blend, locks_blend);
  EXPECT_EQ(busy_plain, 0u) << "a draw that does not blend never enters rs_rop";
  EXPECT_EQ(locks_plain, 0u);
  EXPECT_EQ(locks_blend, 0u) << "no pixel is hit twice";
  EXPECT_GE(busy_blend, 128u * 64u);
  EXPECT_GE(c_blend, c_plain);
  EXPECT_LE(c_blend, c_plain + 4) << "rs_rop's latency once, not per fragment";
}

}  // namespace
}  // namespace rs::test
