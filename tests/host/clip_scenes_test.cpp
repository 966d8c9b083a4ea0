// The scenes made for the clipper and the depth buffer: "clip-stress" (the eye
// inside and beside objects) and "zfight" (the lecture's z-fighting). Both
// must reach the hardware (every vertex representable), and each must show
// what it is for: clip-stress every kind of clipper outcome and every plane
// crossed, zfight two planes the depth test separates near and not far.
#include "host/scenes.hpp"
#include "host/to_hardware.hpp"
#include "rs_core.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rs {
namespace {

// The viewports the other tests and the CLI use, and the extremes.
const std::vector<std::pair<int, int>> kSizes = {{640, 480}, {160, 120}, {1, 1}, {4096, 4096}, {300, 900}, {4096, 1}};

// Triangle index range [first, last) of each object of a scene, in draw order.
std::vector<std::pair<size_t, size_t>> object_ranges(const Scene& scene) {
  std::vector<std::pair<size_t, size_t>> r;
  size_t k = 0;
  for (const Object& o : scene.objects) {
    r.push_back({k, k + o.geometry->triangle_count()});
    k += o.geometry->triangle_count();
  }
  return r;
}

TEST(ClipScenes, EveryVertexRepresentable) {
  for (const char* name : {"clip-stress", "zfight"}) {
    for (auto [w, h] : kSizes) {
      SCOPED_TRACE(std::string(name) + " " + std::to_string(w) + "x" + std::to_string(h));
      const ClipStream s = build_scene(name, w, h);
      ASSERT_FALSE(s.tris.empty());
      EXPECT_EQ(s.first_state().cull, fmt::cull_mode_e::CullNone);
      std::vector<fmt::clip_tri_t> hw;
      ASSERT_NO_THROW(hw = triangles_of(to_hardware(s, make_cfg(s))));
      ASSERT_EQ(hw.size(), s.tris.size());
      // Within the accepted range with room to spare (not just by luck).
      double biggest = 0.0;
      for (const ClipTriangle& t : s.tris)
        for (const ClipVertex& v : t.v)
          for (int c = 0; c < 4; ++c) biggest = std::max(biggest, std::abs(v.pos[c]));
      EXPECT_LT(biggest, CLIP_INPUT_LIMIT / 16);
    }
  }
}

TEST(ClipStressScene, VerticesBehindTheEye) {
  const ClipStream s = build_scene("clip-stress", 640, 480);
  const auto hw = triangles_of(to_hardware(s, make_cfg(s)));
  size_t behind = 0, zero_or_behind_fixed = 0, total = 0, mixed = 0;
  for (size_t k = 0; k < s.tris.size(); ++k) {
    int neg = 0;
    for (int i = 0; i < 3; ++i) {
      ++total;
      if (s.tris[k].v[i].pos.w <= 0.0f) ++behind, ++neg;
      if (hw[k].v[i].w <= 0) ++zero_or_behind_fixed;
    }
    if (neg > 0 && neg < 3) ++mixed;  // a triangle reaching from behind the eye to in front of it
  }
  EXPECT_EQ(behind, zero_or_behind_fixed) << "the conversion does not move a vertex across the eye plane";
  EXPECT_GT(behind, total / 5) << behind << " of " << total;
  EXPECT_GT(mixed, 50u);
}

// What the clipper makes of the stream: all three outcomes, every clipping
// plane crossed by a triangle that is clipped, vertices outside two and three
// planes at once (the view volume's edges and corners), and the small sphere
// cut by the near plane.
TEST(ClipStressScene, ExercisesEveryClipperPath) {
  const Scene scene = clip_stress_scene(640, 480);
  const ClipStream s = build_scene("clip-stress", 640, 480);
  const auto hw = triangles_of(to_hardware(s, make_cfg(s)));
  const auto ranges = object_ranges(scene);
  ASSERT_EQ(ranges.size(), 4u);
  ASSERT_EQ(ranges.back().second, hw.size());

  std::array<size_t, 3> kinds{};
  std::array<size_t, fmt::CLIP_PLANES> crossed{};
  size_t max_planes_out = 0, emitted = 0, max_emitted = 0;
  std::array<size_t, 3> pebble{};  // accepted, rejected, clipped by the near plane
  for (size_t k = 0; k < hw.size(); ++k) {
    const ClipOutcome o = rs_clipper(hw[k]);
    ++kinds[size_t(o.kind)];
    emitted += o.tris.size();
    max_emitted = std::max(max_emitted, o.tris.size());
    const bool in_pebble = k >= ranges[3].first;
    if (in_pebble && o.kind != ClipKind::Clipped) ++pebble[o.kind == ClipKind::Accepted ? 0 : 1];
    if (o.kind != ClipKind::Clipped) continue;
    for (int p = 0; p < fmt::CLIP_PLANES; ++p) {
      int out = 0;
      for (const auto& v : hw[k].v) out += rs_clip_distance(fmt::clip_plane_e(p), v) < 0;
      if (out > 0 && out < 3) ++crossed[size_t(p)];
      if (in_pebble && fmt::clip_plane_e(p) == fmt::clip_plane_e::PlaneNear && out > 0 && out < 3) ++pebble[2];
    }
    for (const auto& v : hw[k].v) {
      size_t n = 0;
      for (int p = 0; p < fmt::CLIP_PLANES; ++p) n += rs_clip_distance(fmt::clip_plane_e(p), v) < 0;
      max_planes_out = std::max(max_planes_out, n);
    }
    for (const auto& t : o.tris) EXPECT_EQ(t.tri_id, hw[k].tri_id);
  }
  EXPECT_GT(kinds[size_t(ClipKind::Accepted)], 100u);
  EXPECT_GT(kinds[size_t(ClipKind::Rejected)], 100u);
  EXPECT_GT(kinds[size_t(ClipKind::Clipped)], 30u);
  for (int p = 0; p < fmt::CLIP_PLANES; ++p)
    EXPECT_GT(crossed[size_t(p)], 0u) << fmt::to_string(fmt::clip_plane_e(p)) << " never crossed";
  EXPECT_GE(max_planes_out, 3u) << "no vertex outside a corner of the clip volume";
  EXPECT_GE(max_emitted, 3u) << "no polygon of five or more vertices";
  EXPECT_GT(pebble[0], 0u) << "pebble: nothing in front of the near plane";
  EXPECT_GT(pebble[1], 0u) << "pebble: nothing behind the near plane";
  EXPECT_GT(pebble[2], 0u) << "pebble: not cut by the near plane";
  std::cout << "clip-stress 640x480: " << hw.size() << " triangles: accepted " << kinds[0] << ", rejected "
            << kinds[1] << ", clipped " << kinds[2] << "; emitted " << emitted << "; plane crossings";
  for (int p = 0; p < fmt::CLIP_PLANES; ++p)
    std::cout << " " << fmt::to_string(fmt::clip_plane_e(p)) << " " << crossed[size_t(p)];
  std::cout << "\n";
}

// Through the whole model: something is drawn, and nothing the clipper
// emits is refused by the viewport (its w > 0 and its x, y within range).
TEST(ClipStressScene, ModelDrawsEverythingTheClipperEmits) {
  for (auto [w, h] : std::vector<std::pair<int, int>>{{160, 120}, {640, 480}}) {
    const ClipStream s = build_scene("clip-stress", w, h);
    const fmt::cfg_t cfg = make_cfg(s);
    ModelCore m(cfg);
    m.clear();
    for (const auto& t : to_hardware(s, cfg)) m.draw(t);
    const CoreCounts& c = m.counts();
    EXPECT_EQ(c.dropped_range, 0u) << w << "x" << h;
    EXPECT_GT(c.triangles_drawn, 100u);
    EXPECT_GT(c.clip_emitted, c.clip_accepted);
    // Every pixel is covered: the eye is inside the dome.
    const Frame f = m.frame();
    EXPECT_EQ(std::count(f.ids.begin(), f.ids.end(), 0u), 0) << w << "x" << h;
  }
}

TEST(ZfightScene, SmallFrontToBackRatio) {
  const Scene scene = zfight_scene(640, 480);
  EXPECT_LE(scene.camera.fp / scene.camera.bp, 1e-4f);
  EXPECT_FALSE(scene.cull_back);
  ASSERT_EQ(scene.objects.size(), 2u);
  const float gap = scene.objects[1].transform.pos.y - scene.objects[0].transform.pos.y;
  EXPECT_GT(gap, 0.0f);
  EXPECT_LT(gap, 0.01f);
}

// Rendered by the model: near the eye (bottom of the screen) the upper, blue
// plane hides the red one everywhere; far away (just below the horizon) the
// depth test cannot separate them and both show, in stripes.
TEST(ZfightScene, SeparatedNearFightingFar) {
  const int W = 320, H = 240;
  const Scene scene = zfight_scene(W, H);
  const ClipStream s = build_scene("zfight", W, H);
  const size_t red_end = scene.objects[0].geometry->triangle_count();
  const fmt::cfg_t cfg = make_cfg(s);
  ModelCore m(cfg);
  m.clear();
  for (const auto& t : to_hardware(s, cfg)) m.draw(t);
  const Frame f = m.frame();
  // Per row: pixels of the sky (no triangle), the red plane, the blue plane.
  std::vector<std::array<int, 3>> rows(H);
  int horizon = -1;  // first row without sky
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      const uint32_t id = f.ids[size_t(f.index(x, y))];
      ++rows[size_t(y)][id == 0 ? 0 : id <= red_end ? 1 : 2];
    }
    if (horizon < 0 && rows[size_t(y)][0] == 0) horizon = y;
  }
  ASSERT_GT(horizon, 0);
  ASSERT_LT(horizon, H / 2);
  // Near: the bottom third of the screen is blue.
  for (int y = 2 * H / 3; y < H; ++y) EXPECT_EQ(rows[size_t(y)][1], 0) << "red at row " << y;
  // Far: the first rows of ground below the horizon show both planes, each on
  // at least a fifth of the pixels.
  int red = 0, blue = 0;
  for (int y = horizon; y < horizon + H / 8; ++y) red += rows[size_t(y)][1], blue += rows[size_t(y)][2];
  const int n = W * (H / 8);
  EXPECT_GT(red, n / 5);
  EXPECT_GT(blue, n / 5);
  // Stripes, not two halves: along a row in the fighting band the winner
  // changes many times.
  int changes = 0;
  const int y = horizon + H / 16;
  for (int x = 1; x < W; ++x)
    changes += (f.ids[size_t(f.index(x, y))] <= red_end) != (f.ids[size_t(f.index(x - 1, y))] <= red_end);
  EXPECT_GT(changes, 10) << "row " << y;
  std::cout << "zfight 320x240: horizon at row " << horizon << "; in the " << H / 8
            << " rows below it red " << red << ", blue " << blue << " pixels; " << changes << " changes along row " << y
            << "\n";
}

}  // namespace
}  // namespace rs
