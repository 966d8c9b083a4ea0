// The checker can fail: runs against a model that is told something slightly
// different from what the RTL receives (another render state, or one
// triangle changed on the model's side only) must stop with a StageMismatch
// naming the stream where the two first part, the triangle, the beat and
// both values. The RTL and its input are never touched.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "frames_common.hpp"

namespace rs::test {
namespace {

// Runs the RTL on `in` with `checker` attached; returns the mismatch, if any
// (finish() included).
std::optional<StageMismatch> run_against(CoreSim& sim, const Input& in, StageChecker& checker) {
  try {
    sim.draw(in.beats, &checker);
    checker.finish();
  } catch (const StageMismatch& m) {
    return m;
  }
  return std::nullopt;
}

void expect_names_stage(const StageMismatch& m, const std::string& stage, bool token = false) {
  EXPECT_EQ(m.stage, stage);
  const std::string what = m.what();
  EXPECT_EQ(what.rfind(stage, 0), 0u) << what;  // the message starts with the stream's name
  EXPECT_NE(what.find((token ? "the state token of draw " : "triangle ") + std::to_string(m.tri_id)),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("rtl"), std::string::npos) << what;
}

// A checker whose model sees triangle `victim` with vertex 0 moved by `dx`
// (clip-space fixed-point units) and its red XORed with `colour_delta`, and
// everything else as the RTL sees it.
class TamperedChecker : public StageChecker {
 public:
  TamperedChecker(const fmt::cfg_t& cfg, std::function<uint64_t()> cycle, uint64_t victim, int64_t dx,
                  uint64_t colour_delta = 0)
      : StageChecker(cfg, std::move(cycle)), victim_(victim), dx_(dx), colour_delta_(colour_delta) {}
  void input(const fmt::clip_beat_t& t) override {
    if (t.kind != fmt::beat_kind_e::BeatPrim || t.prim.tri_id != victim_) return StageChecker::input(t);
    fmt::clip_beat_t u = t;
    u.prim.v[0].x += dx_;
    u.prim.v[0].attr[fmt::ATTR_R] ^= colour_delta_;
    StageChecker::input(u);
  }

 private:
  uint64_t victim_;
  int64_t dx_;
  uint64_t colour_delta_;
};

// The first triangle of the stream that the model draws (reaches rs_span).
uint64_t first_drawn(const Input& in) {
  ModelCore m(in.cfg);
  m.clear();
  for (const auto& t : in.beats) {
    m.draw(t);
    if (m.counts().triangles_drawn > 0) return t.prim.tri_id;
  }
  ADD_FAILURE() << "no triangle drawn";
  return 0;
}

TEST(FramesChecker, HonestRunPasses) {
  const Input in = scene_input("sphere", 160, 120);
  CoreSim sim(in.cfg);
  sim.clear();
  StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
  const auto m = run_against(sim, in, checker);
  EXPECT_FALSE(m.has_value()) << (m ? m->what() : "");
  EXPECT_GT(checker.beats_checked(), 0u);
}

// Culling flipped in the model's input only: the draw's token itself
// differs, at the first boundary it crosses, named as the draw's token.
TEST(FramesChecker, CullModeDifferenceStopsAtTheToken) {
  const Input in = scene_input("sphere", 160, 120);
  ASSERT_EQ(in.beats.front().kind, fmt::beat_kind_e::BeatState);
  ASSERT_EQ(in.beats.front().state.cull_mode, fmt::cull_mode_e::CullBack);
  CoreSim sim(in.cfg);
  sim.clear();
  StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
  checker.set_model_input([](fmt::clip_beat_t b) {
    if (b.kind == fmt::beat_kind_e::BeatState) b.state.cull_mode = fmt::cull_mode_e::CullNone;
    return b;
  });
  const auto m = run_against(sim, in, checker);
  ASSERT_TRUE(m.has_value());
  expect_names_stage(*m, "rs_clipper -> rs_viewport", true);
  EXPECT_EQ(m->tri_id, 0u) << "draw 0";
  EXPECT_EQ(m->beat, 0u) << "the stream's first beat";
  EXPECT_NE(std::string(m->what()).find("model"), std::string::npos) << m->what();
  EXPECT_GT(m->cycle, 0u);
}

// A different viewport size on the model's side: the projection differs
// on the very first triangle.
TEST(FramesChecker, ViewportDifferenceStopsAtViewport) {
  const Input in = scene_input("fan", 160, 120);
  fmt::cfg_t other = in.cfg;
  other.fb_w = 161;
  CoreSim sim(in.cfg);
  sim.clear();
  StageChecker checker(other, [&sim] { return sim.cycle(); });
  const auto m = run_against(sim, in, checker);
  ASSERT_TRUE(m.has_value());
  expect_names_stage(*m, "rs_viewport -> rs_cull");
  EXPECT_EQ(m->beat, 1u) << "the first triangle, behind the draw's token";
  EXPECT_EQ(m->tri_id, 0u);
}

// A cleared depth of 0 on the model's side: every fragment fails the model's
// depth test, so the first fragment the RTL passes is one the model does not
// produce. Everything before rs_depth agrees.
TEST(FramesChecker, ClearDepthDifferenceStopsAtDepth) {
  const Input in = scene_input("fan", 160, 120);
  fmt::cfg_t other = in.cfg;
  other.clear_depth = 0;
  CoreSim sim(in.cfg);
  sim.clear();
  StageChecker checker(other, [&sim] { return sim.cycle(); });
  const auto m = run_against(sim, in, checker);
  ASSERT_TRUE(m.has_value());
  expect_names_stage(*m, "rs_depth -> rs_rop");
  EXPECT_EQ(m->beat, 1u) << "the first fragment, behind the draw's token";
  EXPECT_NE(std::string(m->what()).find("the model does not produce"), std::string::npos) << m->what();
}

// One vertex of one triangle moved on the model's side: caught at the first
// stream between two units (the clipper passes accepted triangles on as
// they are), on that triangle.
TEST(FramesChecker, OneTriangleMovedIsCaughtOnThatTriangle) {
  const Input in = scene_input("sphere", 160, 120);
  const uint64_t victim = first_drawn(in);
  CoreSim sim(in.cfg);
  sim.clear();
  TamperedChecker checker(in.cfg, [&sim] { return sim.cycle(); }, victim, int64_t(1) << 12);
  const auto m = run_against(sim, in, checker);
  ASSERT_TRUE(m.has_value());
  expect_names_stage(*m, "rs_clipper -> rs_viewport");
  EXPECT_EQ(m->tri_id, victim);
  EXPECT_EQ(m->beat, victim + 1);  // the draw's token, then (inside the guard band) one clipper beat a triangle
}

// One colour LSB (of 8.16) of one vertex changed on the model's side: the
// colours travel with the vertices, so it differs at the first stream.
TEST(FramesChecker, OneColourBitIsCaught) {
  const Input in = scene_input("fan", 160, 120);
  CoreSim sim(in.cfg);
  sim.clear();
  TamperedChecker checker(in.cfg, [&sim] { return sim.cycle(); }, 5, 0, 1);
  const auto m = run_against(sim, in, checker);
  ASSERT_TRUE(m.has_value());
  expect_names_stage(*m, "rs_clipper -> rs_viewport");
  EXPECT_EQ(m->tri_id, 5u);
}

// finish() notices beats the model expects that never came.
TEST(FramesChecker, FinishReportsMissingBeats) {
  const Input in = scene_input("fan", 160, 120);
  CoreSim sim(in.cfg);
  sim.clear();
  StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
  sim.draw(in.beats, &checker);
  EXPECT_NO_THROW(checker.finish());
  // The model is told of one more triangle than the RTL got.
  fmt::clip_tri_t extra = triangles_of(in.beats).front();
  extra.tri_id = in.triangles();
  checker.input(fmt::clip_beat_t::from_prim(extra));
  try {
    checker.finish();
    FAIL() << "finish() accepted a triangle the RTL never produced";
  } catch (const StageMismatch& m) {
    EXPECT_EQ(m.stage, "rs_clipper -> rs_viewport");
    EXPECT_EQ(std::string(m.what()).rfind(m.stage, 0), 0u) << m.what();
    EXPECT_EQ(m.tri_id, in.triangles());
    EXPECT_EQ(m.beat, in.beats.size()) << "the triangles and the draw's token before them";
    EXPECT_NE(std::string(m.what()).find("stopped"), std::string::npos) << m.what();
  }
}

}  // namespace
}  // namespace rs::test

namespace rs::test {
namespace {

// The checker's memory is bounded by the pipeline, not by the triangle: its
// model makes a span's fragments only when the RTL's first of them comes, so
// its queues hold what the RTL has in flight and at most one span's beats on
// the five streams behind the span FIFO (interp, tex, frag, pass, color),
// with back-pressure on the colour write or without. Before, the whole
// triangle's beats waited in the queues (five a fragment).
TEST(CheckerMemory, QueuesHoldASpanNotATriangle) {
  constexpr int W = 512, H = 512;
  ClipStream s;
  s.width = W;
  s.height = H;
  ClipTriangle t;  // over the whole viewport (the clipper cuts it at the guard band)
  t.v[0].pos = {-1.0, -1.0, 0.5, 1.0};
  t.v[1].pos = {3.0, -1.0, 0.5, 1.0};
  t.v[2].pos = {-1.0, 3.0, 0.5, 1.0};
  s.tris.push_back(t);
  const Input in = hardware_input(s);
  for (const double stall : {0.0, 0.6}) {
    SCOPED_TRACE("output stall " + std::to_string(stall));
    CoreSim sim(in.cfg);
    sim.clear();
    StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
    sim.draw(in.beats, &checker, stalls_of(0.0, stall, 3));
    checker.finish();
    const uint64_t frags = checker.model().counts().fragments;
    EXPECT_EQ(frags, uint64_t(W) * H);
    EXPECT_EQ(sim.frame().color, checker.model().frame().color);
    // One span's beats on the five back-end streams, the spans of the
    // triangle (the rows of the clipper's pieces of it, on two streams), and
    // a pipeline's worth in flight.
    const uint64_t rows = checker.model().counts().rows;
    EXPECT_LE(rows, 4 * uint64_t(H));
    const uint64_t bound = 5 * uint64_t(W) + 2 * rows + 256;
    EXPECT_LE(checker.peak_queued_beats(), bound);
    EXPECT_LT(checker.peak_queued_beats() * 50, 5 * frags);  // far below the triangle's beats
  }
}

// A stream cut short on the RTL's side: finish() still finds the first beat
// the RTL did not give, running the model's back end a span at a time.
TEST(CheckerMemory, FinishFindsWhatTheRtlLeftOut) {
  const Input in = scene_input("fill", 64, 64);
  ASSERT_GT(in.triangles(), 2u);
  StageChecker checker(in.cfg, [] { return uint64_t(0); });
  // The model takes every beat, the RTL gives none of its own.
  for (const auto& b : in.beats) checker.input(b);
  try {
    checker.finish();
    FAIL() << "finish() found nothing missing";
  } catch (const StageMismatch& m) {
    EXPECT_NE(std::string(m.what()).find("the RTL stopped after 0 beats"), std::string::npos) << m.what();
  }
}

}  // namespace
}  // namespace rs::test
