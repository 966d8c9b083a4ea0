// The named scenes: registry, view volume, winding, coverage, closedness.
#include "host/object.hpp"
#include "host/scenes.hpp"
#include "host/to_hardware.hpp"
#include "rs_core.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <tuple>

namespace rs {
namespace {

constexpr int kW = 640, kH = 480;

double ndc_area(const ClipTriangle& t) {
  auto p = [&](int k) { return glm::dvec2(t.v[k].pos.x / t.v[k].pos.w, t.v[k].pos.y / t.v[k].pos.w); };
  const glm::dvec2 a = p(0), b = p(1), c = p(2);
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

bool strictly_inside(const glm::vec4& p) {
  return p.w > 0 && std::abs(p.x) < p.w && std::abs(p.y) < p.w && std::abs(p.z) < p.w;
}

void expect_valid_colours(const ClipStream& s, bool opaque = true) {
  for (const ClipTriangle& t : s.tris)
    for (const ClipVertex& v : t.v) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_GE(v.rgba[c], 0.0f);
        EXPECT_LE(v.rgba[c], 1.0f);
      }
      if (opaque) {
        EXPECT_EQ(v.rgba.a, 1.0f);
      }
    }
}

TEST(Scenes, Registry) {
  const auto names = scene_names();
  EXPECT_EQ(names,
            (std::vector<std::string>{"sphere", "fill", "fan", "mesh", "clip-stress", "subpixel", "zfight", "textured",
                                      "mipmap-plane", "transparency", "phong-vs-gouraud", "npr", "snakes", "flag"}));
  EXPECT_EQ(default_scene_name(), "sphere");
  for (const auto& n : names) {
    EXPECT_FALSE(scene_description(n).empty());
    const ClipStream s = build_scene(n, kW, kH);
    EXPECT_EQ(s.width, kW);
    EXPECT_EQ(s.height, kH);
    EXPECT_FALSE(s.tris.empty());
    expect_valid_colours(s, n != "transparency");
  }
}

// The flag's phase advances a turn per period: at t = T/4 its surface is the
// lecture's Flag at phase pi/2, vertex for vertex; at t and t + T the stream
// is the same to the bit, half a period later it is not.
TEST(Scenes, TheFlagWavesWithItsPeriod) {
  EXPECT_EQ(scene_period("flag"), kFlagPeriod);
  const Scene q = flag_scene(kW, kH, kFlagPeriod / 4.0);
  const Flag ref(1.0f, 0.7f, 0.1f, 3.0f, float(std::numbers::pi / 2.0), 60, 40);
  const auto& got = q.objects.back().geometry->vertices();
  ASSERT_EQ(got.size(), ref.vertices().size());
  for (size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].position, ref.vertices()[k].position) << k;
    EXPECT_EQ(got[k].normal, ref.vertices()[k].normal) << k;
  }
  auto tris = [](double t) { return build_scene_at("flag", kW, kH, t).tris; };
  auto same = [](const std::vector<ClipTriangle>& a, const std::vector<ClipTriangle>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(ClipTriangle)) == 0;
  };
  EXPECT_TRUE(same(tris(0.3), tris(0.3 + kFlagPeriod)));
  EXPECT_FALSE(same(tris(0.3), tris(0.3 + kFlagPeriod / 2.0)));
}

TEST(Scenes, UnknownSceneNamesItAndListsValidOnes) {
  for (auto call : {+[] { build_scene("teapot", kW, kH); }, +[] { scene_description("teapot"); }}) {
    try {
      call();
      FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("teapot"), std::string::npos) << msg;
      for (const auto& n : scene_names()) EXPECT_NE(msg.find(n), std::string::npos) << msg;
    }
  }
}

TEST(Scenes, TessellationLevelInTheName) {
  EXPECT_EQ(build_scene("sphere:64x32", kW, kH).tris.size(), 64u * 32u * 2u);
  EXPECT_EQ(build_scene("sphere:3x2", kW, kH).tris.size(), 12u);
  // The default level is the lecture's 16 x 8, the same stream as without a level.
  const ClipStream a = build_scene("sphere", kW, kH), b = build_scene("sphere:16x8", kW, kH);
  ASSERT_EQ(a.tris.size(), b.tris.size());
  EXPECT_EQ(std::memcmp(a.tris.data(), b.tris.data(), a.tris.size() * sizeof(ClipTriangle)), 0);
  EXPECT_NE(scene_description("sphere:256x128").find("256x128"), std::string::npos);
  for (const char* bad : {"sphere:", "sphere:0x8", "sphere:16", "sphere:16x", "sphere:axb", "sphere:16x8x2",
                          "sphere:5000x8", "sphere:-1x8"}) {
    try {
      build_scene(bad, kW, kH);
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("tessellation level"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  try {
    build_scene("fill:16x8", kW, kH);
    FAIL() << "fill has no tessellation";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'fill' has no tessellation level"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sphere"), std::string::npos) << e.what();
  }
}

// Every triangle of "subpixel" fits a pixel-sized box, and a minority
// covers a pixel centre (what the rasterizer draws), measured through the model.
TEST(Scenes, SubpixelTrianglesAreSmallerThanAPixel) {
  const ClipStream s = build_scene("subpixel", kW, kH);
  ASSERT_EQ(s.tris.size(), 50000u);
  for (const ClipTriangle& t : s.tris) {
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const ClipVertex& v : t.v) {
      const double x = (v.pos.x / v.pos.w + 1.0) * 0.5 * kW, y = (1.0 - v.pos.y / v.pos.w) * 0.5 * kH;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    ASSERT_LE(x1 - x0, 1.0 + 1e-9);
    ASSERT_LE(y1 - y0, 1.0 + 1e-9);
    ASSERT_GE(x0, 0.0);
    ASSERT_LE(x1, double(kW));
  }
  const fmt::cfg_t cfg = make_cfg(s);
  ModelCore core(cfg);
  core.clear();
  for (const fmt::clip_beat_t& t : to_hardware(s, cfg)) core.draw(t);
  const double drawn = double(core.counts().triangles_drawn) / double(s.tris.size());
  EXPECT_GT(drawn, 0.05);
  EXPECT_LT(drawn, 0.4);
}

// Leaving out what the view does not need: copies of the sphere behind the
// camera, beside the view and beyond the back plane are not sent, one that
// only touches the view is, and the stream is otherwise the same.
TEST(Scenes, ObjectsOutsideTheViewAreLeftOut) {
  Scene scene = sphere_scene(160, 120);
  const ClipStream plain = scene.Render(160, 120);
  const Object base = scene.objects.front();
  const glm::vec3 eye = scene.camera.wEye;
  for (const glm::vec3 off : {glm::vec3(0.0f, 0.0f, 10.0f) + eye,  // behind the camera
                              glm::vec3(40.0f, 0.0f, 0.0f),          // far beside the view
                              glm::vec3(0.0f, 0.0f, -500.0f)}) {     // beyond the back plane
    Object o = base;
    o.transform.pos = off;
    scene.objects.push_back(o);
  }
  Object edge = base;
  edge.transform.pos = {2.6f, 0.0f, 0.0f};  // partly in the view
  scene.objects.push_back(edge);
  const ClipStream all = scene.Render(160, 120);
  EXPECT_EQ(all.objects_left_out, 0u);
  EXPECT_EQ(all.tris.size(), 5 * plain.tris.size());
  scene.leave_out_unseen = true;
  const ClipStream some = scene.Render(160, 120);
  EXPECT_EQ(some.objects_left_out, 3u);
  EXPECT_EQ(some.triangles_left_out, 3 * plain.tris.size());
  ASSERT_EQ(some.tris.size(), 2 * plain.tris.size());
  EXPECT_EQ(std::memcmp(some.tris.data(), all.tris.data(), plain.tris.size() * sizeof(ClipTriangle)), 0);
  EXPECT_EQ(std::memcmp(some.tris.data() + plain.tris.size(), all.tris.data() + 4 * plain.tris.size(),
                        plain.tris.size() * sizeof(ClipTriangle)),
            0);
  // The test itself: a unit sphere at the origin is in view of the scene's camera; one far behind is not.
  const glm::dmat4 PV = scene.camera.Pd() * scene.camera.Vd();
  EXPECT_FALSE(sphere_outside_view(PV, glm::dvec3(0.0), 1.0));
  EXPECT_TRUE(sphere_outside_view(PV, glm::dvec3(eye) + glm::dvec3(0.0, 0.0, 10.0), 1.0));
}

TEST(Scenes, RejectsBadViewport) {
  EXPECT_THROW(build_scene("sphere", 0, 480), std::invalid_argument);
  EXPECT_THROW(build_scene("fan", 640, 4097), std::invalid_argument);
  EXPECT_NO_THROW(build_scene("sphere", 4096, 1));
}

TEST(Scenes, Deterministic) {
  for (const auto& n : scene_names()) {
    const ClipStream a = build_scene(n, kW, kH), b = build_scene(n, kW, kH);
    ASSERT_EQ(a.tris.size(), b.tris.size());
    EXPECT_EQ(std::memcmp(a.tris.data(), b.tris.data(), a.tris.size() * sizeof(ClipTriangle)), 0) << n;
  }
}

TEST(SphereScene, LectureSphereInsideViewVolume) {
  for (auto [w, h] : {std::pair{640, 480}, {480, 640}, {1920, 1080}, {64, 64}}) {
    const ClipStream s = build_scene("sphere", w, h);
    EXPECT_EQ(s.first_state().cull, fmt::cull_mode_e::CullBack);
    EXPECT_EQ(s.tris.size(), 16u * 8u * 2u);
    double ymin = 1, ymax = -1, xmin = 1, xmax = -1;
    for (const ClipTriangle& t : s.tris)
      for (const ClipVertex& v : t.v) {
        ASSERT_TRUE(strictly_inside(v.pos)) << w << "x" << h;
        ymin = std::min(ymin, v.pos.y / v.pos.w);
        ymax = std::max(ymax, v.pos.y / v.pos.w);
        xmin = std::min(xmin, v.pos.x / v.pos.w);
        xmax = std::max(xmax, v.pos.x / v.pos.w);
      }
    // The silhouette spans about half of the smaller screen side.
    const float frac = std::min(w, h) == h ? (ymax - ymin) / 2 : (xmax - xmin) / 2;
    EXPECT_GT(frac, 0.4f) << w << "x" << h;
    EXPECT_LT(frac, 0.6f) << w << "x" << h;
  }
}

TEST(SphereScene, LitFromOneSide) {
  const ClipStream s = build_scene("sphere", kW, kH);
  float lo = 1, hi = 0;
  for (const ClipTriangle& t : s.tris)
    for (const ClipVertex& v : t.v) {
      lo = std::min(lo, v.rgba.g);
      hi = std::max(hi, v.rgba.g);
    }
  EXPECT_LT(lo, 0.1f);   // unlit side: ambient only
  EXPECT_GT(hi, 0.6f);   // highlight
}

// Front faces (outward normal towards the eye) are counter-clockwise in NDC,
// back faces clockwise. The outward side comes from the vertex normals, not
// from the winding under test.
void expect_front_faces_ccw(const Scene& scene, const ClipStream& s) {
  std::size_t k = 0;
  int front = 0, back = 0;
  for (const Object& obj : scene.objects) {
    const glm::mat4 M = obj.transform.M();
    const glm::mat3 Nm = glm::transpose(glm::mat3(obj.transform.Minv()));
    const auto& vtx = obj.geometry->vertices();
    for (std::size_t i = 0; i < vtx.size(); i += 3, ++k) {
      ASSERT_LT(k, s.tris.size());
      glm::vec3 w[3];
      glm::vec3 nsum(0.0f);
      for (int c = 0; c < 3; ++c) {
        w[c] = glm::vec3(M * glm::vec4(vtx[i + c].position, 1.0f));
        nsum += Nm * vtx[i + c].normal;
      }
      glm::vec3 plane = glm::cross(w[1] - w[0], w[2] - w[0]);
      if (glm::length(plane) < 1e-6f) continue;  // degenerate (poles)
      if (glm::dot(plane, nsum) < 0) plane = -plane;  // outward
      const glm::vec3 to_eye = scene.camera.wEye - w[0];
      const float facing = glm::dot(glm::normalize(plane), glm::normalize(to_eye));
      if (std::abs(facing) < 1e-3f) continue;  // edge-on
      const double area = ndc_area(s.tris[k]);
      if (facing > 0) {
        EXPECT_GT(area, 0.0) << "front face " << k << " is clockwise";
        ++front;
      } else {
        EXPECT_LT(area, 0.0) << "back face " << k << " is counter-clockwise";
        ++back;
      }
    }
  }
  EXPECT_EQ(k, s.tris.size());
  EXPECT_GT(front, 0);
  EXPECT_GT(back, 0);
}

TEST(SphereScene, FrontFacesCounterClockwise) {
  const Scene scene = sphere_scene(kW, kH);
  expect_front_faces_ccw(scene, scene.Render(kW, kH));
  expect_front_faces_ccw(scene, build_scene("sphere", kW, kH));
}

TEST(MeshScene, FrontFacesCounterClockwise) {
  const Scene scene = mesh_scene(kW, kH);
  expect_front_faces_ccw(scene, build_scene("mesh", kW, kH));
}

TEST(MeshScene, InsideScreenNotCulledAndWatertight) {
  for (auto [w, h] : {std::pair{640, 480}, {300, 900}}) {
    const ClipStream s = build_scene("mesh", w, h);
    EXPECT_EQ(s.first_state().cull, fmt::cull_mode_e::CullNone);
    EXPECT_EQ(s.tris.size(), 40u * 20u * 2u + 48u * 24u * 2u);
    for (const ClipTriangle& t : s.tris)
      for (const ClipVertex& v : t.v) ASSERT_TRUE(strictly_inside(v.pos));
  }
  // Every directed edge (between distinct clip positions) has exactly one
  // bit-identical reverse edge: no cracks, consistent winding.
  const ClipStream s = build_scene("mesh", kW, kH);
  using Key = std::tuple<float, float, float, float>;
  auto key = [](const glm::vec4& p) { return Key{p.x, p.y, p.z, p.w}; };
  std::map<std::pair<Key, Key>, int> directed;
  for (const ClipTriangle& t : s.tris) {
    const Key a = key(t.v[0].pos), b = key(t.v[1].pos), c = key(t.v[2].pos);
    if (a == b || b == c || c == a) continue;
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    const auto rev = directed.find({edge.second, edge.first});
    ASSERT_NE(rev, directed.end()) << "crack";
    EXPECT_EQ(rev->second, 1);
  }
}

TEST(FillScene, FourScreenTilingsInsideViewVolume) {
  const ClipStream s = build_scene("fill", kW, kH);
  EXPECT_EQ(s.first_state().cull, fmt::cull_mode_e::CullNone);
  ASSERT_EQ(s.tris.size(), 8u);
  std::set<std::tuple<float, float, float>> colours;
  for (std::size_t k = 0; k < s.tris.size(); ++k) {
    const ClipTriangle& t = s.tris[k];
    for (const ClipVertex& v : t.v) {
      EXPECT_GT(v.pos.w, 0.0f);
      EXPECT_EQ(std::abs(v.pos.x), v.pos.w);  // corners of the screen
      EXPECT_EQ(std::abs(v.pos.y), v.pos.w);
      EXPECT_LT(std::abs(v.pos.z), v.pos.w);
      EXPECT_EQ(v.rgba, t.v[0].rgba) << "flat colour";
    }
    EXPECT_DOUBLE_EQ(ndc_area(t), 2.0) << "half screen, counter-clockwise";
    colours.insert({t.v[0].rgba.r, t.v[0].rgba.g, t.v[0].rgba.b});
  }
  EXPECT_EQ(colours.size(), 8u);
  // Different depths: at the screen centre the four planes are distinct.
  std::set<float> centre_depths;
  for (std::size_t k = 0; k < 8; k += 2) {
    // z* is affine in NDC over a triangle; average of the diagonal's ends.
    const ClipTriangle& t = s.tris[k];
    centre_depths.insert(0.5f * (t.v[0].pos.z / t.v[0].pos.w + t.v[2].pos.z / t.v[2].pos.w));
  }
  EXPECT_EQ(centre_depths.size(), 4u);
}

TEST(FanScene, TilesScreenExactlyOnce) {
  const ClipStream s = build_scene("fan", kW, kH);
  EXPECT_EQ(s.first_state().cull, fmt::cull_mode_e::CullNone);
  ASSERT_EQ(s.tris.size(), 64u);
  double total = 0;
  for (const ClipTriangle& t : s.tris) {
    const double a = ndc_area(t);
    EXPECT_GT(a, 0.0);
    total += a;
    for (int c = 1; c < 3; ++c) {
      const glm::vec4 p = t.v[c].pos;
      EXPECT_EQ(std::max(std::abs(p.x), std::abs(p.y)), p.w) << "outer vertex on the boundary";
      EXPECT_LT(std::abs(p.z), p.w);
    }
    EXPECT_TRUE(strictly_inside(t.v[0].pos)) << "centre inside";
    EXPECT_EQ(t.v[0].rgba, t.v[1].rgba);
    EXPECT_EQ(t.v[0].rgba, t.v[2].rgba);
  }
  EXPECT_EQ(total, 4.0);
  // Neighbours share their edge exactly.
  for (std::size_t k = 0; k < 64; ++k) {
    const ClipTriangle& a = s.tris[k];
    const ClipTriangle& b = s.tris[(k + 1) % 64];
    EXPECT_EQ(a.v[2].pos, b.v[1].pos);
    EXPECT_EQ(a.v[0].pos, b.v[0].pos);
  }
  // Every pixel centre is strictly inside at most one triangle and inside or
  // on the edge of at least one.
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const glm::dvec2 p(2.0 * (x + 0.5) / kW - 1.0, 2.0 * (y + 0.5) / kH - 1.0);
      int strict = 0, touching = 0;
      for (const ClipTriangle& t : s.tris) {
        double e[3];
        for (int c = 0; c < 3; ++c) {
          const glm::vec4 a = t.v[c].pos, b = t.v[(c + 1) % 3].pos;
          const glm::dvec2 pa(a.x / a.w, a.y / a.w), pb(b.x / b.w, b.y / b.w);
          e[c] = (pb.x - pa.x) * (p.y - pa.y) - (pb.y - pa.y) * (p.x - pa.x);
        }
        if (e[0] > 0 && e[1] > 0 && e[2] > 0) ++strict;
        if (e[0] >= 0 && e[1] >= 0 && e[2] >= 0) ++touching;
      }
      ASSERT_LE(strict, 1) << x << "," << y;
      ASSERT_GE(touching, 1) << x << "," << y;
    }
  }
}

}  // namespace
}  // namespace rs
