// Shared helpers of the frame tests: a scene as hardware input, the model's
// frame, the RTL's frame checked beat by beat, and readable comparisons.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core_sim.hpp"
#include "host/scenes.hpp"
#include "host/to_hardware.hpp"
#include "rs_core.hpp"
#include "stage_checker.hpp"
#include "../test_files.hpp"

namespace rs::test {

// A scene (or any clip-space stream) in the form the hardware receives:
// each draw's state token, then its triangles.
struct Input {
  fmt::cfg_t cfg;
  std::vector<fmt::clip_beat_t> beats;
  host::TexPacking tex;  // the stream's textures, loaded into both engines before the clear
  size_t triangles() const {
    size_t n = 0;
    for (const auto& b : beats) n += b.kind == fmt::beat_kind_e::BeatPrim;
    return n;
  }
};

inline Input hardware_input(const ClipStream& s) {
  Input in;
  in.cfg = make_cfg(s);
  in.beats = to_hardware(s, in.cfg);
  in.tex = texture_packing(s);
  return in;
}

inline Input scene_input(const std::string& name, int w, int h) { return hardware_input(build_scene(name, w, h)); }

// The cycles of the fast clear of a w x h viewport, one per tile of
// CLEAR_TILE_DIM x CLEAR_TILE_DIM pixels it touches: ceil(w / DIM) x ceil(h / DIM).
inline uint64_t fast_clear_cycles(uint64_t w, uint64_t h) {
  const uint64_t dim = uint64_t(fmt::CLEAR_TILE_DIM);
  return ((w + dim - 1) / dim) * ((h + dim - 1) / dim);
}

// What one engine made of a stream.
struct Result {
  Frame frame;
  CoreCounts counts;
  uint64_t clear_cycles = 0;  // RTL only
  uint64_t cycles = 0;        // RTL only
  uint64_t beats = 0;         // RTL only: stream beats the checker compared
  ClipTiming clip;            // RTL only: what the clipper cost
};

inline Result run_model(const Input& in) {
  ModelCore m(in.cfg);
  if (!in.tex.writes.empty()) m.load_textures(in.tex);
  m.clear();
  for (const auto& t : in.beats) m.draw(t);
  Result r;
  r.frame = m.frame();
  r.counts = m.counts();
  return r;
}

// Runs the RTL with a StageChecker on every beat. A StageMismatch (or a
// missing beat found by finish()) propagates to the caller.
inline Result run_rtl_checked(const Input& in, const StallPlan& stalls = {}) {
  CoreSim sim(in.cfg);
  if (!in.tex.writes.empty()) sim.load_textures(in.tex);
  Result r;
  r.clear_cycles = sim.clear();
  StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
  if (!in.tex.writes.empty()) checker.load_textures(in.tex);
  r.cycles = sim.draw(in.beats, &checker, stalls);
  checker.finish();
  r.beats = checker.beats_checked();
  r.counts = sim.counts();
  r.clip = sim.clip_timing();
  r.frame = sim.frame();
  return r;
}

// The index of a tap_unit line of rs_formats.def by its unit's name, -1 if none.
inline int unit_index(const char* name) {
  for (int i = 0; i < fmt::NUM_TAP_UNITS; ++i)
    if (std::string(fmt::TAP_UNITS[size_t(i)].name) == name) return i;
  return -1;
}

// A stall plan of input gaps and output stalls with a seed.
inline StallPlan stalls_of(double input_gap, double output_stall, uint32_t seed) {
  StallPlan p;
  p.input_gap = input_gap;
  p.output_stall = output_stall;
  p.seed = seed;
  return p;
}

// First difference of two planes, for a failure message that is readable
// (gtest would otherwise print two vectors of 300k entries).
inline std::string first_plane_diff(const char* plane, const Frame& a, const Frame& b, const std::vector<uint32_t>& pa,
                                    const std::vector<uint32_t>& pb) {
  if (pa.size() != pb.size()) return std::string(plane) + ": sizes differ";
  size_t n = 0, first = 0;
  for (size_t i = 0; i < pa.size(); ++i)
    if (pa[i] != pb[i] && n++ == 0) first = i;
  if (n == 0) return "";
  std::ostringstream m;
  m << plane << ": " << n << " pixels differ, first at (" << first % size_t(a.width) << ", "
    << first / size_t(a.width) << "): 0x" << std::hex << pa[first] << " vs 0x" << pb[first];
  (void)b;
  return m.str();
}

inline void expect_same_frame(const Frame& want, const Frame& got) {
  ASSERT_EQ(want.width, got.width);
  ASSERT_EQ(want.height, got.height);
  EXPECT_EQ(first_plane_diff("colour", want, got, want.color, got.color), "");
  EXPECT_EQ(first_plane_diff("depth", want, got, want.depth, got.depth), "");
  EXPECT_EQ(first_plane_diff("ids", want, got, want.ids, got.ids), "");
  EXPECT_EQ(first_plane_diff("overdraw", want, got, want.overdraw, got.overdraw), "");
}

inline void expect_same_counts(const CoreCounts& want, const CoreCounts& got) {
  EXPECT_TRUE(want == got) << "counts differ (see below, or a field added to CoreCounts)";
  EXPECT_EQ(want.triangles_in, got.triangles_in);
  EXPECT_EQ(want.clip_accepted, got.clip_accepted);
  EXPECT_EQ(want.clip_rejected, got.clip_rejected);
  EXPECT_EQ(want.clip_clipped, got.clip_clipped);
  EXPECT_EQ(want.clip_emitted, got.clip_emitted);
  EXPECT_EQ(want.dropped_range, got.dropped_range);
  EXPECT_EQ(want.culled_zero, got.culled_zero);
  EXPECT_EQ(want.culled_back, got.culled_back);
  EXPECT_EQ(want.dropped_box, got.dropped_box);
  EXPECT_EQ(want.triangles_drawn, got.triangles_drawn);
  EXPECT_EQ(want.rows, got.rows);
  EXPECT_EQ(want.spans, got.spans);
  EXPECT_EQ(want.fragments, got.fragments);
  EXPECT_EQ(want.depth_pass, got.depth_pass);
  EXPECT_EQ(want.depth_fail, got.depth_fail);
}

// The RTL on `in` under no stalls and two stall plans, each checked against
// the model at every stream boundary: the same frame and counts as `model`.
inline void expect_rtl_equals_model_under_stalls(const Input& in, const Result& model) {
  for (const StallPlan& p : {StallPlan{}, stalls_of(0.3, 0.3, 7), stalls_of(0.1, 0.6, 8)}) {
    SCOPED_TRACE("stalls " + std::to_string(p.input_gap) + "/" + std::to_string(p.output_stall));
    Result rtl;
    try {
      rtl = run_rtl_checked(in, p);
    } catch (const StageMismatch& m) {
      FAIL() << m.what();
    }
    expect_same_frame(model.frame, rtl.frame);
    expect_same_counts(model.counts, rtl.counts);
  }
}


}  // namespace rs::test
