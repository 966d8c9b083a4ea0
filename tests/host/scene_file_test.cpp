// Scene files: every geometry kind loads and instantiates, descs round-trip,
// bad files give messages naming the file and the key path, animation is
// periodic to the bit, the keys the built-in scenes need (fov kinds, wrap per
// direction, affine, on_ground, attach) good and bad, and the shipped files
// (scenes/*.json) load, round-trip, instantiate and are what the program
// embeds; scenes/sphere.json is the built-in sphere.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "host/bezier_sweep.hpp"
#include "host/height_field.hpp"
#include "host/polygon_mesh.hpp"
#include "host/scene_file.hpp"
#include "host/scenes.hpp"
#include "host/to_hardware.hpp"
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
  // A file that exists but is no image, named by an object (a texture no
  // object names is never read): instantiate names the key.
  write("junk.png", "not an image");
  const SceneDesc d = load_scene_file(write(
      "junk.json", R"({"textures": [{"file": "junk.png"}], "objects": [{"geometry": {"sphere": {}}, "texture": {}}]})"));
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

// ---- The keys the built-in scenes need.

// The vertical fov and the largest |NDC x|, |NDC y| of the scene's vertices.
struct Fitted {
  float fov;
  double max_x, max_y;
};
Fitted fitted(const Scene& s) {
  Fitted f{s.camera.fov, 0.0, 0.0};
  const glm::dmat4 PV = glm::dmat4(s.camera.P()) * glm::dmat4(s.camera.V());
  for (const Object& o : s.objects)
    for (const VertexData& v : o.geometry->vertices()) {
      const glm::dvec4 c = PV * glm::dmat4(o.transform.M()) * glm::dvec4(glm::dvec3(v.position), 1.0);
      f.max_x = std::max(f.max_x, std::abs(c.x / c.w));
      f.max_y = std::max(f.max_y, std::abs(c.y / c.w));
    }
  return f;
}

TEST_F(SceneFiles, FovAcrossTheSmallerSideAndFitted) {
  const std::string objects = R"("objects": [{"geometry": {"torus": {}}, "tessellation": [24, 12], "transform": {"position": [0.5, 0.2, 0]}}])";
  const SceneDesc side = load_scene_file(write("side.json", R"({"camera": {"eye": [0, 1, 6], "fov_smaller_side": 40}, )" + objects + "}"));
  EXPECT_EQ(side.camera.fov_kind, CameraDesc::Fov::SmallerSide);
  EXPECT_EQ(side.camera.fov, 40.0);
  const double half = std::tan(40.0 / 360.0 * 3.14159265358979323846);
  // Landscape and square: the vertical fov is the smaller side's; portrait: wider.
  EXPECT_FLOAT_EQ(instantiate(side, 0.0, 320, 240).camera.fov, float(40.0 / 180.0 * 3.14159265358979323846));
  EXPECT_FLOAT_EQ(instantiate(side, 0.0, 200, 200).camera.fov, float(40.0 / 180.0 * 3.14159265358979323846));
  EXPECT_FLOAT_EQ(instantiate(side, 0.0, 240, 320).camera.fov, float(2.0 * std::atan(half / 0.75)));
  // Across the smaller side: a portrait screen sees as wide as a landscape one sees high.
  const Camera land = instantiate(side, 0.0, 320, 240).camera, port = instantiate(side, 0.0, 240, 320).camera;
  EXPECT_NEAR(1.0 / land.P()[1][1], half, 1e-6);
  EXPECT_NEAR(1.0 / port.P()[0][0], half, 1e-6);

  // fit: every vertex in the central 80%, touching it in x or y, at any aspect.
  const SceneDesc fit = load_scene_file(write("fit.json", R"({"camera": {"eye": [0, 1, 6], "fit": 0.8}, )" + objects + "}"));
  EXPECT_EQ(fit.camera.fov_kind, CameraDesc::Fov::Fit);
  EXPECT_EQ(fit.camera.fov, 0.8);
  for (auto [w, h] : {std::pair{320, 240}, std::pair{240, 320}, std::pair{100, 100}}) {
    const Fitted f = fitted(instantiate(fit, 0.0, w, h));
    EXPECT_LE(std::max(f.max_x, f.max_y), 0.8 + 1e-5) << w << "x" << h;
    EXPECT_GE(std::max(f.max_x, f.max_y), 0.8 - 1e-5) << w << "x" << h;
  }
  // Written back as the key it came from.
  EXPECT_NE(scene_file_text(side).find("\"fov_smaller_side\": 40"), std::string::npos) << scene_file_text(side);
  EXPECT_NE(scene_file_text(fit).find("\"fit\": 0.8"), std::string::npos);
  EXPECT_EQ(scene_file_text(fit).find("\"fov\""), std::string::npos);

  // A scene that cannot be fitted: a vertex behind the eye.
  const SceneDesc behind = load_scene_file(write("behind.json", R"({"camera": {"eye": [0.5, 0.2, 0], "lookat": [0.5, 0.2, -1], "fit": 0.9}, )" + objects + "}"));
  try {
    instantiate(behind, 0.0, 64, 64, "behind.json");
    FAIL() << "a scene around the eye was fitted";
  } catch (const SceneFileError& e) {
    EXPECT_NE(std::string(e.what()).find("behind.json: camera.fit: the scene cannot be fitted"), std::string::npos) << e.what();
  }
}

TEST_F(SceneFiles, WrapPerDirectionAndAffine) {
  const SceneDesc d = load_scene_file(write("wrap.json", R"({"textures": [{"checker": {}}], "objects": [
    {"geometry": {"sphere": {}}, "texture": {"wrap": ["repeat", "mirror"], "affine": true}},
    {"geometry": {"sphere": {}}, "texture": {"wrap": "clamp"}}]})"));
  ASSERT_TRUE(d.objects[0].texture && d.objects[1].texture);
  EXPECT_EQ(d.objects[0].texture->wrap_u, fmt::tex_wrap_e::WrapRepeat);
  EXPECT_EQ(d.objects[0].texture->wrap_v, fmt::tex_wrap_e::WrapMirroredRepeat);
  EXPECT_TRUE(d.objects[0].texture->affine);
  EXPECT_EQ(d.objects[1].texture->wrap_u, fmt::tex_wrap_e::WrapClampToEdge);
  EXPECT_EQ(d.objects[1].texture->wrap_v, fmt::tex_wrap_e::WrapClampToEdge);
  EXPECT_FALSE(d.objects[1].texture->affine);
  const Scene s = instantiate(d, 0.0, 64, 64);
  EXPECT_EQ(s.objects[0].texture.wrap_u, fmt::tex_wrap_e::WrapRepeat);
  EXPECT_EQ(s.objects[0].texture.wrap_v, fmt::tex_wrap_e::WrapMirroredRepeat);
  EXPECT_TRUE(s.objects[0].texture.affine);
  EXPECT_EQ(s.objects[1].texture.wrap_v, fmt::tex_wrap_e::WrapClampToEdge);
  // The draws carry them.
  const ClipStream c = s.Render(64, 64);
  ASSERT_EQ(c.draws.size(), 2u);
  EXPECT_TRUE(c.draws[0].state.tex.affine);
  EXPECT_EQ(c.draws[0].state.tex.wrap_v, fmt::tex_wrap_e::WrapMirroredRepeat);
  EXPECT_FALSE(c.draws[1].state.tex.affine);
  // Equal directions are written as one word, different ones as [u, v].
  const std::string text = scene_file_text(d);
  EXPECT_NE(text.find("\"repeat\",\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\"wrap\": \"clamp\""), std::string::npos) << text;
}

TEST_F(SceneFiles, SpineOnTheGroundAndObjectsAttachedToItsEnd) {
  const std::string text = R"({"objects": [
    {"geometry": {"height_field": {"origin": [-4, -4], "size": [8, 8], "amplitude": 0.3, "seed": 5}}, "tessellation": [8, 8]},
    {"geometry": {"bezier_sweep": {"control": [[-1.5, 7, 0], [-0.5, -3, 1], [0.5, 0, -1], [1.5, 2, 0.5]],
                                   "on_ground": {"object": 0, "lift": 0.2}}},
     "tessellation": [16, 6],
     "animation": {"control_motion": [{"a": [0, 0.5, 0.2], "period": 2}, {"period": 2}, {"period": 2}, {"b": [0.3, 0, 0], "period": 4}]}},
    {"geometry": {"ellipsoid": {"radii": [0.3, 0.1, 0.2]}}, "tessellation": [8, 4],
     "transform": {"axis": [0, 1, 0], "angle": 10}, "attach": {"object": 1, "offset": [0.2, 0.05, 0.1], "turn": true}},
    {"geometry": {"sphere": {"radius": 0.05}}, "tessellation": [6, 3], "attach": {"object": 1, "offset": [0.3, 0.1, -0.1]}}
  ]})";
  const SceneDesc d = load_scene_file(write("snake.json", text));
  ASSERT_TRUE(d.objects[1].geometry.bezier_sweep.on_ground);
  EXPECT_EQ(d.objects[1].geometry.bezier_sweep.on_ground->lift, 0.2);
  ASSERT_TRUE(d.objects[2].attach && d.objects[3].attach);
  EXPECT_TRUE(d.objects[2].attach->turn);
  EXPECT_FALSE(d.objects[3].attach->turn);
  EXPECT_EQ(d.objects[3].attach->offset, glm::dvec3(0.3, 0.1, -0.1));

  for (double t : {0.0, 0.7, 1.9}) {
    const Scene s = instantiate(d, t, 160, 120);
    const auto& field = dynamic_cast<const HeightField&>(*s.objects[0].geometry);
    const auto& sweep = dynamic_cast<const BezierSweep&>(*s.objects[1].geometry);
    // Each control point, moved, on the ground: y is the field's height plus the lift (the given y and
    // the motion's y do not count).
    for (std::size_t k = 0; k < 4; ++k) {
      const glm::vec3 p = sweep.control[k];
      EXPECT_NEAR(p.y, field.height(p.x, p.z) + 0.2, 1e-5) << "t " << t << " point " << k;
    }
    EXPECT_NE(sweep.control[0].z, 0.0f);  // the motion moved it
    // The head: at the spine's end plus the offset along (fwd, up, side), turned so that +x is fwd.
    const BezierSweep::Frame f = sweep.frame(1.0);
    const glm::dvec3 fwd = glm::normalize(glm::dvec3(f.tangent.x, 0.0, f.tangent.z));
    const glm::dvec3 side(-fwd.z, 0.0, fwd.x);
    const glm::dvec3 head = f.point + 0.2 * fwd + glm::dvec3(0, 0.05, 0) + 0.1 * side;
    const ModelTransform& ht = s.objects[2].transform;
    EXPECT_NEAR(glm::length(glm::dvec3(ht.pos) - head), 0.0, 1e-5) << t;
    EXPECT_EQ(ht.rotAxis, glm::vec3(0, 1, 0));
    EXPECT_NEAR(ht.rotAngle, 10.0 / 180.0 * 3.14159265358979323846 + std::atan2(-fwd.z, fwd.x), 1e-5);
    const glm::dvec3 head_x = glm::dvec3(ht.M() * glm::vec4(1, 0, 0, 0));
    EXPECT_NEAR(glm::dot(glm::normalize(head_x), glm::dvec3(glm::rotate(glm::dmat4(1.0), 10.0 / 180.0 * 3.14159265358979323846,
                                                                           glm::dvec3(0, 1, 0)) * glm::dvec4(fwd, 0.0))),
                1.0, 1e-5);
    // The eye: placed, not turned.
    const ModelTransform& et = s.objects[3].transform;
    EXPECT_NEAR(glm::length(glm::dvec3(et.pos) - (f.point + 0.3 * fwd + glm::dvec3(0, 0.1, 0) - 0.1 * side)), 0.0, 1e-5);
    EXPECT_EQ(et.rotAngle, 0.0f);
  }
  // Written and read back.
  const std::string again = (dir_ / "again.json").string();
  write_scene_file(again, d);
  EXPECT_EQ(load_scene_file(again), d);

  // Bad references: not earlier, not the right kind, not an index, a turn about another axis.
  struct Case {
    std::string text;
    std::string expect;
  };
  const std::string field = R"({"geometry": {"height_field": {}}, "tessellation": [2, 2]})";
  const std::string sweep = R"({"geometry": {"bezier_sweep": {}}})";
  const std::vector<Case> cases = {
      {R"({"objects": [{"geometry": {"bezier_sweep": {"on_ground": {"object": 0}}}}]})",
       "objects[0].geometry.bezier_sweep.on_ground.object: expected the index of an earlier height_field object (none comes before this one), got 0"},
      {R"({"objects": [)" + field + R"(, {"geometry": {"bezier_sweep": {"on_ground": {"object": 2}}}}, )" + field + "]}",
       "objects[1].geometry.bezier_sweep.on_ground.object: expected the index of an earlier height_field object (0..0), got 2"},
      {R"({"objects": [{"geometry": {"sphere": {}}}, {"geometry": {"bezier_sweep": {"on_ground": {"object": 0}}}}]})",
       "objects[1].geometry.bezier_sweep.on_ground.object: expected the index of an earlier height_field object, got 0 (a sphere)"},
      {R"({"objects": [)" + field + R"(, {"geometry": {"bezier_sweep": {"on_ground": {"object": "sand"}}}}]})",
       "objects[1].geometry.bezier_sweep.on_ground.object: expected the index of an earlier height_field object, got a string"},
      {R"({"objects": [)" + field + R"(, {"geometry": {"bezier_sweep": {"on_ground": {"lift": 0.1}}}}]})",
       "objects[1].geometry.bezier_sweep.on_ground: missing required key \"object\""},
      {R"({"objects": [)" + field + R"(, {"geometry": {"bezier_sweep": {"on_ground": {"object": 0, "height": 1}}}}]})",
       "objects[1].geometry.bezier_sweep.on_ground: unknown key \"height\" (accepted: object, lift)"},
      {R"({"objects": [)" + field + R"(, {"geometry": {"sphere": {}}, "attach": {"object": 0}}]})",
       "objects[1].attach.object: expected the index of an earlier bezier_sweep object, got 0 (a height_field)"},
      {R"({"objects": [{"geometry": {"sphere": {}}, "attach": {"object": 1}}, )" + sweep + "]}",
       "objects[0].attach.object: expected the index of an earlier bezier_sweep object (none comes before this one), got 1"},
      {R"({"objects": [)" + sweep + R"(, {"geometry": {"sphere": {}}, "attach": {"object": -1}}]})",
       "objects[1].attach.object: expected the index of an earlier bezier_sweep object (0..0), got -1"},
      {R"({"objects": [)" + sweep + R"(, {"geometry": {"sphere": {}}, "attach": {"offset": [0, 0, 0]}}]})",
       "objects[1].attach: missing required key \"object\""},
      {R"({"objects": [)" + sweep + R"(, {"geometry": {"sphere": {}}, "attach": {"object": 0, "offset": [1, 2]}}]})",
       "objects[1].attach.offset: expected an array of 3 numbers, got an array of 2"},
      {R"({"objects": [)" + sweep + R"(, {"geometry": {"sphere": {}}, "attach": {"object": 0, "turn": "yes"}}]})",
       "objects[1].attach.turn: expected true or false, got a string"},
      {R"({"objects": [)" + sweep + R"(, {"geometry": {"sphere": {}}, "transform": {"axis": [1, 0, 0], "angle": 30},
          "attach": {"object": 0, "turn": true}}]})",
       "objects[1].attach.turn: a turned object rotates about y: expected the transform's axis [0, 1, 0], got [1.0,0.0,0.0]"},
      {R"({"objects": [)" + sweep + R"(, {"geometry": {"sphere": {}}, "attach": {"object": 0, "spin": true}}]})",
       "objects[1].attach: unknown key \"spin\" (accepted: object, offset, turn)"},
      // And the other new keys.
      {R"({"camera": {"fov": 50, "fit": 0.9}})", "camera.fit: expected one of fov, fov_smaller_side, fit, got both \"fov\" and \"fit\""},
      {R"({"camera": {"fov_smaller_side": 50, "fov": 40}})",
       "camera.fov_smaller_side: expected one of fov, fov_smaller_side, fit, got both \"fov\" and \"fov_smaller_side\""},
      {R"({"camera": {"fov_smaller_side": 180}})",
       "camera.fov_smaller_side: expected a number in (0, 180) (degrees across the screen's smaller side), got 180"},
      {R"({"camera": {"fov_smaller_side": "wide"}})", "camera.fov_smaller_side: expected a number in (0, 180)"},
      {R"({"camera": {"fit": 0}})", "camera.fit: expected a number in (0, 1] (the fraction of the screen the scene fills), got 0"},
      {R"({"camera": {"fit": 1.5}})", "camera.fit: expected a number in (0, 1]"},
      {R"({"textures": [{"checker": {}}], "objects": [{"geometry": {"sphere": {}}, "texture": {"wrap": ["repeat"]}}]})",
       "objects[0].texture.wrap: expected one of repeat, clamp, mirror or an array [u, v] of 2 of them, got an array of 1"},
      {R"({"textures": [{"checker": {}}], "objects": [{"geometry": {"sphere": {}}, "texture": {"wrap": ["repeat", "tile"]}}]})",
       "objects[0].texture.wrap[1]: expected one of repeat, clamp, mirror, got \"tile\""},
      {R"({"textures": [{"checker": {}}], "objects": [{"geometry": {"sphere": {}}, "texture": {"wrap": 2}}]})",
       "objects[0].texture.wrap: expected a string, one of repeat, clamp, mirror, got the integer 2"},
      {R"({"textures": [{"checker": {}}], "objects": [{"geometry": {"sphere": {}}, "texture": {"affine": 1}}]})",
       "objects[0].texture.affine: expected true or false, got the integer 1"},
  };
  for (const Case& c : cases) {
    const std::string msg = refusal(c.text);
    ASSERT_FALSE(msg.empty()) << c.text;
    EXPECT_NE(msg.find((dir_ / "bad.json").string() + ": "), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "message: " << msg << "\nwanted: " << c.expect;
  }
}

TEST_F(SceneFiles, RoundTripOfTheNewKeys) {
  SceneDesc x;
  for (const CameraDesc::Fov kind : {CameraDesc::Fov::Vertical, CameraDesc::Fov::SmallerSide, CameraDesc::Fov::Fit}) {
    x.camera.fov_kind = kind;
    x.camera.fov = kind == CameraDesc::Fov::Fit ? 0.85 : 1.0 / 3.0 * 100.0;
    x.textures.assign(1, TextureDesc{});
    x.objects.clear();
    ObjectDesc field;
    field.geometry.kind = GeometryDesc::Kind::HeightField;
    x.objects.push_back(field);
    ObjectDesc body;
    body.geometry.kind = GeometryDesc::Kind::BezierSweep;
    body.geometry.bezier_sweep.on_ground = OnGroundDesc{0, 0.16};
    body.texture = ObjectTextureDesc{};
    body.texture->wrap_u = fmt::tex_wrap_e::WrapMirroredRepeat;
    body.texture->wrap_v = fmt::tex_wrap_e::WrapClampToEdge;
    body.texture->affine = true;
    x.objects.push_back(body);
    ObjectDesc head;
    head.geometry.kind = GeometryDesc::Kind::Ellipsoid;
    head.attach = AttachDesc{1, {0.15, 0.03, -0.1}, true};
    x.objects.push_back(head);
    const std::string path = (dir_ / "new.json").string();
    write_scene_file(path, x);
    EXPECT_EQ(load_scene_file(path), x) << scene_file_text(x);
  }
}

// ---- The shipped scene files.

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST_F(SceneFiles, ShippedFilesLoadRoundTripInstantiateAndAreEmbedded) {
  // Every file of scenes/ is built in, and every built-in scene not generated in code has one.
  std::vector<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(RS_SCENES_DIR))
    if (e.path().extension() == ".json") on_disk.push_back(e.path().stem().string());
  std::sort(on_disk.begin(), on_disk.end());
  EXPECT_EQ(builtin_scene_file_names(), on_disk);
  for (const std::string& n : scene_names()) {
    const bool generated = n == "fill" || n == "fan" || n == "subpixel";
    EXPECT_EQ(std::find(on_disk.begin(), on_disk.end(), n) != on_disk.end(), !generated) << n;
  }
  for (const char* generated : {"fill", "fan", "subpixel"}) {
    try {
      builtin_scene_file(generated);
      ADD_FAILURE() << generated << " has a file";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("generated in code"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(builtin_scene_file("bogus"), std::invalid_argument);

  for (const std::string& n : on_disk) {
    SCOPED_TRACE(n);
    const fs::path path = fs::path(RS_SCENES_DIR) / (n + ".json");
    const std::string text = file_text(path);
    // The embedded text is the file's, and it opens with its comment header.
    EXPECT_EQ(builtin_scene_file(n), text);
    EXPECT_EQ(text.rfind("// The built-in scene \"" + n + "\"", 0), 0u) << text.substr(0, 80);
    const SceneDesc d = load_scene_file(path.string());
    EXPECT_EQ(parse_scene_file(builtin_scene_file(n), n), d);
    // load(write(d)) == d.
    const std::string again = (dir_ / (n + ".json")).string();
    write_scene_file(again, d);
    EXPECT_EQ(load_scene_file(again), d);
    EXPECT_EQ(scene_file_text(load_scene_file(again)), scene_file_text(d));
    // Instantiates, and the file's stream is the built-in scene's.
    for (auto [w, h] : {std::pair{320, 240}, std::pair{240, 320}}) {
      const ClipStream file = instantiate(d, 0.0, w, h).Render(w, h);
      EXPECT_GT(file.tris.size(), 0u);
      const ClipStream built = build_scene(n, w, h);
      EXPECT_TRUE(same_triangles(file, built)) << w << "x" << h;
      EXPECT_EQ(file.draws, built.draws);
    }
  }
}

}  // namespace
}  // namespace rs
