// Per-pixel shading through the whole core (rs_shading between rs_texture and
// rs_depth): the phong-vs-gouraud and npr scenes and the textured sphere lit
// per pixel (kd from the texture unit), RTL against the model beat
// for beat at every boundary, with and without stalls; every shaded fragment
// of the scenes against the formula in double precision on the same
// interpolated inputs (the spec: at most 1 LSB on 99.9 %, 2 LSB anywhere); the
// Phong sphere shows the highlight the Gouraud one misses; a Gouraud draw costs
// no cycle and no arithmetic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core_sim.hpp"
#include "frames_common.hpp"
#include "host/scenes.hpp"
#include "reference/shade_ideal.hpp"
#include "stage_checker.hpp"

namespace rs::test {
namespace {

using fmt::shade_mode_e;

// The textured sphere lit per pixel, kd from the texture unit.
ClipStream textured_phong(int w, int h) {
  Scene sc = textured_scene(w, h);
  sc.objects.front().shading = shade_mode_e::ShadePhong;
  return sc.Render(w, h);
}

TEST(FramesShade, ScenesRtlEqualModelWithAndWithoutStalls) {
  for (const char* name : {"phong-vs-gouraud", "npr", "textured, Phong"}) {
    SCOPED_TRACE(name);
    const Input in = std::string(name) == "textured, Phong" ? hardware_input(textured_phong(160, 120))
                                                             : scene_input(name, 160, 120);
    const Result model = run_model(in);
    ASSERT_GT(model.counts.shaded, 500u);
    if (!in.tex.writes.empty()) {
      EXPECT_EQ(model.counts.shaded, model.counts.textured) << "every textured fragment shaded";
      EXPECT_TRUE(in.beats.front().state.shade.kd_from_base) << "kd from the texture";
    }
    expect_rtl_equals_model_under_stalls(in, model);  // the counts include the fragments shaded
  }
}

// The fragments into rs_shading (tap tex) and out of it (tap frag), with the
// draw state of each: the inputs and outputs of every shaded fragment.
struct ShadeCapture : StageSink {
  fmt::draw_state_t state = draw_state_reset();
  struct Frag {
    fmt::draw_state_t state;
    fmt::frag_t in, out;
  };
  std::vector<Frag> frags;
  size_t next_out = 0;
  void tex(const fmt::frag_beat_t& b) override {
    if (b.kind == fmt::beat_kind_e::BeatState) state = b.state;
    else if (shades_per_pixel(state)) frags.push_back({state, b.prim, {}});
  }
  void frag(const fmt::frag_beat_t& b) override {
    if (b.kind == fmt::beat_kind_e::BeatPrim && next_out < frags.size() && frags[next_out].in.x == b.prim.x &&
        frags[next_out].in.y == b.prim.y && frags[next_out].in.tri_id == b.prim.tri_id && shades_per_pixel(state))
      frags[next_out++].out = b.prim;
  }
};

// Every shaded fragment of the scenes against the double formula on its own
// interpolated inputs.
TEST(FramesShade, ShadedFragmentsMeetTheSpecOnTheirInterpolatedInputs) {
  for (const char* name : {"phong-vs-gouraud", "npr", "phong-vs-gouraud:64x32"}) {
    SCOPED_TRACE(name);
    const Input in = scene_input(name, 320, 240);
    ModelCore m(in.cfg);
    m.clear();
    ShadeCapture cap;
    for (const auto& b : in.beats) m.draw(b, &cap);
    ASSERT_EQ(cap.next_out, cap.frags.size()) << "every shaded fragment came out, in order";
    ASSERT_GT(cap.frags.size(), 2000u);
    uint64_t n = 0, over1 = 0, over2 = 0, near_threshold = 0, toon_wrong = 0;
    double worst = 0;
    for (const auto& f : cap.frags) {
      const ShadeVectors d = shade_vectors(f.in);
      const shade_ref::Ref r = shade_ref::ref_shade(f.state.shade, d.n, d.l, d.v, pack_rgba8(f.in));
      const uint32_t out = pack_rgba8(f.out);
      ASSERT_EQ(out >> 24, pack_rgba8(f.in) >> 24) << "alpha passes";
      const bool toon = f.state.shade.mode == shade_mode_e::ShadeToon;
      if (!shade_ref::judged(r, f.state.shade.mode)) {
        near_threshold += toon;  // either way, as stated (Phong: L within 0.2 degrees of -V, no bound)
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        const double e = std::fabs(double(shade_ref::chan(out, c)) - r.c[size_t(c)]);
        ++n;
        over1 += e > 1.0;
        over2 += e > 2.0;
        worst = std::max(worst, e);
        toon_wrong += toon && e > 1.0;
      }
    }
    std::printf("%s: %llu channels shaded, max error %.3f LSB, %.4f %% within 1 LSB (%llu toon fragments at a threshold)\n",
                name, (unsigned long long)n, worst, 100.0 * (1.0 - double(over1) / double(n)),
                (unsigned long long)near_threshold);
    EXPECT_LE(double(over1), 0.001 * double(n));
    EXPECT_EQ(over2, 0u);
    EXPECT_EQ(toon_wrong, 0u);
  }
}

// The lecture's point: at 16 x 8 the per-vertex sphere (left half) misses the
// highlight that the per-pixel one (right half) shows; at a fine tessellation
// both have it.
TEST(FramesShade, GouraudMissesTheHighlightPhongShows) {
  auto brightest = [](const Frame& f, int x0, int x1) {
    uint32_t best = 0;
    for (int y = 0; y < f.height; ++y)
      for (int x = x0; x < x1; ++x) {
        const uint32_t c = f.color[f.index(x, y)];
        best = std::max(best, std::min({c & 255u, (c >> 8) & 255u, (c >> 16) & 255u}));  // whiteness
      }
    return best;
  };
  const Frame coarse = run_model(scene_input("phong-vs-gouraud", 320, 240)).frame;
  const Frame fine = run_model(scene_input("phong-vs-gouraud:128x64", 320, 240)).frame;
  const uint32_t g16 = brightest(coarse, 0, 160), p16 = brightest(coarse, 160, 320);
  const uint32_t g128 = brightest(fine, 0, 160), p128 = brightest(fine, 160, 320);
  std::printf("whitest pixel: Gouraud 16x8 %u, Phong 16x8 %u, Gouraud 128x64 %u, Phong 128x64 %u\n", g16, p16, g128,
              p128);
  EXPECT_GE(p16, 220u) << "the per-pixel highlight";
  EXPECT_LE(g16 + 40, p16) << "the per-vertex sphere misses it";
  EXPECT_GE(g128 + 10, p128) << "finely tessellated, Gouraud finds it too";
}

// A Gouraud draw passes rs_shading by: the unit is never busy, and the
// scene's Gouraud half takes no more cycles than without the Phong half's
// state in the stream; a Phong draw goes at one fragment a clock.
TEST(FramesShade, GouraudCostsNothingPhongGoesAtOneAClock) {
  const Scene sc = phong_vs_gouraud_scene(160, 120);
  Scene gouraud = sc, phong = sc;
  gouraud.objects.pop_back();                         // the left sphere alone, Gouraud
  phong.objects.erase(phong.objects.begin());         // the right one alone, Phong
  phong.objects.front().transform.pos.x = -1.15f;     // where the left one was: the same pixels
  const int shade_unit = unit_index("rs_shading");
  ASSERT_GE(shade_unit, 0);
  auto run = [&](const Scene& s, uint64_t& busy, uint64_t& frags) {
    const Input in = hardware_input(s.Render(160, 120));
    CoreSim sim(in.cfg);
    sim.clear();
    const auto t0 = sim.tap_counts();
    const uint64_t c = sim.draw(in.beats);
    busy = (sim.tap_counts() - t0).busy[size_t(shade_unit)];
    frags = sim.counts().fragments;
    return c;
  };
  uint64_t busy_g = 0, busy_p = 0, frags_g = 0, frags_p = 0;
  const uint64_t c_g = run(gouraud, busy_g, frags_g), c_p = run(phong, busy_p, frags_p);
  EXPECT_EQ(busy_g, 0u) << "a Gouraud draw never enters rs_shade";
  EXPECT_EQ(frags_g, frags_p) << "the same pixels";
  EXPECT_GE(busy_p, frags_p);
  EXPECT_LE(c_p, c_g + 2 * uint64_t(fmt::SHADE_LATENCY) + 64) << "the latency, not a clock per fragment";
}

}  // namespace
}  // namespace rs::test
