// Whole frames, RTL against model: every built-in scene through the verilated
// core with a StageChecker on every stream beat, and through the ModelCore on
// its own; the frames (colour, depth, ids, overdraw) and the counts must be
// identical, with and without random input gaps and output back-pressure.
#include <gtest/gtest.h>

#include <cctype>
#include <random>
#include <string>
#include <vector>

#include "frames_common.hpp"

namespace rs::test {
namespace {

struct FrameCase {
  std::string scene;
  int w, h;
};

// gtest names allow only letters, digits and '_' ("clip-stress" becomes "clip_stress").
std::string test_name(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::string case_name(const ::testing::TestParamInfo<FrameCase>& i) {
  return test_name(i.param.scene + "_" + std::to_string(i.param.w) + "x" + std::to_string(i.param.h));
}

// Every scene the program offers (rs::scene_names()), at a small size.
std::vector<FrameCase> all_scenes_small() {
  std::vector<FrameCase> v;
  for (const auto& n : scene_names()) v.push_back({n, 160, 120});
  return v;
}

std::vector<FrameCase> frame_cases() {
  std::vector<FrameCase> v = all_scenes_small();
  v.push_back({"sphere", 640, 480});
  // Odd sizes: scissor and edge walkers away from round numbers; one pixel.
  v.push_back({"fan", 97, 61});
  v.push_back({"fill", 1, 1});
  return v;
}

class FramesRtlVsModel : public ::testing::TestWithParam<FrameCase> {};

TEST_P(FramesRtlVsModel, IdenticalFramesAndCounts) {
  const FrameCase& c = GetParam();
  const Input in = scene_input(c.scene, c.w, c.h);
  ASSERT_GT(in.triangles(), 0u);
  const Result model = run_model(in);

  Result rtl;
  try {
    rtl = run_rtl_checked(in);
  } catch (const StageMismatch& m) {
    FAIL() << "RTL and model differ: " << m.what();
  }
  expect_same_frame(model.frame, rtl.frame);
  expect_same_counts(model.counts, rtl.counts);

  // The comparison is not vacuous: the scene drew something, every beat was
  // compared, and the ids name triangles of the stream.
  EXPECT_EQ(model.counts.triangles_in, in.triangles());
  EXPECT_GT(model.counts.triangles_drawn, 0u);
  EXPECT_GT(model.counts.fragments, 0u);
  EXPECT_EQ(model.counts.fragments, model.counts.depth_pass + model.counts.depth_fail);
  EXPECT_GE(rtl.beats, model.counts.triangles_drawn + model.counts.spans + model.counts.fragments);
  uint64_t covered = 0, overdraw = 0;
  for (size_t i = 0; i < model.frame.ids.size(); ++i) {
    EXPECT_LE(model.frame.ids[i], in.triangles());
    covered += model.frame.ids[i] != 0;
    overdraw += model.frame.overdraw[i];
  }
  EXPECT_GT(covered, 0u);
  EXPECT_EQ(overdraw, model.counts.fragments);
  if (c.scene == "sphere") {
    EXPECT_GT(model.counts.culled_back, 0u) << "the sphere culls back faces";
  }
  // Clipping costs cycles only where something is clipped: scenes inside the
  // guard band never keep the clipping engine busy nor the input waiting on it.
  if (c.scene == "sphere" || c.scene == "fill" || c.scene == "fan" || c.scene == "mesh") {
    EXPECT_EQ(rtl.counts.clip_clipped, 0u);
    EXPECT_EQ(rtl.clip.engine_cycles, 0u);
    EXPECT_EQ(rtl.clip.input_waits_engine, 0u);
  }
  if (c.scene == "clip-stress") {
    EXPECT_GT(rtl.counts.clip_clipped, 0u);
    EXPECT_GT(rtl.clip.engine_cycles, rtl.counts.clip_clipped) << "more than a clock a clipped triangle";
    EXPECT_LE(rtl.clip.input_waits_engine, rtl.clip.engine_cycles);
  }
  if (c.scene == "fill" && c.w > 1) {
    EXPECT_GT(model.counts.depth_fail, 0u) << "crossing planes fail depth";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, FramesRtlVsModel, ::testing::ValuesIn(frame_cases()), case_name);

// Random input gaps and output back-pressure change when things happen,
// never what: same frames, same counts, same beats in the same order (the
// checker compares each stream in order), for several seeds.
class FramesRtlWithStalls : public ::testing::TestWithParam<std::string> {};

TEST_P(FramesRtlWithStalls, SameFramesAndBeats) {
  const std::string& scene = GetParam();
  const Input in = scene_input(scene, 160, 120);
  const Result model = run_model(in);
  // Without stalls (checked in FramesRtlVsModel): only the cycles are needed here.
  uint64_t plain_cycles = 0;
  {
    CoreSim sim(in.cfg);
    if (!in.tex.writes.empty()) sim.load_textures(in.tex);
    sim.clear();
    plain_cycles = sim.draw(in.beats);
  }
  uint64_t beats = 0;
  // Two seeds of input gaps and colour-write stalls, and a third with stalls
  // on every stream inside the pipeline as well.
  for (const StallPlan& plan : {StallPlan{.input_gap = 0.3, .output_stall = 0.3, .seed = 1},
                                StallPlan{.input_gap = 0.3, .output_stall = 0.3, .seed = 2},
                                StallPlan{.input_gap = 0.1, .output_stall = 0.1, .tap_stall = 0.25, .seed = 3}}) {
    SCOPED_TRACE("seed " + std::to_string(plan.seed) + ", tap stalls " + std::to_string(plan.tap_stall));
    Result stalled;
    try {
      stalled = run_rtl_checked(in, plan);
    } catch (const StageMismatch& m) {
      FAIL() << "RTL and model differ with stalls: " << m.what();
    }
    expect_same_frame(model.frame, stalled.frame);
    expect_same_counts(model.counts, stalled.counts);
    if (beats != 0) {
      EXPECT_EQ(beats, stalled.beats);
    }
    beats = stalled.beats;
    EXPECT_EQ(stalled.clear_cycles, fast_clear_cycles(160, 120));
    // The stalls did happen: the same work took longer (mesh and subpixel
    // are only held to not getting faster: their idle clocks in the units
    // behind the front end can absorb the stalls).
    EXPECT_GE(stalled.cycles, plain_cycles);
    if (scene != "mesh" && scene != "subpixel") {
      EXPECT_GT(stalled.cycles, plain_cycles);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, FramesRtlWithStalls, ::testing::ValuesIn(scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return test_name(i.param); });

// The stalls inside the pipeline reach every stream: with them each tap's
// producer waits in more clocks than without (the beat held back), and the
// frame, the counts and every stream's beats are those of the model.
TEST(FramesRtlWithStalls, TapStallsHoldEveryStream) {
  const Input in = scene_input("textured", 96, 72);
  const Result model = run_model(in);
  CoreSim::TapCounts waited[2];
  for (int k = 0; k < 2; ++k) {
    CoreSim sim(in.cfg);
    if (!in.tex.writes.empty()) sim.load_textures(in.tex);
    sim.clear();
    StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
    if (!in.tex.writes.empty()) checker.load_textures(in.tex);
    const CoreSim::TapCounts before = sim.tap_counts();
    ASSERT_NO_THROW(sim.draw(in.beats, &checker, StallPlan{.tap_stall = k ? 0.3 : 0.0, .seed = 9}));
    checker.finish();
    waited[k] = sim.tap_counts() - before;
    expect_same_frame(model.frame, sim.frame());
    expect_same_counts(model.counts, sim.counts());
  }
  for (int t = 0; t < fmt::NUM_TAPS; ++t) {
    EXPECT_EQ(waited[0].moved[size_t(t)], waited[1].moved[size_t(t)]) << fmt::TAPS[size_t(t)].name;
    EXPECT_GT(waited[1].waited[size_t(t)], waited[0].waited[size_t(t)]) << fmt::TAPS[size_t(t)].name;
  }
}

// Two draws into one frame: the second stream's triangles are depth tested
// against the first's, in RTL and model alike; a later clear really resets
// every plane of the frame (ids and overdraw too: they belong to the frame).
TEST(FramesRtlVsModel, TwoDrawsAndARedraw) {
  const Input in = scene_input("fan", 160, 120);
  const Input more = scene_input("fill", 160, 120);
  ModelCore model(in.cfg);
  model.clear();
  CoreSim sim(in.cfg);
  sim.clear();
  StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
  // Ids continue across the two draws so the monitor tells them apart.
  std::vector<fmt::clip_beat_t> second = more.beats;
  for (auto& t : second)
    if (t.kind == fmt::beat_kind_e::BeatPrim) t.prim.tri_id += in.triangles();
  try {
    sim.draw(in.beats, &checker);
    sim.draw(second, &checker);
    checker.finish();
  } catch (const StageMismatch& m) {
    FAIL() << m.what();
  }
  for (const auto& t : in.beats) model.draw(t);
  for (const auto& t : second) model.draw(t);
  expect_same_frame(model.frame(), sim.frame());
  expect_same_counts(model.counts(), sim.counts());
  EXPECT_GT(model.counts().depth_fail, 0u);

  sim.clear();
  StageChecker again_checker(in.cfg, [&sim] { return sim.cycle(); });
  try {
    sim.draw(in.beats, &again_checker);
    again_checker.finish();
  } catch (const StageMismatch& m) {
    FAIL() << "redraw: " << m.what();
  }
  expect_same_frame(run_model(in).frame, sim.frame());
}

// A stream made for the clipper: triangles across the near and far planes,
// with vertices behind the eye, far beyond the guard band, wholly outside
// one plane, and random ones around the view volume. Bit exact through every
// stream, with and without stalls.
ClipStream clipping_stream(int w, int h) {
  ClipStream s;
  s.width = w;
  s.height = h;
  s.first_state().cull = fmt::cull_mode_e::CullNone;
  auto tri = [&](glm::vec4 a, glm::vec4 b, glm::vec4 c) {
    ClipTriangle t;
    t.v[0].pos = a, t.v[1].pos = b, t.v[2].pos = c;
    t.v[0].rgba = {1, 0, 0, 1}, t.v[1].rgba = {0, 1, 0, 1}, t.v[2].rgba = {0, 0, 1, 1};
    for (auto& v : t.v) derive_surface_values(v);  // the other attributes, if the build has them
    s.tris.push_back(t);
  };
  tri({-0.5f, -0.5f, 0.5f, 1}, {0.5f, -0.5f, 0.5f, 1}, {0, 0.5f, -3, -1});     // one vertex behind the eye
  tri({-0.5f, -0.5f, 0, 1}, {100, 0, 0, 1}, {0, 0.5f, 0, 1});                 // x = 100 w: far past the guard band
  tri({-0.5f, 0.5f, 0, 1}, {0.5f, 0.5f, 0, 1}, {0, -0.5f, 3, 1});             // across the far plane
  tri({2, 0, 0, 1}, {3, 0, 0, 1}, {2, 1, 0, 1});                              // right of the view volume: rejected
  tri({0, 0, 0, -1}, {1, 0, 0, -1}, {0, 1, 0, -2});                           // behind the eye: rejected
  tri({-10, -10, 0.2f, 1}, {10, -10, 0.2f, 1}, {0, 10, 0.2f, 1});             // clipped by four planes
  tri({-1000, -1000, 0, 10}, {1000, -1000, 0, 10}, {0, 1000, 0, 10});         // large coordinates
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> xy(-3.0f, 3.0f), ww(-0.5f, 2.0f), col(0.0f, 1.0f);
  for (int k = 0; k < 60; ++k) {
    ClipTriangle t;
    for (auto& v : t.v) {
      v.pos = {xy(rng), xy(rng), xy(rng) * 0.5f, ww(rng)};
      v.rgba = {col(rng), col(rng), col(rng), 1.0f};
      derive_surface_values(v);
    }
    s.tris.push_back(t);
  }
  return s;
}

TEST(FramesRtlVsModel, ClippedStream) {
  const Input in = hardware_input(clipping_stream(160, 120));
  const Result model = run_model(in);
  EXPECT_GT(model.counts.clip_clipped, 5u);
  EXPECT_GT(model.counts.clip_rejected, 2u);
  EXPECT_GT(model.counts.clip_accepted, 0u);
  EXPECT_GT(model.counts.clip_emitted, model.counts.clip_accepted + model.counts.clip_clipped);
  EXPECT_GT(model.counts.fragments, 1000u);
  EXPECT_EQ(model.counts.triangles_in, in.triangles());
  for (const StallPlan& stalls : {StallPlan{}, StallPlan{.input_gap = 0.3, .output_stall = 0.3, .seed = 11}}) {
    SCOPED_TRACE(stalls.input_gap > 0 ? "with stalls" : "no stalls");
    Result rtl;
    try {
      rtl = run_rtl_checked(in, stalls);
    } catch (const StageMismatch& m) {
      FAIL() << "RTL and model differ: " << m.what();
    }
    expect_same_frame(model.frame, rtl.frame);
    expect_same_counts(model.counts, rtl.counts);
  }
}

}  // namespace
}  // namespace rs::test
