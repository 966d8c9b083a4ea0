// Scene files: every geometry kind loads and instantiates, descs round-trip,
// bad files give messages naming the file and the key path, animation is
// periodic to the bit, and scenes/sphere.json is the built-in sphere.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "host/polygon_mesh.hpp"
#include "host/scene_file.hpp"
#include "host/scenes.hpp"
#include "rs_core.hpp"

namespace rs {
namespace {

namespace fs = std::filesystem;

class SceneFiles : public ::testing::Test {
 protected:
  fs::path dir_;
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rs_scene_file_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    // A 4 x 4 RGB image for "file" textures.
    std::vector<uint8_t> px(4 * 4 * 3, 0);
    for (std::size_t k = 0; k < px.size(); ++k) px[k] = uint8_t(k * 5);
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
    OIIO::ImageSpec spec(4, 4, 3, OIIO::TypeDesc::UINT8);
    ASSERT_TRUE(out && out->open((dir_ / "tex.png").string(), spec) &&
                out->write_image(OIIO::TypeDesc::UINT8, px.data()) && out->close());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // The message load_scene_file throws for `text` ("" if it loads).
  std::string refusal(const std::string& text, const std::string& name = "bad.json") {
    try {
      load_scene_file(write(name, text));
    } catch (const SceneFileError& e) {
      return e.what();
    }
    return "";
  }
};

const std::string kTetra = std::string(RS_HOST_TEST_DATA) + "/tetra.obj";

// One object of every geometry kind, textures of every kind.
std::string every_kind_text() {
  return R"({
  // comments are allowed
  "camera": { "eye": [0, 2, 8], "fov": 50, "fp": 0.5, "bp": 40 },
  "light": { "La": [0.2, 0.2, 0.2], "position": [1, 1, 1, 0] },
  "textures": [
    { "checker": { "log2_w": 4, "log2_h": 3, "cell": 2, "c0": [1, 0, 0], "c1": [0, 0, 1] } },
    { "file": "tex.png" },
    { "gray_scott": { "log2_size": 4, "preset": "maze", "steps": 20, "seed": 3 } }
  ],
  "objects": [
    { "geometry": { "sphere": { "center": [1, 0, 0], "radius": 0.5 } }, "tessellation": [10, 5],
      "texture": { "index": 0, "combine": "replace", "filter": "nearest", "wrap": "clamp", "uv_scale": [2, 1] } },
    { "geometry": { "torus": { "R": 1, "r": 0.25 } }, "tessellation": [12, 6], "shading": "toon",
      "animation": { "spin_period": 4 } },
    { "geometry": { "ellipsoid": { "center": [0, 1, 0], "radii": [0.3, 0.2, 0.1] } }, "tessellation": [8, 4],
      "shading": "phong", "texture": { "index": 1 } },
    { "geometry": { "flag": { "W": 2, "H": 1, "D": 0.2, "K": 2, "phase": 30 } }, "tessellation": [20, 10],
      "blend": "alpha", "depth_write": false, "cull": "none", "material": { "alpha": 0.5 },
      "animation": { "wave_period": 2 } },
    { "geometry": { "bezier_sweep": { "control": [[-1, 0, 0], [0, 0, 1], [1, 0, -1], [2, 0, 0]],
                                      "radius_n": [0.1, 0.2, 0.2, 0.1], "radius_b": [0.1, 0.2, 0.2, 0.1] } },
      "tessellation": [16, 6], "texture": { "index": 2 },
      "animation": { "control_motion": [
        { "a": [0, 0, 0.2], "b": [0.1, 0, 0], "period": 3 },
        { "a": [0, 0, 0.3], "period": 2, "phase": 90 },
        { "b": [0, 0, 0.3], "period": 5 },
        { "a": [0.1, 0, 0.1], "period": 1.5, "phase": 45 } ] } },
    { "geometry": { "height_field": { "origin": [-3, -3], "size": [6, 6], "amplitude": 0.2, "waves": 3 } },
      "tessellation": [9, 7], "transform": { "position": [0, -1, 0] } },
    { "geometry": { "mesh": { "file": ")" +
         kTetra + R"(" } }, "transform": { "scale": [0.5, 0.5, 0.5], "axis": [0, 1, 0], "angle": 30 },
      "blend": "add", "cull": "front" }
  ],
  "cull_back": false,
  "leave_out_unseen": true,
  "attrs": []
})";
}

TEST_F(SceneFiles, EveryKindLoadsAndInstantiates) {
  const SceneDesc d = load_scene_file(write("every.json", every_kind_text()));
  ASSERT_EQ(d.objects.size(), 7u);
  ASSERT_EQ(d.textures.size(), 3u);
  EXPECT_EQ(d.camera.fov, 50.0);
  EXPECT_EQ(d.camera.up, glm::dvec3(0, 1, 0));  // a default
  EXPECT_EQ(d.objects[1].geometry.kind, GeometryDesc::Kind::Torus);
  EXPECT_EQ(d.objects[6].tessellation, default_tessellation(GeometryDesc::Kind::Mesh));
  EXPECT_FALSE(d.cull_back);
  EXPECT_TRUE(d.attrs.empty());

  const Scene s = instantiate(d, 0.7, 320, 240);
  ASSERT_EQ(s.objects.size(), 7u);
  ASSERT_EQ(s.textures.size(), 3u);
  EXPECT_EQ(s.textures[0]->log2_w, 4);
  EXPECT_EQ(s.textures[0]->levels[0].at(0, 0), 0xFF0000FFu);  // c0 red
  EXPECT_EQ(s.textures[1]->log2_w, 2);
  EXPECT_EQ(s.textures[2]->log2_w, 4);
  const std::size_t cells[] = {10 * 5, 12 * 6, 8 * 4, 20 * 10, 16 * 6, 9 * 7};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(s.objects[k].geometry->triangle_count(), 2 * cells[k]) << k;
  EXPECT_EQ(s.objects[6].geometry->triangle_count(), PolygonMesh(kTetra).triangle_count());
  EXPECT_EQ(s.objects[0].texture.combine, fmt::tex_combine_e::TexReplace);
  EXPECT_EQ(s.objects[0].texture.wrap_v, fmt::tex_wrap_e::WrapClampToEdge);
  EXPECT_EQ(s.objects[0].uv_scale, glm::vec2(2, 1));
  EXPECT_EQ(s.objects[2].texture.combine, fmt::tex_combine_e::TexModulate);  // the default combine
  EXPECT_EQ(s.objects[3].blend, BlendDraw::alpha());
  EXPECT_FALSE(s.objects[3].depth_write);
  EXPECT_EQ(s.objects[3].cull, fmt::cull_mode_e::CullNone);
  EXPECT_FALSE(s.objects[0].cull.has_value());
  EXPECT_EQ(s.objects[6].blend, BlendDraw::additive());
  EXPECT_EQ(s.objects[1].shading, fmt::shade_mode_e::ShadeToon);
  EXPECT_NEAR(s.objects[6].transform.rotAngle, 30.0 / 180.0 * 3.14159265358979, 1e-6);
  EXPECT_TRUE(s.leave_out_unseen);

  const ClipStream c = s.Render(320, 240);
  EXPECT_EQ(c.tris.size() + c.triangles_left_out,
            2 * (50 + 72 + 32 + 200 + 96 + 63) + PolygonMesh(kTetra).triangle_count());
  // The per-object cull reaches the draws.
  bool front = false;
  for (const Draw& dr : c.draws) front |= dr.state.cull == fmt::cull_mode_e::CullFront;
  EXPECT_TRUE(front);
}

TEST_F(SceneFiles, RoundTrip) {
  write("every.json", every_kind_text());
  const SceneDesc d = load_scene_file((dir_ / "every.json").string());
  // Written into the same folder, so that the relative texture path still resolves.
  const std::string again = (dir_ / "again.json").string();
  write_scene_file(again, d);
  const SceneDesc e = load_scene_file(again);
  EXPECT_EQ(e, d);
  EXPECT_EQ(scene_file_text(e), scene_file_text(d));

  // Every default written out comes back; so do values that are not short decimals.
  SceneDesc x;
  x.camera.fov = 1.0 / 3.0 * 100.0;
  x.light.position = {0.1, -0.2, 1e-7, 0.0};
  TextureDesc gs;
  gs.kind = TextureDesc::Kind::GrayScott;
  gs.gray_scott.feed = 0.0123456789;
  x.textures.push_back(gs);
  ObjectDesc o;
  o.geometry.kind = GeometryDesc::Kind::BezierSweep;
  o.animation.control_motion.resize(4);
  o.animation.control_motion[2].phase = 12.5;
  o.texture = ObjectTextureDesc{};
  o.texture->uv_scale = {3.0, 0.1};
  o.cull = CullDesc::Back;
  o.blend = ObjectDesc::Blend::Add;
  x.objects.push_back(o);
  x.objects.push_back(ObjectDesc{});
  write_scene_file(again, x);
  EXPECT_EQ(load_scene_file(again), x);
}

TEST_F(SceneFiles, BadFilesNameFileAndKeyPath) {
  struct Case {
    std::string text;
    std::vector<std::string> expect;  // substrings of the message
  };
  const std::string obj = R"({"objects": [{"geometry": {"sphere": {}}}, )";
  const std::vector<Case> cases = {
      // Syntax: line and column of the offending byte.
      {"{\n  \"camera\": {\n    \"fov\": 50,,\n  }\n}", {"bad.json:3:15: JSON syntax error"}},
      {"{\n  \"cull_back\": tru\n}", {"bad.json:2:"}},
      // Unknown keys list the accepted ones.
      {R"({"camera": {"fovy": 50}})", {"bad.json: camera: unknown key \"fovy\"", "accepted: eye, lookat, up, fov, fov_smaller_side, fit, fp, bp"}},
      {R"({"scene": 1})", {"bad.json: (top level): unknown key \"scene\""}},
      {obj + R"({"geometry": {"cube": {}}}]})", {"objects[1].geometry: unknown key \"cube\"", "sphere, torus"}},
      // Wrong types.
      {obj + R"({"geometry": {"sphere": {}}}, {"geometry": {"bezier_sweep": {"control": [[0,0,0], "x", [1,0,0], [2,0,0]]}}}]})",
       {"bad.json: objects[2].geometry.bezier_sweep.control[1]: expected an array of 3 numbers, got a string"}},
      {R"({"camera": {"eye": [1, 2]}})", {"camera.eye: expected an array of 3 numbers, got an array of 2"}},
      {R"({"cull_back": "yes"})", {"cull_back: expected true or false, got a string"}},
      {obj + R"({"geometry": {"sphere": {}}, "shading": "flat"}]})",
       {"objects[1].shading: expected one of gouraud, phong, toon, got \"flat\""}},
      {obj + R"({"geometry": {"sphere": {}}, "tessellation": [4.5, 2]}]})",
       {"objects[1].tessellation[0]: expected an integer in 1..4096, got the number 4.5"}},
      // Missing required keys.
      {R"({"objects": [{"material": {}}]})", {"objects[0]: missing required key \"geometry\""}},
      {R"({"objects": [{"geometry": {"mesh": {}}}]})", {"objects[0].geometry.mesh: missing required key \"file\""}},
      {R"({"objects": [{"geometry": {"bezier_sweep": {}}, "animation": {"control_motion": [{}, {}, {}, {}]}}]})",
       {"objects[0].animation.control_motion[0]: missing required key \"period\""}},
      // Out of range.
      {R"({"objects": [{"geometry": {"sphere": {"radius": -1}}}]})",
       {"objects[0].geometry.sphere.radius: expected a number > 0, got -1"}},
      {R"({"objects": [{"geometry": {"torus": {}}, "tessellation": [0, 4]}]})",
       {"objects[0].tessellation[0]: expected an integer in 1..4096, got 0"}},
      {R"({"camera": {"fov": 180}})", {"camera.fov: expected a number in (0, 180) (degrees), got 180"}},
      {R"({"camera": {"fp": 2, "bp": 1}})", {"camera.bp: expected a number > fp (2.0), got 1"}},
      {R"({"light": {"Le": [1, 2, 1]}})", {"light.Le: expected an array of 3 numbers in [0, 1]"}},
      {R"({"textures": [{"checker": {"log2_w": 12}}]})", {"textures[0].checker.log2_w: expected an integer in 0..11, got 12"}},
      {R"({"objects": [{"geometry": {"sphere": {}}, "texture": {"index": 0}}]})",
       {"objects[0].texture: the scene has no textures"}},
      {R"({"textures": [{"checker": {}}], "objects": [{"geometry": {"sphere": {}}, "texture": {"index": 1}}]})",
       {"objects[0].texture.index: expected an integer in 0..0, got 1"}},
      {R"({"objects": [{"geometry": {"sphere": {}}, "animation": {"wave_period": 1}}]})",
       {"objects[0].animation.wave_period: only a flag waves (the geometry is a sphere)"}},
      {R"({"objects": [{"geometry": {"bezier_sweep": {}}, "animation": {"control_motion": [{"period": 1}]}}]})",
       {"objects[0].animation.control_motion: expected an array of 4 motions"}},
      // Missing files.
      {R"({"textures": [{"file": "nope.png"}]})", {"bad.json: textures[0].file: no such file \"nope.png\""}},
      {R"({"objects": [{"geometry": {"mesh": {"file": "nope.obj"}}}]})",
       {"bad.json: objects[0].geometry.mesh.file: no such file \"nope.obj\""}},
  };
  for (const Case& c : cases) {
    const std::string msg = refusal(c.text);
    ASSERT_FALSE(msg.empty()) << c.text;
    EXPECT_NE(msg.find((dir_ / "bad.json").string()), std::string::npos) << msg;
    for (const std::string& e : c.expect) EXPECT_NE(msg.find(e), std::string::npos) << "message: " << msg << "\nwanted: " << e;
  }
  // A file that exists but is no image: instantiate names the key.
  write("junk.png", "not an image");
  const SceneDesc d = load_scene_file(write("junk.json", R"({"textures": [{"file": "junk.png"}]})"));
  try {
    instantiate(d, 0.0, 64, 64, "junk.json");
    FAIL() << "a junk texture was accepted";
  } catch (const SceneFileError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.json: textures[0].file: "), std::string::npos) << e.what();
  }
  // A missing scene file.
  EXPECT_THROW(load_scene_file((dir_ / "none.json").string()), SceneFileError);
}

bool same_triangles(const ClipStream& a, const ClipStream& b) {
  return a.tris.size() == b.tris.size() &&
         std::memcmp(a.tris.data(), b.tris.data(), a.tris.size() * sizeof(ClipTriangle)) == 0;
}

TEST_F(SceneFiles, AnimationIsPeriodicToTheBit) {
  const std::string base = R"({"camera": {"eye": [0, 1, 6]}, "objects": [)";
  const std::vector<std::pair<std::string, double>> cases = {
      {R"({"geometry": {"torus": {}}, "tessellation": [12, 6], "transform": {"axis": [1, 1, 0]},
           "animation": {"spin_period": 2.5}})", 2.5},
      {R"({"geometry": {"flag": {}}, "tessellation": [12, 6], "animation": {"wave_period": 0.8}})", 0.8},
      // Control points with periods 1.5 and 3 and 0.75: the whole is periodic in 3.
      {R"({"geometry": {"bezier_sweep": {}}, "tessellation": [16, 6], "animation": {"control_motion": [
           {"a": [0, 0, 0.3], "period": 1.5}, {"a": [0, 0.2, 0], "b": [0.2, 0, 0], "period": 3, "phase": 30},
           {"b": [0, 0, 0.4], "period": 0.75}, {"a": [0.1, 0, 0], "period": 3}]}})", 3.0},
  };
  for (const auto& [o, period] : cases) {
    const SceneDesc d = load_scene_file(write("anim.json", base + o + "]}"));
    for (double t : {0.0, 0.3, 1.7}) {
      const ClipStream a = instantiate(d, t, 160, 120).Render(160, 120);
      const ClipStream b = instantiate(d, t + period, 160, 120).Render(160, 120);
      const ClipStream h = instantiate(d, t + period / 2, 160, 120).Render(160, 120);
      ASSERT_FALSE(a.tris.empty());
      EXPECT_TRUE(same_triangles(a, b)) << o << " t " << t;
      EXPECT_FALSE(same_triangles(a, h)) << o << " t " << t;
    }
  }
  EXPECT_EQ(periodic_turns(0.3, 2.0), periodic_turns(2.3, 2.0));
  EXPECT_EQ(periodic_turns(-0.5, 2.0), 0.75);
}

TEST_F(SceneFiles, SphereFileIsTheBuiltInSphere) {
  const std::string path = std::string(RS_SCENES_DIR) + "/sphere.json";
  ASSERT_TRUE(is_scene_file_name(path));
  const SceneDesc d = load_scene_file(path);
  for (auto [w, h] : {std::pair{640, 480}, std::pair{160, 120}, std::pair{200, 200}}) {
    const ClipStream file = instantiate(d, 0.0, w, h).Render(w, h);
    const ClipStream built = build_scene("sphere", w, h);
    ASSERT_EQ(file.tris.size(), built.tris.size());
    EXPECT_TRUE(same_triangles(file, built)) << w << "x" << h;
    EXPECT_EQ(file.draws, built.draws);
    EXPECT_EQ(file.width, built.width);
    // And the model draws the same frame.
    if (w == 160) {
      auto frame_of = [](const ClipStream& s) {
        const fmt::cfg_t cfg = make_cfg(s);
        ModelCore m(cfg);
        m.clear();
        for (const auto& beat : to_hardware(s, cfg)) m.draw(beat);
        return m.frame();
      };
      const Frame a = frame_of(file), b = frame_of(built);
      EXPECT_EQ(a.color, b.color);
      EXPECT_EQ(a.depth, b.depth);
    }
  }
  EXPECT_FALSE(is_scene_file_name("sphere"));
}

}  // namespace
}  // namespace rs
