// Directed whole-core frames for what the scenes exercise only by chance,
// each checked three ways: RTL against model beat for beat (StageChecker)
// and frame for frame, and both against a fixed expectation computed here
// from the geometry alone (a bug in RTL and model alike agrees with itself):
//
// * LESS, not LEQUAL: identical coplanar triangles drawn one after the other
//   (the second fails at every pixel, the first's colour stays), and
//   constant-depth triangles one LSB nearer and farther than the stored depth.
// * The fast clear: after a frame is drawn and cleared with other clear
//   values, pixels not written since the clear hold the new clear depth and
//   colour, whatever the memories kept from before (a fragment at the clear
//   depth fails, one LSB nearer passes, tile by tile and bit by bit); and the
//   forwarding right after a clear (the last write before it is forgotten, a
//   forwarded pixel counts as written).
// * The depth unit's forwarding: rows of long one-row slivers, each starting
//   at the pixel where the one before it ends, so that the last fragment of
//   one triangle and the first of the next reach rs_depth in consecutive
//   clocks at the same pixel (the second reads the memory in the clock the
//   first writes it: only the forwarded write has the new depth), with depths
//   rising, falling and equal across each joint. The test counts in the RTL
//   run that these back-to-back same-pixel fragments really happen.
//
// The geometry is exact: w = 8 at every vertex and a power-of-two viewport,
// so the viewport's X, Y are the subpixel coordinates chosen here, and each Z
// is the correctly rounded projection (round half up of (z / w + 1) / 2 of
// 2^24 - 1), computed here exactly. No pixel centre lies on an edge, so
// coverage is the strict inside test of exact edge functions.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "frames_common.hpp"
#include "host/to_hardware.hpp"

namespace rs::test {
namespace {

constexpr int kW = 128, kH = 64;
constexpr uint32_t kDepthMax = (uint32_t(1) << fmt::DEPTH_BITS) - 1;
constexpr uint32_t kClearColor = 0xFF000000u;  // rs::make_cfg(): opaque black, depth kDepthMax
constexpr int64_t kWf = int64_t(8) << fmt::CLIP_FRAC_BITS;  // w = 8, in clip-space LSBs
constexpr int64_t kSub = int64_t(1) << fmt::SUBPIX_BITS;     // subpixels per pixel
// X = (x / w + 1) W / 2: one subpixel is this many clip-space LSBs, exactly.
static_assert((2 * kWf) % (kW * kSub) == 0 && (2 * kWf) % (kH * kSub) == 0);
constexpr int64_t kClipPerSubX = 2 * kWf / (kW * kSub);
constexpr int64_t kClipPerSubY = 2 * kWf / (kH * kSub);

// A vertex in screen space: subpixels (row 0 at the top) and UNORM24 depth.
struct Vtx {
  int64_t x, y;
  uint32_t z;
};

// The exact projection of clip z (w = 8) to UNORM24, rounded half up.
uint32_t projected_depth(int64_t z) {
  const __int128 n = __int128(z + kWf) * kDepthMax, d = 2 * __int128(kWf);
  return uint32_t((2 * n + d) / (2 * d));
}

// A clip z whose projection is exactly `depth`.
int64_t clip_z(uint32_t depth) {
  const int64_t z0 = int64_t((__int128(depth) * 2 * kWf) / kDepthMax) - kWf;
  for (int64_t z = z0 - 4; z <= z0 + 4; ++z)
    if (z >= -kWf && z <= kWf && projected_depth(z) == depth) return z;
  throw std::logic_error("no clip z projects to depth " + std::to_string(depth));
}

uint32_t rgba8(uint32_t r, uint32_t g, uint32_t b, uint32_t a = 255) { return r | g << 8 | b << 16 | a << 24; }

// One triangle of one colour (RGBA8 as the colour buffer holds it).
struct Tri {
  std::array<Vtx, 3> v;
  uint32_t color;
};

fmt::clip_tri_t to_clip_tri(const Tri& t, uint64_t id) {
  fmt::clip_tri_t c;
  c.tri_id = id;
  for (int i = 0; i < 3; ++i) {
    c.v[i].x = t.v[i].x * kClipPerSubX - kWf;
    c.v[i].y = kWf - t.v[i].y * kClipPerSubY;
    c.v[i].z = clip_z(t.v[i].z);
    c.v[i].w = kWf;
    // The other vertex rows, if the attribute set has any: a quarter of full scale per vertex.
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
      c.v[i].attr[k] = attr_from_vertex(k) ? attr_vtx_one(k) / 4 * uint64_t(i + 1) : 0;
    for (size_t k = 0; k < 4; ++k)  // 8.16: exactly the UNORM8 value, so the fragment carries it unrounded
      c.v[i].attr[COLOR_ROWS[k]] = uint64_t((t.color >> (8 * k)) & 0xFF) << fmt::ATTR_VTX_FRAC[COLOR_ROWS[k]];
  }
  return c;
}

Input make_input(const std::vector<Tri>& tris) {
  ClipStream s;
  s.width = kW;
  s.height = kH;
  s.first_state().cull = fmt::cull_mode_e::CullNone;
  Input in;
  in.cfg = make_cfg(s);
  for (size_t i = 0; i < tris.size(); ++i) in.beats.push_back(fmt::clip_beat_t::from_prim(to_clip_tri(tris[i], i)));
  return in;
}

// The pixels whose centres are strictly inside t, row by row. A centre on an
// edge would bring in the top-left rule: the geometry here avoids it, and
// this checks that it does.
std::vector<std::pair<int, int>> coverage(const std::array<Vtx, 3>& v) {
  std::vector<std::pair<int, int>> px;
  auto edge = [&](int a, int b, int64_t x, int64_t y) {
    return (v[b].x - v[a].x) * (y - v[a].y) - (v[b].y - v[a].y) * (x - v[a].x);
  };
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int64_t cx = kSub * x + kSub / 2, cy = kSub * y + kSub / 2;
      const int64_t e[3] = {edge(0, 1, cx, cy), edge(1, 2, cx, cy), edge(2, 0, cx, cy)};
      const bool pos = e[0] > 0 && e[1] > 0 && e[2] > 0, neg = e[0] < 0 && e[1] < 0 && e[2] < 0;
      if (pos || neg) {
        px.push_back({x, y});
      } else if ((e[0] == 0 || e[1] == 0 || e[2] == 0) && ((e[0] >= 0 && e[1] >= 0 && e[2] >= 0) ||
                                                            (e[0] <= 0 && e[1] <= 0 && e[2] <= 0))) {
        throw std::logic_error("test geometry: the centre of pixel (" + std::to_string(x) + ", " +
                               std::to_string(y) + ") is on an edge");
      }
    }
  return px;
}

// The frame LESS must give for triangles of constant depth, drawn in order
// into a cleared frame: at each covered pixel a fragment passes when its
// depth is below the stored one, and then writes depth, colour and id.
struct Expected {
  Frame frame{kW, kH};
  uint64_t fragments = 0, pass = 0, fail = 0;
  explicit Expected(uint32_t clear_color = kClearColor, uint32_t clear_depth = kDepthMax) {
    std::fill(frame.color.begin(), frame.color.end(), clear_color);
    std::fill(frame.depth.begin(), frame.depth.end(), clear_depth);
  }
  void draw(const Tri& t, uint64_t id) {
    if (t.v[0].z != t.v[1].z || t.v[0].z != t.v[2].z) throw std::logic_error("Expected: constant depth only");
    for (auto [x, y] : coverage(t.v)) {
      const size_t i = frame.index(x, y);
      ++frame.overdraw[i];
      ++fragments;
      if (t.v[0].z < frame.depth[i]) {
        frame.depth[i] = t.v[0].z;
        frame.color[i] = t.color;
        frame.ids[i] = uint32_t(id + 1);
        ++pass;
      } else {
        ++fail;
      }
    }
  }
};

Expected expected_frame(const std::vector<Tri>& tris, uint32_t clear_color = kClearColor,
                        uint32_t clear_depth = kDepthMax) {
  Expected e(clear_color, clear_depth);
  for (size_t i = 0; i < tris.size(); ++i) e.draw(tris[i], i);
  return e;
}

// One engine's frame and counts against the fixed expectation.
void expect_frame_is(const Expected& want, const Frame& got, const CoreCounts& counts, const char* engine) {
  SCOPED_TRACE(engine);
  ASSERT_EQ(got.width, kW);
  ASSERT_EQ(got.height, kH);
  EXPECT_EQ(first_plane_diff("colour", want.frame, got, want.frame.color, got.color), "");
  EXPECT_EQ(first_plane_diff("depth", want.frame, got, want.frame.depth, got.depth), "");
  EXPECT_EQ(first_plane_diff("ids", want.frame, got, want.frame.ids, got.ids), "");
  EXPECT_EQ(first_plane_diff("overdraw", want.frame, got, want.frame.overdraw, got.overdraw), "");
  EXPECT_EQ(counts.fragments, want.fragments);
  EXPECT_EQ(counts.depth_pass, want.pass);
  EXPECT_EQ(counts.depth_fail, want.fail);
}

// The StageChecker, keeping going after a difference (so that the frames of
// a failing run can still be compared with the expectation), and counting
// fragments that enter rs_depth in the clock right after one at the same
// pixel: those whose stored depth only the forwarding path has.
class TimingChecker : public StageChecker {
 public:
  TimingChecker(const fmt::cfg_t& cfg, const CoreSim& sim)
      : StageChecker(cfg, [&sim] { return sim.cycle(); }, OnMismatch::KeepGoing), sim_(sim) {}
  void frag(const fmt::frag_beat_t& b) override {
    if (b.kind != fmt::beat_kind_e::BeatPrim) return StageChecker::frag(b);
    const fmt::frag_t& f = b.prim;
    const uint64_t now = sim_.cycle();
    if (any_ && now == last_cycle_ + 1 && f.x == last_.x && f.y == last_.y) {
      ++back_to_back_;
      joints_.push_back({int(f.x), int(f.y)});
    }
    any_ = true;
    last_cycle_ = now;
    last_ = f;
    StageChecker::frag(b);
  }
  uint64_t back_to_back() const { return back_to_back_; }
  const std::vector<std::pair<int, int>>& joints() const { return joints_; }

 private:
  const CoreSim& sim_;
  bool any_ = false;
  uint64_t last_cycle_ = 0;
  fmt::frag_t last_{};
  uint64_t back_to_back_ = 0;
  std::vector<std::pair<int, int>> joints_;
};

struct RtlRun {
  Result r;
  uint64_t back_to_back = 0;
  std::vector<std::pair<int, int>> joints;
};

// The RTL with the checker attached. The checker's first difference, if
// any, is a failure here (after the run, which goes on to the end).
RtlRun run_rtl(const Input& in, const StallPlan& stalls = {}) {
  CoreSim sim(in.cfg);
  RtlRun run;
  run.r.clear_cycles = sim.clear();
  TimingChecker checker(in.cfg, sim);
  run.r.cycles = sim.draw(in.beats, &checker, stalls);
  checker.finish();
  if (checker.first_mismatch()) ADD_FAILURE() << "RTL and model differ: " << checker.first_mismatch()->what();
  run.r.beats = checker.beats_checked();
  run.r.counts = sim.counts();
  run.r.frame = sim.frame();
  run.back_to_back = checker.back_to_back();
  run.joints = checker.joints();
  return run;
}

// ---------------------------------------------------------------------------
// LESS: coplanar triangles

// A triangle over much of the viewport with a depth gradient, vertices off
// the subpixel grid's centres (no centre on an edge).
std::array<Vtx, 3> big_tri(uint32_t z0, uint32_t z1, uint32_t z2) {
  return {Vtx{kSub * 5 + 37, kSub * 3 + 11, z0}, Vtx{kSub * 120 + 201, kSub * 20 + 90, z1},
          Vtx{kSub * 30 + 77, kSub * 60 + 3, z2}};
}

// Two identical triangles, the second in another colour: it arrives at
// every pixel with exactly the depth the first wrote there, so under LESS
// every one of its fragments fails and the first's colour stays at every
// covered pixel; under LEQUAL the second would paint over all of it.
TEST(DirectedFrames, CoplanarSecondTriangleFailsEverywhere) {
  const std::array<Vtx, 3> v = big_tri(0x200000, 0x9ABCDE, 0x555555);
  const uint32_t red = rgba8(255, 0, 0), green = rgba8(0, 255, 0);
  const Input in = make_input({{v, red}, {v, green}});
  const std::vector<std::pair<int, int>> covered = coverage(v);
  ASSERT_GT(covered.size(), 2000u) << "the triangle covers much of the viewport";
  const uint64_t n = covered.size();

  const Result model = run_model(in);
  const RtlRun rtl = run_rtl(in);
  expect_same_frame(model.frame, rtl.r.frame);
  expect_same_counts(model.counts, rtl.r.counts);

  for (const auto& [engine, frame, counts] :
       {std::tuple<const char*, const Frame&, const CoreCounts&>{"model", model.frame, model.counts},
        std::tuple<const char*, const Frame&, const CoreCounts&>{"rtl", rtl.r.frame, rtl.r.counts}}) {
    SCOPED_TRACE(engine);
    // Both triangles cover exactly the pixels the edge functions say, once each.
    EXPECT_EQ(counts.triangles_drawn, 2u);
    EXPECT_EQ(counts.fragments, 2 * n);
    EXPECT_EQ(counts.depth_pass, n) << "the first triangle passes at every pixel it covers";
    EXPECT_EQ(counts.depth_fail, n) << "the second triangle's fragments all fail (LESS: equal depth fails)";
    std::vector<uint32_t> want_overdraw(size_t(kW) * kH, 0);
    for (auto [x, y] : covered) want_overdraw[frame.index(x, y)] = 2;
    EXPECT_EQ(first_plane_diff("overdraw", frame, frame, want_overdraw, frame.overdraw), "");
    int bad = 0;
    for (auto [x, y] : covered) {
      const size_t i = frame.index(x, y);
      if ((frame.color[i] != red || frame.ids[i] != 1u) && ++bad <= 5)
        ADD_FAILURE() << "pixel (" << x << ", " << y << "): colour 0x" << std::hex << frame.color[i] << std::dec
                      << ", id " << frame.ids[i] << "; the first triangle's red (id 1) must stay";
      // The depth the first triangle wrote: between its vertices' depths (within the 1 LSB of rounding).
      if ((frame.depth[i] < 0x200000u - 1 || frame.depth[i] > 0x9ABCDEu + 1) && ++bad <= 5)
        ADD_FAILURE() << "pixel (" << x << ", " << y << "): depth " << frame.depth[i]
                      << " is outside the vertices' range";
    }
    EXPECT_EQ(bad, 0) << "covered pixels without the first triangle's colour or depth";
  }
}

// Constant-depth copies of one triangle, each against the depth the one
// before left: equal fails, one LSB farther fails, one LSB nearer passes
// (then equal to that fails again). Fixed expectations for every plane.
TEST(DirectedFrames, CoplanarOneLsbNearerAndFarther) {
  const uint32_t d = 0x6789AB;
  auto tri = [](uint32_t z, uint32_t color) { return Tri{big_tri(z, z, z), color}; };
  const std::vector<Tri> tris = {
      tri(d, rgba8(255, 0, 0)),        // 0: passes against the clear
      tri(d, rgba8(0, 255, 0)),        // 1: equal: fails
      tri(d + 1, rgba8(0, 0, 255)),    // 2: one LSB farther: fails
      tri(d - 1, rgba8(255, 255, 0)),  // 3: one LSB nearer: passes, writes d - 1
      tri(d - 1, rgba8(0, 255, 255)),  // 4: equal to that: fails
      tri(d, rgba8(255, 0, 255)),      // 5: one LSB farther than that: fails
  };
  const Input in = make_input(tris);
  const Expected want = expected_frame(tris);
  const uint64_t n = coverage(tris[0].v).size();
  ASSERT_GT(n, 2000u);
  ASSERT_EQ(want.pass, 2 * n);  // the expectation itself: triangles 0 and 3 pass, the rest fail
  ASSERT_EQ(want.fail, 4 * n);
  const Result model = run_model(in);
  const RtlRun rtl = run_rtl(in);
  expect_frame_is(want, model.frame, model.counts, "model");
  expect_frame_is(want, rtl.r.frame, rtl.r.counts, "rtl");
  expect_same_frame(model.frame, rtl.r.frame);
  expect_same_counts(model.counts, rtl.r.counts);
}

// ---------------------------------------------------------------------------
// Forwarding: back-to-back fragments at one pixel

// A one-row sliver covering exactly the pixels [x0, x1] of row y: its left
// edge a quarter pixel left of centre x0, its apex a quarter pixel right of
// centre x1, a quarter pixel above and below the row's centres.
Tri sliver(int x0, int x1, int y, uint32_t z, uint32_t color) {
  return Tri{{Vtx{kSub * x0 + kSub / 4, kSub * y + kSub / 4, z}, Vtx{kSub * x1 + 3 * kSub / 4, kSub * y + kSub / 2, z},
              Vtx{kSub * x0 + kSub / 4, kSub * y + 3 * kSub / 4, z}},
             color};
}

struct ChainScene {
  std::vector<Tri> tris;
  std::vector<std::pair<int, int>> joints;  // pixels where a sliver starts on the last pixel of the one before it
  int nearer = 0, equal = 0, farther = 0;   // the later sliver's depth at the joints, against the earlier's
};

// Rows of slivers, each starting where the last ended, with the depth
// stepping across each joint by one of `steps` in turn: nearer (the later
// fragment passes against the forwarded depth), equal and farther (it fails:
// without forwarding it would compare with the cleared memory and pass).
// Slivers are 20 to 30 pixels long: longer than the front end takes for a
// triangle (one a clock), so the span FIFO always holds the next sliver's span
// when one ends, and rs_interp sends its first fragment in the next clock.
// Then a few one-pixel triangles at two pixels, rising and falling, each pixel
// every second triangle: its fragments reach rs_depth two clocks apart, not
// back to back.
ChainScene chain_scene() {
  static const int kLengths[] = {24, 20, 27, 22, 30, 21, 25, 23, 28, 20, 26};
  static const int64_t kSteps[] = {-1, 0, +1, -1000, +77, 0, -3, +1, -1, +5000, 0, -2};
  struct Row {
    int y;
    uint32_t z;
  };
  // The last rows start at the ends of the depth range: down to 0 (and equal
  // at 0), up to one below the cleared value.
  const Row rows[] = {{2, 0x400000}, {6, 0x123456}, {10, 0xABCDEF}, {14, 0x000800},
                      {18, 0x7FFFFF}, {22, 3},      {26, kDepthMax - 5100}};
  ChainScene s;
  size_t li = 0, si = 0;
  uint32_t color = 0;
  for (const Row& r : rows) {
    int x0 = 1;
    int64_t z = r.z;
    bool first = true;
    for (;;) {
      const int len = kLengths[li++ % std::size(kLengths)];
      const int x1 = x0 + len - 1;
      if (x1 > kW - 2) break;
      if (!first) {
        const int64_t before = z;
        z = std::clamp<int64_t>(z + kSteps[si++ % std::size(kSteps)], 0, kDepthMax - 1);
        s.joints.push_back({x0, r.y});
        ++(z < before ? s.nearer : z == before ? s.equal : s.farther);
      }
      ++color;
      s.tris.push_back(sliver(x0, x1, r.y, uint32_t(z), rgba8(color * 37 & 0xFF, color * 91 & 0xFF, color)));
      first = false;
      x0 = x1;  // the next sliver starts on this one's last pixel
    }
  }
  // One-pixel triangles at (40, 40) and (41, 40), alternating, depths up and down.
  const uint32_t dots[] = {5000, 5000, 4999, 5001, 4999, 4998, 4998, 7000, 1, 0, 0, 1};
  for (size_t k = 0; k < std::size(dots); ++k) {
    const int64_t x = 40 + int64_t(k % 2), y = 40;
    const Vtx a{kSub * x + 100, kSub * y + 100, dots[k]}, b{kSub * x + 160, kSub * y + 128, dots[k]},
        c{kSub * x + 100, kSub * y + 156, dots[k]};
    s.tris.push_back(Tri{{a, b, c}, rgba8(200, uint32_t(k), 100)});
  }
  return s;
}

TEST(DirectedFrames, ChainedSliversBackToBackSamePixel) {
  const ChainScene scene = chain_scene();
  ASSERT_GE(scene.joints.size(), 25u);
  // The premise of the geometry: each sliver covers exactly its designed
  // pixels, consecutive slivers of a row share exactly one.
  for (size_t i = 0; i + 1 < scene.tris.size(); ++i) {
    const auto a = coverage(scene.tris[i].v), b = coverage(scene.tris[i + 1].v);
    ASSERT_FALSE(a.empty());
    if (a.front().second == b.front().second && a.size() > 1) {
      ASSERT_EQ(a.back(), b.front()) << "sliver " << i;
    }
  }
  const Input in = make_input(scene.tris);
  const Expected want = expected_frame(scene.tris);
  // The joints go all ways: at some the later fragment passes, at others it
  // fails (equal or farther) where it would pass against the cleared memory.
  ASSERT_GE(scene.nearer, 5);
  ASSERT_GE(scene.equal, 5);
  ASSERT_GE(scene.farther, 5);
  ASSERT_GE(want.fail, uint64_t(scene.equal + scene.farther));

  const Result model = run_model(in);
  expect_frame_is(want, model.frame, model.counts, "model");

  const RtlRun rtl = run_rtl(in);
  expect_frame_is(want, rtl.r.frame, rtl.r.counts, "rtl");
  expect_same_frame(model.frame, rtl.r.frame);
  expect_same_counts(model.counts, rtl.r.counts);
  // Not thin: at every joint, and only there, the second fragment entered
  // rs_depth in the clock right after the first (a one-pixel triangle's pixel
  // comes again two triangles later).
  EXPECT_EQ(rtl.back_to_back, scene.joints.size()) << "back-to-back same-pixel fragments in the RTL run";
  EXPECT_EQ(rtl.joints, scene.joints) << "the pixels where they happened";

  // With random input gaps and colour-write back-pressure the same frame;
  // a stalled pixel write holds the next fragment until it leaves, so
  // back-to-back fragments still happen.
  for (uint32_t seed : {3u, 4u}) {
    SCOPED_TRACE("stalls, seed " + std::to_string(seed));
    StallPlan stalls;
    stalls.input_gap = 0.3;
    stalls.output_stall = 0.3;
    stalls.seed = seed;
    const RtlRun stalled = run_rtl(in, stalls);
    expect_frame_is(want, stalled.r.frame, stalled.r.counts, "rtl with stalls");
    EXPECT_GT(stalled.back_to_back, scene.joints.size() / 2);
    EXPECT_GT(stalled.r.cycles, rtl.r.cycles) << "the stalls happened";
  }
}

// ---------------------------------------------------------------------------
// The fast clear: a frame drawn, cleared with other clear values, drawn again

// Both engines draw `first` with the default render state, clear with
// `clear_color` and `clear_depth`, and draw `second`; the RTL with a
// TimingChecker on the second draw. The second frame of each.
struct Redraw {
  Result model;
  RtlRun rtl;
};

// Two triangles of one depth and colour covering the whole viewport, their
// vertices well inside the guard band (no clipping) and off the pixel centres.
std::vector<Tri> cover_viewport(uint32_t z, uint32_t color) {
  const Vtx a{-kSub * 20 + 3, -kSub * 20 + 5, z}, b{kSub * 150 + 7, -kSub * 20 + 5, z},
      c{kSub * 150 + 7, kSub * 80 + 9, z}, d{-kSub * 20 + 3, kSub * 80 + 9, z};
  return {Tri{{a, b, c}, color}, Tri{{a, c, d}, color}};
}

Redraw draw_clear_draw(const std::vector<Tri>& first, const std::vector<Tri>& second, uint32_t clear_color,
                       uint32_t clear_depth) {
  const Input in1 = make_input(first), in2 = make_input(second);
  fmt::cfg_t cfg2 = in2.cfg;
  cfg2.clear_color = clear_color;
  cfg2.clear_depth = clear_depth;
  Redraw r;
  {
    ModelCore m(in1.cfg);
    m.clear();
    for (const auto& t : in1.beats) m.draw(t);
    m.set_cfg(cfg2);
    m.clear();
    const CoreCounts before = m.counts();
    for (const auto& t : in2.beats) m.draw(t);
    r.model.frame = m.frame();
    r.model.counts = m.counts();
    r.model.counts.fragments -= before.fragments;  // the second draw's alone
    r.model.counts.depth_pass -= before.depth_pass;
    r.model.counts.depth_fail -= before.depth_fail;
  }
  CoreSim sim(in1.cfg);
  sim.clear();
  {
    TimingChecker checker(in1.cfg, sim);
    sim.draw(in1.beats, &checker);
    checker.finish();
    if (checker.first_mismatch()) ADD_FAILURE() << "first draw: RTL and model differ: " << checker.first_mismatch()->what();
  }
  const CoreCounts before = sim.counts();
  sim.set_cfg(cfg2);
  r.rtl.r.clear_cycles = sim.clear();
  TimingChecker checker(cfg2, sim);
  r.rtl.r.cycles = sim.draw(in2.beats, &checker);
  checker.finish();
  if (checker.first_mismatch()) ADD_FAILURE() << "second draw: RTL and model differ: " << checker.first_mismatch()->what();
  r.rtl.r.counts = sim.counts();
  r.rtl.r.counts.fragments -= before.fragments;
  r.rtl.r.counts.depth_pass -= before.depth_pass;
  r.rtl.r.counts.depth_fail -= before.depth_fail;
  r.rtl.r.frame = sim.frame();
  r.rtl.back_to_back = checker.back_to_back();
  r.rtl.joints = checker.joints();
  return r;
}

// A first frame leaves near depths (0x100000) in the depth memory over most
// of the viewport and red in the colour memory; the clear sets depth D and
// blue. Then at pixels not written since the clear: a triangle at D fails
// everywhere (equal to the clear depth), one at D - 1 passes everywhere
// (against the stale memory it would fail), one at D - 1 again fails (equal
// to that write); a triangle overlapping the first ones partly, cutting
// through their tiles, at D - 2 passes where it is over them and where it is
// not; one at D + 1 fails everywhere. Everything not drawn since the clear
// reads back blue and D, though the memories hold red and 0x100000 there.
TEST(DirectedFrames, ClearedPixelsHoldTheNewClearDepth) {
  const uint32_t D = 0x6789AB, blue = rgba8(0, 0, 255), red = rgba8(255, 0, 0);
  const std::vector<Tri> first = cover_viewport(0x100000, red);
  auto at = [](const std::array<Vtx, 3>& v, uint32_t z) {
    std::array<Vtx, 3> w = v;
    for (auto& p : w) p.z = z;
    return w;
  };
  const std::array<Vtx, 3> a = big_tri(0, 0, 0);
  const std::array<Vtx, 3> b = {Vtx{kSub * 60 + 21, kSub * 1 + 45, 0}, Vtx{kSub * 126 + 99, kSub * 50 + 3, 0},
                                Vtx{kSub * 70 + 13, kSub * 62 + 201, 0}};
  const std::vector<Tri> second = {
      {at(a, D), rgba8(0, 255, 0)},        // 0: equal to the clear depth: fails
      {at(a, D - 1), rgba8(255, 255, 0)},  // 1: one LSB nearer: passes
      {at(a, D - 1), rgba8(0, 255, 255)},  // 2: equal to that: fails
      {at(b, D - 2), rgba8(255, 0, 255)},  // 3: nearer than both: passes over 1 and beside it
      {at(b, D + 1), rgba8(9, 9, 9)},      // 4: farther than the clear depth: fails
  };
  const Expected want = expected_frame(second, blue, D);
  const uint64_t na = coverage(a).size(), nb = coverage(b).size();
  ASSERT_GT(na, 2000u);
  ASSERT_GT(nb, 1000u);
  ASSERT_EQ(want.pass, na + nb);  // the expectation itself: triangles 1 and 3 pass everywhere
  // Stale memory everywhere the second draw goes: the first frame covered it all.
  const Expected stale = expected_frame(first);
  for (const Tri& t : second)
    for (auto [x, y] : coverage(t.v)) ASSERT_EQ(stale.frame.depth[stale.frame.index(x, y)], 0x100000u);
  size_t untouched = 0;
  for (size_t i = 0; i < want.frame.ids.size(); ++i) untouched += want.frame.ids[i] == 0;
  ASSERT_GT(untouched, 2000u) << "pixels not drawn since the clear";

  const Redraw r = draw_clear_draw(first, second, blue, D);
  EXPECT_EQ(r.rtl.r.clear_cycles, fast_clear_cycles(kW, kH));
  expect_frame_is(want, r.model.frame, r.model.counts, "model");
  expect_frame_is(want, r.rtl.r.frame, r.rtl.r.counts, "rtl");
  expect_same_frame(r.model.frame, r.rtl.r.frame);
}

// Right after a clear, at one pixel, back to back: the first frame ends
// with a one-row sliver whose last fragment writes (1, 2) at a near depth
// (it stays in the depth unit's forwarding register, and in the memory);
// after the clear the chained slivers of the forwarding test start on that
// very pixel. Its first fragment must see the clear depth (the stale write
// would fail it), and at every joint the second fragment the depth the
// first just wrote: forwarded, and written though the flag word it read in
// that clock still says "not written since the clear" (equal and farther
// joints fail; against the clear depth they would pass). Under the chain,
// the first frame left near depths everywhere (they would fail it all).
TEST(DirectedFrames, BackToBackSamePixelRightAfterAClear) {
  const ChainScene scene = chain_scene();
  std::vector<Tri> first = cover_viewport(0x000100, rgba8(255, 0, 0));
  first.push_back(sliver(0, 1, 2, 0x000010, rgba8(1, 2, 3)));
  ASSERT_EQ(coverage(first.back().v).back(), std::make_pair(1, 2)) << "the first frame's last fragment";
  ASSERT_EQ(coverage(scene.tris[0].v).front(), std::make_pair(1, 2)) << "the second frame's first fragment";
  const uint32_t white = rgba8(255, 255, 255);
  const Expected want = expected_frame(scene.tris, white, kDepthMax);
  const Redraw r = draw_clear_draw(first, scene.tris, white, kDepthMax);
  expect_frame_is(want, r.model.frame, r.model.counts, "model");
  expect_frame_is(want, r.rtl.r.frame, r.rtl.r.counts, "rtl");
  expect_same_frame(r.model.frame, r.rtl.r.frame);
  EXPECT_EQ(r.rtl.back_to_back, scene.joints.size()) << "back-to-back same-pixel fragments in the RTL run";
  EXPECT_EQ(r.rtl.joints, scene.joints);
  EXPECT_EQ(want.frame.ids[want.frame.index(1, 2)], 1u) << "the chain's first sliver passes at (1, 2)";
}

}  // namespace
}  // namespace rs::test
