// What the host leaves out of a stream, and how fine it cuts a surface:
// textures no draw uses are not loaded (their indices follow), objects out
// of view take their textures with them, and "tessellation": "auto" cuts a
// surface from its projected size (view_tessellation) against the
// projected circumference of a sphere computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <unistd.h>

#include "host/object.hpp"
#include "host/reaction_diffusion.hpp"
#include "host/scene_file.hpp"
#include "host/texture.hpp"
#include "host/to_hardware.hpp"
#include "host/view_tessellation.hpp"
#include "rs_core.hpp"

namespace rs {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const host::Texture> checker(int log2, uint32_t c0) {
  return std::make_shared<const host::Texture>(host::checker_texture(log2, log2, 2, c0, 0xFFFFFFFFu));
}

// A camera 5 from the origin looking at it, 60 degrees, 640 x 480.
Scene base_scene() {
  Scene sc;
  sc.camera.wEye = {0.0f, 0.0f, 5.0f};
  sc.camera.wLookat = {0.0f, 0.0f, 0.0f};
  sc.camera.wVup = {0.0f, 1.0f, 0.0f};
  sc.camera.fov = float(std::numbers::pi / 3.0);
  sc.camera.asp = 640.0f / 480.0f;
  sc.camera.fp = 1.0f;
  sc.camera.bp = 20.0f;
  return sc;
}

Object textured_sphere(glm::vec3 at, size_t texture) {
  Object o;
  o.geometry = std::make_shared<Sphere>(glm::vec3(0.0f), 0.5f, 8, 4);
  o.transform.pos = at;
  o.texture.combine = fmt::tex_combine_e::TexModulate;
  o.texture.texture = texture;
  return o;
}

size_t texels(const host::Texture& t) {
  size_t n = 0;
  for (const host::TexLevel& l : t.levels) n += size_t(l.w) * size_t(l.h);
  return n;
}

TEST(LeaveOut, TexturesNoDrawUsesAreNotLoadedAndTheIndicesFollow) {
  Scene sc = base_scene();
  sc.textures = {checker(4, 0xFF0000FFu), checker(5, 0xFF00FF00u), checker(3, 0xFFFF0000u)};
  sc.objects.push_back(textured_sphere({-1.0f, 0.0f, 0.0f}, 2));
  Object plain = textured_sphere({1.0f, 0.0f, 0.0f}, 0);
  plain.texture = TexDraw{};  // untextured: names texture 0 but does not use it
  sc.objects.push_back(plain);
  const ClipStream s = sc.Render(640, 480);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0], sc.textures[2]);
  EXPECT_EQ(s.textures_left_out, 2u);
  EXPECT_EQ(s.texels_left_out, texels(*sc.textures[0]) + texels(*sc.textures[1]));
  size_t texturing = 0;
  for (const Draw& d : s.draws)
    if (d.state.tex.combine != fmt::tex_combine_e::TexOff) {
      ++texturing;
      EXPECT_EQ(d.state.tex.texture, 0u);
    }
  EXPECT_EQ(texturing, 1u);
  // The packing holds the one texture: its texels and a descriptor.
  const host::TexPacking p = texture_packing(s);
  EXPECT_EQ(p.desc.size(), 1u);
  EXPECT_EQ(p.writes.size(), texels(*sc.textures[2]));
}

TEST(LeaveOut, AnObjectOutOfViewTakesItsTextureWithIt) {
  Scene sc = base_scene();
  sc.leave_out_unseen = true;
  sc.textures = {checker(4, 0xFF0000FFu), checker(5, 0xFF00FF00u)};
  sc.objects.push_back(textured_sphere({0.0f, 0.0f, 0.0f}, 1));
  sc.objects.push_back(textured_sphere({0.0f, 0.0f, 10.0f}, 0));  // behind the eye
  const ClipStream s = sc.Render(640, 480);
  EXPECT_EQ(s.objects_left_out, 1u);
  EXPECT_EQ(s.triangles_left_out, sc.objects[1].geometry->triangle_count());
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0], sc.textures[1]);
  EXPECT_EQ(s.textures_left_out, 1u);
  // Every texture in use: nothing left out, the order kept.
  sc.leave_out_unseen = false;
  const ClipStream all = sc.Render(640, 480);
  EXPECT_EQ(all.textures, sc.textures);
  EXPECT_EQ(all.textures_left_out, 0u);
  EXPECT_EQ(all.texels_left_out, 0u);
}

TEST(LeaveOut, GrayScottCacheGivesEachInputsTheirOwnTexture) {
  const host::GrayScottParams p = host::gray_scott_spots(5, 30);
  const host::Texture a = host::gray_scott_texture(4, p, 0xFF000000u, 0xFFFFFFFFu);
  const host::Texture b = host::gray_scott_texture(4, p, 0xFF000000u, 0xFFFFFFFFu);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (size_t k = 0; k < a.levels.size(); ++k) EXPECT_EQ(a.levels[k].texels, b.levels[k].texels);
  EXPECT_EQ(a.source, b.source);
  // Other inputs, another texture.
  const host::Texture c = host::gray_scott_texture(4, host::gray_scott_spots(6, 30), 0xFF000000u, 0xFFFFFFFFu);
  EXPECT_NE(a.levels[0].texels, c.levels[0].texels);
  EXPECT_NE(a.source, c.source);
}

// A sphere of radius r, poles on the view axis, d from the eye: its u lines
// are circles of latitude facing the camera; the one at cos t = r / d (the
// silhouette) projects largest, to r / sqrt(d^2 - r^2) in tangent units. N
// is its projected circumference over the edge length (sampled by a 32-gon:
// within 3 %). A v line (a meridian) runs from the centre out to the
// silhouette and back: twice the projected radius.
TEST(ViewTessellation, ASphereIsCutFromItsProjectedCircumference) {
  const double d = 5.0, r = 1.0, f = std::numbers::pi / 3.0;
  const int W = 640, H = 480;
  Camera cam;
  cam.wEye = {0.0f, 0.0f, float(d)};
  cam.wLookat = {0.0f, 0.0f, 0.0f};
  cam.wVup = {0.0f, 1.0f, 0.0f};
  cam.fov = float(f);
  cam.asp = float(W) / float(H);
  cam.fp = 1.0f;
  cam.bp = 20.0f;
  // The sphere's poles on the view axis: every u line (a circle of latitude)
  // faces the camera, the widest is the one nearest the silhouette.
  const Sphere s(glm::vec3(0.0f), float(r), 4, 2);
  const glm::dmat4 PV = cam.Pd() * cam.Vd();
  // The largest projected circle of latitude: a circle of radius r sin t at
  // depth d - r cos t projects to radius r sin t / (d - r cos t); largest at cos t = r / d.
  const double ct = r / d, st = std::sqrt(1.0 - ct * ct);
  const double tan_radius = r * st / (d - r * ct);
  const double px_radius = tan_radius / std::tan(f / 2.0) * H / 2.0;
  const double circumference = 2.0 * std::numbers::pi * px_radius;
  for (const double edge : {4.0, 8.0, 16.0, 32.0}) {
    ViewTessellation v;
    v.edge_pixels = edge;
    v.min = 1;
    v.max = 4096;
    const auto [N, M] = view_tessellation(s, PV, W, H, v);
    EXPECT_NEAR(double(N), circumference / edge, 0.03 * circumference / edge + 1.0) << "edge " << edge;
    EXPECT_GT(double(M), px_radius / edge - 1.0);
    EXPECT_LT(double(M), 2.0 * px_radius / edge + 1.0);
  }
  // Halving the edge length doubles N and M (to the rounding up).
  ViewTessellation a, b;
  a.edge_pixels = 10.0;
  b.edge_pixels = 5.0;
  a.max = b.max = 4096;
  const auto na = view_tessellation(s, PV, W, H, a), nb = view_tessellation(s, PV, W, H, b);
  EXPECT_NEAR(nb[0], 2 * na[0], 2);
  EXPECT_NEAR(nb[1], 2 * na[1], 2);
}

TEST(ViewTessellation, FarSmallAndUnseenSurfacesTakeTheMinimumAndLimitsHold) {
  Camera cam;
  cam.wEye = {0.0f, 0.0f, 5.0f};
  cam.wLookat = {0.0f, 0.0f, 0.0f};
  cam.wVup = {0.0f, 1.0f, 0.0f};
  cam.fov = 1.0f;
  cam.asp = 1.0f;
  cam.fp = 0.5f;
  cam.bp = 1000.0f;
  const glm::dmat4 PV = cam.Pd() * cam.Vd();
  const Sphere tiny(glm::vec3(0.0f), 0.001f, 4, 2);
  const Sphere behind(glm::vec3(0.0f, 0.0f, 20.0f), 1.0f, 4, 2);
  const Sphere huge(glm::vec3(0.0f), 3.0f, 4, 2);
  ViewTessellation v;
  v.edge_pixels = 8.0;
  v.min = 5;
  v.max = 40;
  EXPECT_EQ(view_tessellation(tiny, PV, 512, 512, v), (std::array<int, 2>{5, 5}));
  EXPECT_EQ(view_tessellation(behind, PV, 512, 512, v), (std::array<int, 2>{5, 5}));
  EXPECT_EQ(view_tessellation(huge, PV, 512, 512, v), (std::array<int, 2>{40, 40}));
  v.edge_pixels = 0.0;
  EXPECT_THROW(view_tessellation(huge, PV, 512, 512, v), std::invalid_argument);
}

class AutoTessellationFiles : public ::testing::Test {
 protected:
  fs::path dir_;
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rs_auto_tess_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const std::string path = (dir_ / "scene.json").string();
    std::ofstream(path) << text;
    return path;
  }
  std::string refusal(const std::string& text) {
    try {
      load_scene_file(write(text));
    } catch (const SceneFileError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(AutoTessellationFiles, AutoCutsNearObjectsFinerAndRoundTrips) {
  const std::string text = R"({
    "camera": { "eye": [0, 0, 8], "fov": 50, "fp": 0.5, "bp": 100 },
    "auto_tessellation": { "edge_pixels": 10, "min": 3, "max": 300 },
    "objects": [
      { "geometry": { "sphere": { "radius": 1 } }, "tessellation": "auto", "transform": { "position": [-1.5, 0, 4] } },
      { "geometry": { "sphere": { "radius": 1 } }, "tessellation": "auto", "transform": { "position": [1.5, 0, -20] } },
      { "geometry": { "sphere": { "radius": 1 } }, "tessellation": [7, 5], "transform": { "position": [0, 2, 0] } }
    ]
  })";
  const SceneDesc d = load_scene_file(write(text));
  ASSERT_EQ(d.objects.size(), 3u);
  EXPECT_TRUE(d.objects[0].tessellation_auto);
  EXPECT_FALSE(d.objects[2].tessellation_auto);
  EXPECT_EQ(d.auto_tessellation.edge_pixels, 10.0);
  EXPECT_EQ(d.auto_tessellation.min, 3);
  EXPECT_EQ(d.auto_tessellation.max, 300);
  // Round trip.
  const std::string again = (dir_ / "again.json").string();
  write_scene_file(again, d);
  EXPECT_EQ(load_scene_file(again), d);
  // The near sphere (4 from the eye) is cut finer than the far one (28 away);
  // the fixed one keeps its 7 x 5.
  const Scene sc = instantiate(d, 0.0, 640, 480);
  const size_t near = sc.objects[0].geometry->triangle_count(), far = sc.objects[1].geometry->triangle_count();
  EXPECT_EQ(sc.objects[2].geometry->triangle_count(), size_t(7 * 5 * 2));
  EXPECT_GT(near, 20 * far);  // projected sizes 7 : 1, triangles as their square
  // Each is what view_tessellation gives for its transform.
  const Sphere probe(glm::vec3(0.0f), 1.0f, 4, 2);
  const glm::dmat4 PVM = sc.camera.Pd() * sc.camera.Vd() * sc.objects[0].transform.Md();
  const auto nm = view_tessellation(probe, PVM, 640, 480, d.auto_tessellation);
  EXPECT_EQ(near, size_t(2 * nm[0] * nm[1]));
  // A smaller edge, a finer cut.
  SceneDesc fine = d;
  fine.auto_tessellation.edge_pixels = 5.0;
  EXPECT_GT(instantiate(fine, 0.0, 640, 480).objects[0].geometry->triangle_count(), 3 * near);
}

// A scene file's texture that no object names is never made (nor its file
// read): its entry stays empty and the stream leaves it out.
TEST_F(AutoTessellationFiles, ATextureNoObjectNamesIsNeverMade) {
  const SceneDesc d = load_scene_file(write(R"({
    "textures": [ { "checker": { "log2_w": 3, "log2_h": 3 } }, { "gray_scott": { "log2_size": 6, "steps": 5 } } ],
    "objects": [ { "geometry": { "sphere": {} }, "texture": { "index": 0 } } ]
  })"));
  const Scene sc = instantiate(d, 0.0, 64, 64);
  ASSERT_EQ(sc.textures.size(), 2u);
  EXPECT_NE(sc.textures[0], nullptr);
  EXPECT_EQ(sc.textures[1], nullptr);
  const ClipStream s = sc.Render(64, 64);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0], sc.textures[0]);
  EXPECT_EQ(s.textures_left_out, 1u);
  EXPECT_EQ(s.texels_left_out, 0u);
}

TEST_F(AutoTessellationFiles, BadKeysAreRefusedWithTheirPath) {
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {R"({"objects": [{"geometry": {"sphere": {}}, "tessellation": "fine"}]})",
       "objects[0].tessellation: expected an array [N, M] of 2 integers or \"auto\", got a string"},
      {R"({"objects": [{"geometry": {"mesh": {"file": ")" + std::string(RS_HOST_TEST_DATA) +
           R"(/tetra.obj"}}, "tessellation": "auto"}]})",
       "objects[0].tessellation: a mesh has no tessellation to choose"},
      {R"({"auto_tessellation": {"edge_pixels": 0}})", "auto_tessellation.edge_pixels: expected a number > 0"},
      {R"({"auto_tessellation": {"min": 10, "max": 4}})", "auto_tessellation.max: expected max >= min (10), got 4"},
      {R"({"auto_tessellation": {"min": 0}})", "auto_tessellation.min: expected an integer in 1..4096, got 0"},
      {R"({"auto_tessellation": {"edges": 3}})", "auto_tessellation: unknown key \"edges\""},
  };
  for (const Case& c : cases) {
    const std::string msg = refusal(c.text);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "message: " << msg << "\nwanted: " << c.expect;
    EXPECT_NE(msg.find("scene.json"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace rs
