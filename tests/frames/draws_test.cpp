// Draws: streams of several draws, each with its own state, travelling down
// the pipeline as tokens. RTL against the model beat for beat at every
// boundary (tokens included), and the frame of a stream of draws against
// the same draws run one at a time; attributes a draw disables; every depth
// function, depth and colour write enables and the cull modes against fixed
// expectations; tokens right behind a clipped triangle and a long span.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core_sim.hpp"
#include "frames_common.hpp"
#include "host/scenes.hpp"
#include "host/to_hardware.hpp"
#include "stage_checker.hpp"

namespace rs::test {
namespace {

using fmt::beat_kind_e;
using fmt::cull_mode_e;
using fmt::depth_func_e;

constexpr unsigned kRgba = (1u << fmt::COLOR_CHANNELS) - 1;

// Appends src's triangles to dst as a new draw of state st.
void add_draw(ClipStream& dst, const ClipStream& src, const DrawState& st) {
  dst.begin_draw(st);
  dst.tris.insert(dst.tris.end(), src.tris.begin(), src.tris.end());
}

DrawState state(cull_mode_e cull, bool test, depth_func_e func, bool zwrite, unsigned cwrite,
                std::vector<std::string> attrs = {}) {
  DrawState s;
  s.cull = cull;
  s.depth_test = test;
  s.depth_func = func;
  s.depth_write = zwrite;
  s.color_write = cwrite;
  s.attrs = std::move(attrs);
  return s;
}

// The hardware stream cut at its tokens: each draw as a stream of its own
// (its token, then its triangles, ids as in the whole stream).
std::vector<std::vector<fmt::clip_beat_t>> split_draws(const std::vector<fmt::clip_beat_t>& beats) {
  std::vector<std::vector<fmt::clip_beat_t>> out;
  for (const auto& b : beats) {
    if (b.kind == beat_kind_e::BeatState || out.empty()) out.emplace_back();
    out.back().push_back(b);
  }
  return out;
}

struct DrawRun {
  Frame frame;
  CoreCounts counts;
  uint64_t cycles = 0;
};

// The RTL, checked beat for beat against the model: the streams one after
// the other, the frame buffer kept (one clear before the first), one checker
// throughout (its model keeps its frame buffer too).
DrawRun rtl_run(const fmt::cfg_t& cfg, const std::vector<std::vector<fmt::clip_beat_t>>& streams,
            const StallPlan& stalls = {}) {
  CoreSim sim(cfg);
  sim.clear();
  StageChecker checker(cfg, [&sim] { return sim.cycle(); });
  DrawRun r;
  try {
    for (const auto& s : streams) r.cycles += sim.draw(s, &checker, stalls);
    checker.finish();
  } catch (const StageMismatch& m) {
    ADD_FAILURE() << m.what();
  }
  r.counts = sim.counts();
  r.frame = sim.frame();
  EXPECT_TRUE(checker.model().counts() == r.counts) << "the checker's model counted otherwise";
  return r;
}

DrawRun model_run(const fmt::cfg_t& cfg, const std::vector<fmt::clip_beat_t>& beats) {
  ModelCore m(cfg);
  m.clear();
  for (const auto& b : beats) m.draw(b);
  return {m.frame(), m.counts(), 0};
}

// Five draws over three scenes with every kind of state change: cull modes,
// depth functions, depth writes off, colour write masks, rows disabled, an
// empty draw, the depth test off.
ClipStream multi_draw_stream(int w, int h) {
  ClipStream s;
  s.width = w;
  s.height = h;
  const ClipStream sphere = build_scene("sphere", w, h), mesh = build_scene("mesh", w, h);
  const ClipStream fill = build_scene("fill", w, h), fan = build_scene("fan", w, h);
  add_draw(s, sphere, state(cull_mode_e::CullBack, true, depth_func_e::DepthLess, true, kRgba));
  add_draw(s, mesh, state(cull_mode_e::CullNone, true, depth_func_e::DepthLequal, false, 0x3, {"depth", "color"}));
  add_draw(s, fill, state(cull_mode_e::CullBack, true, depth_func_e::DepthNotequal, true, 0xC, {"Z", "B", "A"}));
  add_draw(s, ClipStream{}, state(cull_mode_e::CullBack, true, depth_func_e::DepthNever, true, kRgba));  // empty
  add_draw(s, fan, state(cull_mode_e::CullNone, false, depth_func_e::DepthLess, false, 0x8, {"R", "rhw"}));
  add_draw(s, sphere, state(cull_mode_e::CullFront, true, depth_func_e::DepthGequal, true, 0x5));
  return s;
}

// A stream of draws gives, through RTL and model, bit for bit at every
// stage, the frame of the same draws run one at a time (no clear between),
// with the same counts, per draw too; without a drain between draws it
// takes fewer cycles. The state changes matter: the same triangles in one
// draw of the default state give another frame.
TEST(FramesDraws, StreamOfDrawsEqualsDrawsOneAtATime) {
  const ClipStream s = multi_draw_stream(160, 120);
  const Input in = hardware_input(s);
  const auto draws = split_draws(in.beats);
  ASSERT_EQ(draws.size(), 6u);
  const DrawRun model = model_run(in.cfg, in.beats);
  const DrawRun all = rtl_run(in.cfg, {in.beats});
  const DrawRun one_by_one = rtl_run(in.cfg, draws);
  expect_same_frame(model.frame, all.frame);
  expect_same_frame(model.frame, one_by_one.frame);
  expect_same_counts(model.counts, all.counts);
  expect_same_counts(model.counts, one_by_one.counts);
  EXPECT_LT(all.cycles, one_by_one.cycles) << "no drain between the draws of one stream";

  // Per draw: its state, what it drew.
  ASSERT_EQ(model.counts.draws.size(), draws.size());
  uint64_t frags = 0, tris = 0;
  for (size_t k = 0; k < draws.size(); ++k) {
    const DrawCounts& d = model.counts.draws[k];
    EXPECT_EQ(d.state.draw_id, k);
    EXPECT_TRUE(d.state == to_draw_state(s.draws[k].state, k));
    EXPECT_EQ(d.triangles_in, draws[k].size() - 1);
    frags += d.fragments;
    tris += d.triangles_in;
    EXPECT_EQ(d.fragments, d.depth_pass + d.depth_fail);
  }
  EXPECT_EQ(frags, model.counts.fragments);
  EXPECT_EQ(tris, model.counts.triangles_in);
  EXPECT_EQ(model.counts.draws[3].triangles_in, 0u) << "the empty draw";
  EXPECT_EQ(model.counts.draws[4].depth_fail, 0u) << "depth test off";
  EXPECT_GT(model.counts.draws[4].depth_pass, 0u);
  EXPECT_GT(model.counts.draws[2].depth_pass, 0u);
  EXPECT_GT(model.counts.draws[0].culled, 0u) << "back faces culled";
  EXPECT_GT(model.counts.draws[5].culled, 0u) << "front faces culled";

  ClipStream plain = s;
  plain.draws.clear();
  const DrawRun default_state = model_run(in.cfg, to_hardware(plain, in.cfg));
  EXPECT_NE(default_state.frame.color, model.frame.color) << "the draws' states change the frame";
  EXPECT_NE(default_state.frame.depth, model.frame.depth);
}

// The same under back-pressure and input gaps: tokens wait with the beats
// around them and nothing changes.
TEST(FramesDraws, StreamOfDrawsUnderStalls) {
  const Input in = hardware_input(multi_draw_stream(160, 120));
  const DrawRun model = model_run(in.cfg, in.beats);
  for (const StallPlan& stalls : {stalls_of(0.3, 0.3, 5), stalls_of(0.0, 0.7, 9)}) {
    SCOPED_TRACE("stalls " + std::to_string(stalls.input_gap) + " / " + std::to_string(stalls.output_stall));
    const DrawRun rtl = rtl_run(in.cfg, {in.beats}, stalls);
    expect_same_frame(model.frame, rtl.frame);
    expect_same_counts(model.counts, rtl.counts);
  }
}

// A triangle the clipper cuts into several, a token right behind it that
// disables rows (the clipper's crossings of the triangle before it must
// still carry them), then a triangle of spans as wide as the viewport and a
// token right behind that (the span generator and interpolator must finish
// it in the draw before). Bit for bit at every stage, with and without
// stalls: a token that overtook a primitive would change its beats.
TEST(FramesDraws, TokensRightBehindAClippedTriangleAndALongSpan) {
  const int W = 200, H = 60;
  ClipStream s;
  s.width = W;
  s.height = H;
  auto tri = [&](glm::dvec4 a, glm::dvec4 b, glm::dvec4 c) {
    ClipTriangle t;
    t.v[0].pos = a, t.v[1].pos = b, t.v[2].pos = c;
    t.v[0].rgba = {1, 0, 0, 1}, t.v[1].rgba = {0, 1, 0, 0.5f}, t.v[2].rgba = {0, 0, 1, 1};
    for (auto& v : t.v) derive_surface_values(v);
    s.tris.push_back(t);
  };
  const DrawState all = state(cull_mode_e::CullNone, true, depth_func_e::DepthLess, true, kRgba);
  const DrawState few = state(cull_mode_e::CullNone, true, depth_func_e::DepthAlways, false, 0x9, {"Z", "A"});
  s.begin_draw(all);
  tri({-0.5, -0.5, 0.5, 1}, {0.5, -0.5, 0.5, 1}, {0, 0.5, -3, -1});   // one vertex behind the eye
  tri({-10, -10, 0.2, 1}, {10, -10, 0.2, 1}, {0, 10, 0.2, 1});        // clipped by four planes
  s.begin_draw(few);
  tri({-1.5, -1.5, -0.2, 1}, {1.5, -1.5, 0.3, 1}, {0, 1.9, 0.1, 1});  // spans across the viewport
  s.begin_draw(all);
  tri({-1.9, -1.9, 0.4, 1}, {1.9, -1.9, -0.4, 1}, {1.9, 1.9, 0.0, 1});
  s.begin_draw(few);
  tri({-0.5, -0.5, 0.5, 1}, {0.5, -0.5, 0.5, 1}, {0, 0.5, -3, -1});
  s.begin_draw(all);
  tri({-0.2, -0.2, 0.0, 1}, {0.2, -0.2, 0.0, 1}, {0.0, 0.2, 0.0, 1});
  const Input in = hardware_input(s);
  const DrawRun model = model_run(in.cfg, in.beats);
  EXPECT_GE(model.counts.clip_clipped, 3u);
  EXPECT_GT(model.counts.clip_emitted, model.counts.triangles_in);
  for (const StallPlan& stalls : {StallPlan{}, stalls_of(0.2, 0.5, 3)}) {
    SCOPED_TRACE(stalls.output_stall > 0 ? "with stalls" : "no stalls");
    const DrawRun rtl = rtl_run(in.cfg, {in.beats}, stalls);
    expect_same_frame(model.frame, rtl.frame);
    expect_same_counts(model.counts, rtl.counts);
  }
  expect_same_frame(model.frame, rtl_run(in.cfg, split_draws(in.beats)).frame);
}

// Collects the fragments leaving rs_interp (before the depth test) while checking.
struct FragLog : StageChecker {
  std::vector<fmt::frag_t> frags;
  using StageChecker::StageChecker;
  void frag(const fmt::frag_beat_t& b) override {
    if (b.kind == beat_kind_e::BeatPrim) frags.push_back(b.prim);
    StageChecker::frag(b);
  }
};
struct ModelFragLog : StageSink {
  std::vector<fmt::frag_t> frags;
  void frag(const fmt::frag_beat_t& b) override {
    if (b.kind == beat_kind_e::BeatPrim) frags.push_back(b.prim);
  }
};

std::vector<fmt::frag_t> model_frags(const ClipStream& s) {
  const fmt::cfg_t cfg = make_cfg(s);
  ModelCore m(cfg);
  m.clear();
  ModelFragLog log;
  for (const auto& b : to_hardware(s, cfg)) m.draw(b, &log);
  return log.frags;
}

// The same fragments, the enabled rows equal, the disabled ones 0.
void expect_rows(const std::vector<fmt::frag_t>& all, const std::vector<fmt::frag_t>& some, uint64_t enabled,
                 const std::string& what) {
  ASSERT_EQ(all.size(), some.size()) << what << ": the same coverage";
  for (size_t i = 0; i < all.size(); ++i) {
    ASSERT_EQ(all[i].tri_id, some[i].tri_id) << what;
    ASSERT_EQ(all[i].x, some[i].x) << what;
    ASSERT_EQ(all[i].y, some[i].y) << what;
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
      if ((enabled >> k) & 1) ASSERT_EQ(some[i].attr[k], all[i].attr[k]) << what << ": row " << fmt::ATTR_NAME[k];
      else ASSERT_EQ(some[i].attr[k], 0u) << what << ": disabled row " << fmt::ATTR_NAME[k] << " is 0";
    }
  }
}

// A draw with a row disabled gives the same pixels for the rows it uses and
// 0 for the disabled row: in the model, each row of the table disabled alone
// (the clipped stream too, whose crossings the clipper interpolates); in the
// RTL, every other row disabled at once, checked against the model stage by
// stage, and against the fragments of the draw with every row.
TEST(FramesDraws, DisabledRowsAreZeroAndTheOthersUnchanged) {
  for (const char* scene : {"sphere", "clip-stress"}) {
    SCOPED_TRACE(scene);
    ClipStream s = build_scene(scene, 160, 120);
    s.first_state().attrs.clear();  // every row (a scene enables only those its shading uses)
    const std::vector<fmt::frag_t> all = model_frags(s);
    ASSERT_GT(all.size(), 1000u);
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
      std::vector<std::string> rows;
      for (size_t j = 0; j < size_t(fmt::NUM_ATTRS); ++j)
        if (j != k) rows.push_back(fmt::ATTR_NAME[j]);
      s.first_state().attrs = rows;
      expect_rows(all, model_frags(s), attr_rows(s.first_state()), std::string("without ") + fmt::ATTR_NAME[k]);
    }
  }
  ClipStream s = build_scene("sphere", 160, 120);
  s.first_state().attrs.clear();
  const std::vector<fmt::frag_t> all = model_frags(s);
  std::vector<std::string> rows;
  for (size_t j = 0; j < size_t(fmt::NUM_ATTRS); j += 2) rows.push_back(fmt::ATTR_NAME[j]);
  s.first_state().attrs = rows;
  const uint64_t enabled = attr_rows(s.first_state());
  ASSERT_NE(enabled, (uint64_t(1) << fmt::NUM_ATTRS) - 1);
  const fmt::cfg_t cfg = make_cfg(s);
  CoreSim sim(cfg);
  sim.clear();
  FragLog log(cfg, [&sim] { return sim.cycle(); });
  try {
    sim.draw(to_hardware(s, cfg), &log);
    log.finish();
  } catch (const StageMismatch& m) {
    FAIL() << m.what();
  }
  expect_rows(all, log.frags, enabled, "rtl, every other row");
  // A colour row disabled writes 0 in its channel.
  const Frame f = sim.frame();
  for (size_t c = 0; c < 4; ++c) {
    if ((enabled >> COLOR_ROWS[c]) & 1) continue;
    size_t drawn = 0;
    for (size_t i = 0; i < f.color.size(); ++i) {
      if (f.ids[i] == 0) continue;
      ++drawn;
      ASSERT_EQ((f.color[i] >> (8 * c)) & 0xFF, 0u) << "channel " << c << " of a drawn pixel";
    }
    EXPECT_GT(drawn, 1000u);
  }
}

// A quad over the whole viewport at depth z (NDC), in one colour.
ClipStream quad(int w, int h, double z, glm::vec4 rgba) {
  ClipStream s;
  s.width = w;
  s.height = h;
  for (const auto& t : {std::array<glm::dvec2, 3>{{{-1.5, -1.5}, {1.5, -1.5}, {1.5, 1.5}}},
                        std::array<glm::dvec2, 3>{{{-1.5, -1.5}, {1.5, 1.5}, {-1.5, 1.5}}}}) {
    ClipTriangle tri;
    for (int i = 0; i < 3; ++i) {
      tri.v[i].pos = {t[i].x, t[i].y, z, 1.0};
      tri.v[i].rgba = rgba;
      derive_surface_values(tri.v[i]);
    }
    s.tris.push_back(tri);
  }
  return s;
}

// The depth of NDC z: round((z + 1) / 2 (2^24 - 1)), half up (exact in double for these z).
uint32_t depth_of(double z) { return uint32_t(std::floor((z + 1) / 2 * double((1u << fmt::DEPTH_BITS) - 1) + 0.5)); }

// Every depth function against a fixed expectation: a red quad at z = 0
// (ALWAYS, written), then a green quad nearer, at the same depth or farther
// with the function; a fragment passes as the function says; the depth
// changes only where it passes and the draw writes depth; the colour where
// it passes. The depth test off: every fragment passes. RTL checked against
// the model at every stage.
TEST(FramesDraws, EveryDepthFunctionWithAndWithoutDepthWrites) {
  const int W = 16, H = 8;
  const uint32_t red = 0xFF0000FFu, green = 0xFF00FF00u;
  const double z0 = 0.0;
  const uint32_t d0 = depth_of(z0);
  ASSERT_EQ(d0, 0x800000u);
  const fmt::cfg_t cfg = make_cfg(quad(W, H, 0, {}));
  CoreSim sim(cfg);
  uint64_t combos = 0;
  for (int f = 0; f < 8; ++f)
    for (const double z1 : {-0.5, 0.0, 0.5})
      for (const bool zwrite : {false, true})
        for (const bool test : {true, false}) {
          if (!test && f != 0) continue;  // the test off: the function does not matter
          const auto func = depth_func_e(f);
          const uint32_t d1 = depth_of(z1);
          const bool pass = !test || rs_depth_compare(func, d1, d0);
          SCOPED_TRACE(std::string(fmt::to_string(func)) + (test ? "" : " (test off)") + ", z " + std::to_string(z1) +
                       (zwrite ? ", depth written" : ", depth not written"));
          ClipStream s;
          s.width = W;
          s.height = H;
          add_draw(s, quad(W, H, z0, {1, 0, 0, 1}), state(cull_mode_e::CullNone, true, depth_func_e::DepthAlways, true, kRgba));
          add_draw(s, quad(W, H, z1, {0, 1, 0, 1}), state(cull_mode_e::CullNone, test, func, zwrite, kRgba));
          sim.clear();
          StageChecker checker(cfg, [&sim] { return sim.cycle(); });
          try {
            sim.draw(to_hardware(s, cfg), &checker);
            checker.finish();
          } catch (const StageMismatch& m) {
            FAIL() << m.what();
          }
          const Frame fr = sim.frame();
          for (size_t i = 0; i < fr.color.size(); ++i) {
            ASSERT_EQ(fr.color[i], pass ? green : red) << "pixel " << i;
            ASSERT_EQ(fr.depth[i], pass && zwrite ? d1 : d0) << "pixel " << i;
          }
          ++combos;
        }
  EXPECT_EQ(combos, 8u * 3 * 2 + 3 * 2);
}

// The colour write enables: a quad in one colour, then one in another with
// each mask; every pixel's channel is the second colour's where enabled and
// the first's where not, the clear colour's where no draw wrote it (a pixel
// of a channel not written since the clear). The depth test passes both.
TEST(FramesDraws, ColourWriteMasks) {
  const int W = 16, H = 8;
  const fmt::cfg_t cfg = make_cfg(quad(W, H, 0, {}));
  const uint32_t first = 0xFF0000FFu, second = 0x00FFFF00u;  // (1, 0, 0, 1), then (0, 1, 1, 0)
  CoreSim sim(cfg);
  for (unsigned m1 : {kRgba, 0x5u})
    for (unsigned m2 = 0; m2 <= kRgba; ++m2) {
      SCOPED_TRACE("masks " + std::to_string(m1) + ", " + std::to_string(m2));
      ClipStream s;
      s.width = W;
      s.height = H;
      add_draw(s, quad(W, H, 0.5, {1, 0, 0, 1}), state(cull_mode_e::CullNone, true, depth_func_e::DepthLess, true, m1));
      add_draw(s, quad(W, H, 0.0, {0, 1, 1, 0}), state(cull_mode_e::CullNone, true, depth_func_e::DepthLess, true, m2));
      sim.clear();
      StageChecker checker(cfg, [&sim] { return sim.cycle(); });
      try {
        sim.draw(to_hardware(s, cfg), &checker);
        checker.finish();
      } catch (const StageMismatch& m) {
        FAIL() << m.what();
      }
      uint32_t want = 0;
      for (int c = 0; c < 4; ++c) {
        const uint32_t byte = 0xFFu << (8 * c);
        want |= ((m2 >> c) & 1 ? second : (m1 >> c) & 1 ? first : uint32_t(cfg.clear_color)) & byte;
      }
      const Frame fr = sim.frame();
      for (size_t i = 0; i < fr.color.size(); ++i) ASSERT_EQ(fr.color[i], want) << "pixel " << i;
    }
}

// The cull modes on a front face (counter-clockwise in NDC) and a back face:
// none keeps both, back drops the back face, front the front face.
TEST(FramesDraws, CullModes) {
  const int W = 32, H = 16;
  ClipStream faces;
  faces.width = W;
  faces.height = H;
  ClipTriangle front, back;
  front.v[0].pos = {-0.9, -0.5, 0, 1}, front.v[1].pos = {-0.1, -0.5, 0, 1}, front.v[2].pos = {-0.5, 0.5, 0, 1};
  back.v[0].pos = {0.1, -0.5, 0, 1}, back.v[1].pos = {0.5, 0.5, 0, 1}, back.v[2].pos = {0.9, -0.5, 0, 1};
  for (auto* t : {&front, &back})
    for (auto& v : t->v) derive_surface_values(v);
  faces.tris = {front, back};
  const fmt::cfg_t cfg = make_cfg(faces);
  for (const cull_mode_e mode : {cull_mode_e::CullNone, cull_mode_e::CullBack, cull_mode_e::CullFront}) {
    SCOPED_TRACE(fmt::to_string(mode));
    ClipStream s = faces;
    s.first_state().cull = mode;
    CoreSim sim(cfg);
    sim.clear();
    StageChecker checker(cfg, [&sim] { return sim.cycle(); });
    try {
      sim.draw(to_hardware(s, cfg), &checker);
      checker.finish();
    } catch (const StageMismatch& m) {
      FAIL() << m.what();
    }
    const Frame fr = sim.frame();
    bool seen[2] = {false, false};
    for (uint32_t id : fr.ids)
      if (id) seen[id - 1] = true;
    EXPECT_EQ(seen[0], mode != cull_mode_e::CullFront) << "the front face";
    EXPECT_EQ(seen[1], mode != cull_mode_e::CullBack) << "the back face";
    EXPECT_EQ(sim.counts().culled_back, mode == cull_mode_e::CullNone ? 0u : 1u);
  }
}

}  // namespace
}  // namespace rs::test
