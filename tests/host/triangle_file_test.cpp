// Triangle files: bit-exact round trips and one test per malformed input.
#include "host/scenes.hpp"
#include "host/reaction_diffusion.hpp"
#include "host/triangle_file.hpp"

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace rs {
namespace {

namespace fs = std::filesystem;

// A per-test scratch file name (tests may run in parallel processes).
std::string scratch(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "rs_host_tests";
  fs::create_directories(dir);
  std::string name = std::string(info->test_suite_name()) + "." + info->name() + "." + tag + "." +
                     std::to_string(::getpid()) + ".tri";
  std::replace(name.begin(), name.end(), '/', '_');  // parameterized test names contain '/'
  return (dir / name).string();
}

std::string write_text(const std::string& tag, const std::string& text) {
  const std::string path = scratch(tag);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// An 8-bit PNG of w x h pixels of ch channels.
void write_png(const std::string& path, int w, int h, int ch, const std::vector<uint8_t>& px) {
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
  OIIO::ImageSpec spec(w, h, ch, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  ASSERT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, px.data()) && out->close());
}

// What the file holds reads back bit for bit: positions, colours and the
// other per-vertex values (the uv, normal and generic groups the writer adds),
// the draws' states and the textures (every level's texels).
void expect_same_bits(const ClipStream& a, const ClipStream& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.draw_list(), b.draw_list()) << "the draws and their states";
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t k = 0; k < a.textures.size(); ++k) {
    ASSERT_TRUE(a.textures[k] && b.textures[k]) << "texture " << k;
    const host::Texture &x = *a.textures[k], &y = *b.textures[k];
    EXPECT_EQ(x.log2_w, y.log2_w) << "texture " << k;
    EXPECT_EQ(x.log2_h, y.log2_h) << "texture " << k;
    ASSERT_EQ(x.levels.size(), y.levels.size()) << "texture " << k;
    for (size_t l = 0; l < x.levels.size(); ++l) {
      EXPECT_EQ(x.levels[l].w, y.levels[l].w) << "texture " << k << " level " << l;
      EXPECT_EQ(x.levels[l].h, y.levels[l].h) << "texture " << k << " level " << l;
      EXPECT_EQ(x.levels[l].texels, y.levels[l].texels) << "texture " << k << " level " << l;
    }
  }
  ASSERT_EQ(a.tris.size(), b.tris.size());
  for (size_t t = 0; t < a.tris.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const ClipVertex &u = a.tris[t].v[i], &v = b.tris[t].v[i];
      ASSERT_EQ(std::memcmp(&u.pos, &v.pos, sizeof u.pos), 0) << "triangle " << t << " vertex " << i;
      ASSERT_EQ(std::memcmp(&u.rgba, &v.rgba, sizeof u.rgba), 0) << "triangle " << t << " vertex " << i;
      ASSERT_TRUE(u.uv == v.uv && u.normal == v.normal && u.generic == v.generic) << "triangle " << t << " vertex " << i;
    }
}

TEST(TriangleFile, RoundTripsEverySceneBitExactly) {
  bool textured = false;
  for (const auto& name : scene_names()) {
    const ClipStream s = build_scene(name, 800, 600);
    textured = textured || !s.textures.empty();
    const std::string path = scratch(name);
    write_triangle_file(path, s);
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    expect_same_bits(s, read_triangle_file(path));
    fs::remove(path);
  }
  EXPECT_TRUE(textured) << "no scene carries a texture: the round trip does not cover them";
}

// The attribute groups of a 'tri' line: each after its word, in any order,
// each at most once; a group left out is derive_surface_values() of the
// position, as in a file without groups; bad groups name what is wrong.
TEST(TriangleFile, AttributeGroupsGiveTheOtherPerVertexValues) {
  const std::string path = write_text("groups", "viewport 8 8\n"
      "tri 0 0 0 1 1 0 0 1 0 1 0 1 normal 0 0 1 -1 0 0 0 0.6 -0.8 uv 0.25 0.5 1 0 0 1\n"
      "tri 0 0 0 1 1 0 0 1 0 1 0 1 1 0 0 1 0 1 0 1 0 0 1 1 generic 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9\n");
  const ClipStream s = read_triangle_file(path);
  ASSERT_EQ(s.tris.size(), 2u);
  EXPECT_EQ(s.tris[0].v[0].uv, glm::vec2(0.25f, 0.5f));
  EXPECT_EQ(s.tris[0].v[2].uv, glm::vec2(0.0f, 1.0f));
  EXPECT_EQ(s.tris[0].v[1].normal, glm::vec3(-1.0f, 0.0f, 0.0f));
  EXPECT_EQ(s.tris[0].v[2].normal, glm::vec3(0.0f, 0.6f, -0.8f));
  ClipVertex d = s.tris[0].v[1];
  derive_surface_values(d);
  EXPECT_EQ(s.tris[0].v[1].generic, d.generic);  // not given: derived from the position
  EXPECT_EQ(s.tris[1].v[2].generic, glm::vec3(0.7f, 0.8f, 0.9f));
  EXPECT_EQ(s.tris[1].v[0].rgba, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  // What the writer writes reads back the same.
  const std::string again = scratch("groups_again");
  write_triangle_file(again, s);
  expect_same_bits(s, read_triangle_file(again));
  fs::remove(path);
  fs::remove(again);
  struct Bad {
    std::string line, words;
  };
  const std::string p12 = "tri 0 0 0 1 1 0 0 1 0 1 0 1";
  for (const Bad& b : {Bad{p12 + " uv 0 0 0 0 0", "'uv' needs 6 numbers (2 per vertex), got 5"},
                       Bad{p12 + " normal 0 0 1 0 0 1 0 0 1 0", "'normal' needs 9 numbers (3 per vertex), got 10"},
                       Bad{p12 + " uv 0 0 0 0 0 0 uv 0 0 0 0 0 0", "'uv' appears twice"},
                       Bad{p12 + " uv 0 0 0 0 0 16", "vertex 2 uv 1 = 16 outside [-16, 16)"},
                       Bad{p12 + " uv 0 0 0 0 -16.5 0", "vertex 2 uv 0 = -16.5 outside [-16, 16)"},
                       Bad{p12 + " normal 0 0 -1.5 0 0 1 0 0 1", "vertex 0 normal 2 = -1.5 outside [-1, 1]"},
                       Bad{p12 + " 1 0 0 1 uv 0 0 0 0 0 0", "missing colour numbers"}}) {
    const std::string bad = write_text("badgroup", "viewport 8 8\n" + b.line + "\n");
    try {
      read_triangle_file(bad);
      ADD_FAILURE() << b.line << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(":2: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.words), std::string::npos) << e.what();
    }
    fs::remove(bad);
  }
}

TEST(TriangleFile, RoundTripsAwkwardFloats) {
  ClipStream s;
  s.width = 1;
  s.height = 4096;
  s.first_state().cull = fmt::cull_mode_e::CullBack;
  const float lim = std::numeric_limits<float>::max();
  const float vals[] = {-0.0f, 1e-40f /* subnormal */, std::numeric_limits<float>::min(), 0.1f, 1.0f / 3.0f,
                        -123456.789f, lim, -lim, 16777217.0f, 3.14159274f};
  int k = 0;
  for (int t = 0; t < 4; ++t) {
    ClipTriangle tri;
    for (auto& v : tri.v) {
      v.pos = {vals[k % 10], vals[(k + 1) % 10], vals[(k + 2) % 10], 0.7f + static_cast<float>(k)};
      v.rgba = {0.0f, 1.0f, 1.0f / 3.0f, std::nextafter(1.0f, 0.0f)};
      ++k;
    }
    s.tris.push_back(tri);
  }
  const std::string path = scratch("awkward");
  write_triangle_file(path, s);
  const ClipStream r = read_triangle_file(path);
  expect_same_bits(s, r);
  EXPECT_TRUE(std::signbit(r.tris[0].v[0].pos.x)) << "-0 keeps its sign";
  fs::remove(path);
}

TEST(TriangleFile, EmptyStreamRoundTrips) {
  ClipStream s;
  s.width = 32;
  s.height = 16;
  const std::string path = scratch("empty");
  write_triangle_file(path, s);
  expect_same_bits(s, read_triangle_file(path));
  fs::remove(path);
}

TEST(TriangleFile, OverwritesAnOlderFile) {
  const std::string path = scratch("over");
  write_triangle_file(path, build_scene("fan", 64, 64));
  write_triangle_file(path, build_scene("fill", 64, 64));
  EXPECT_EQ(read_triangle_file(path).tris.size(), 8u);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  fs::remove(path);
}

TEST(TriangleFile, WriteFailureThrows) {
  EXPECT_THROW(write_triangle_file("/nonexistent-dir/x/y.tri", ClipStream{}), std::runtime_error);
}

TEST(TriangleFile, ReadsDefaultsCommentsAndBlanks) {
  const std::string path = write_text("ok",
                                      "# a comment\n"
                                      "\n"
                                      "   # indented comment\r\n"
                                      "cull none\n"
                                      "viewport 320 200\r\n"
                                      "\t\n"
                                      "tri -1 -1 0 1  1 -1 0 1  0 1 0.5 2\n"
                                      "tri +0.5 .25 1e-3 1   1 0 0 1   0 1 0 1   1 0 0 1 0 1 0 1 0 0 1 0.5\r\n");
  const ClipStream s = read_triangle_file(path);
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 200);
  EXPECT_EQ(s.first_state().cull, fmt::cull_mode_e::CullNone);
  ASSERT_EQ(s.tris.size(), 2u);
  EXPECT_EQ(s.tris[0].v[2].pos, glm::dvec4(0, 1, 0.5, 2));
  for (const auto& v : s.tris[0].v) EXPECT_EQ(v.rgba, glm::vec4(1, 1, 1, 1)) << "default white";
  EXPECT_EQ(s.tris[1].v[0].pos, glm::dvec4(0.5, 0.25, 1e-3, 1));
  EXPECT_EQ(s.tris[1].v[2].rgba, glm::vec4(0, 0, 1, 0.5f));
  fs::remove(path);
}

TEST(TriangleFile, NoTrianglesIsAnEmptyStream) {
  const std::string path = write_text("none", "viewport 10 20\ncull back\n");
  const ClipStream s = read_triangle_file(path);
  fs::remove(path);
  EXPECT_TRUE(s.tris.empty());
  EXPECT_EQ(s.first_state().cull, fmt::cull_mode_e::CullBack);
}

TEST(TriangleFile, MissingFileIsInputError) {
  EXPECT_THROW(read_triangle_file(scratch("does-not-exist")), InputError);
}

// One malformed input: the file's text, the line the error must name and a
// fragment of the expected message.
struct BadCase {
  const char* label;
  const char* text;
  int line;
  const char* fragment;
};

constexpr const char* kTri = "tri 0 0 0 1 1 0 0 1 0 1 0 1";

std::string str(const char* a, const char* b = "", const char* c = "") { return std::string(a) + b + c; }

void PrintTo(const BadCase& bc, std::ostream* os) { *os << bc.label; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, NamesFileLineAndProblem) {
  const BadCase& bc = GetParam();
  const std::string path = write_text(bc.label, bc.text);
  try {
    read_triangle_file(path);
    FAIL() << "accepted: " << bc.text;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    const std::string where = path + ":" + std::to_string(bc.line) + ":";
    EXPECT_EQ(msg.rfind(where, 0), 0u) << "message '" << msg << "' does not start with " << where;
    EXPECT_NE(msg.find(bc.fragment), std::string::npos) << "message '" << msg << "' lacks '" << bc.fragment << "'";
  }
  fs::remove(path);
}

// The texts are built once and kept alive for the whole run.
const std::vector<std::string>& texts() {
  static const std::vector<std::string> t = {
      str("viewport 8 8\nquad 1 2 3\n"),                                          // 0
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 1 0\n"),                       // 1
      str("viewport 8 8\n", kTri, " 1 1 1 1 1 1 1 1 1 1 1\n"),                    // 2
      str("viewport 8 8\n", kTri, " 1 1 1 1 1 1 1 1 1 1 1 1 7\n"),                // 3
      str("viewport 8 8\n\n", "tri 0 0 0 1 1.0x 0 0 1 0 1 0 1\n"),                // 4
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 nan 1 0 1 0 1\n"),                   // 5
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 -inf 0 1\n"),                  // 6
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 0 0 1 0 1\n"),                     // 7
      str("viewport 8 8\n", "tri 0 0 0 -2 1 0 0 1 0 1 0 1\n"),                    // 8
      str("viewport 8 8\n", kTri, " 1 1 1 1 1 1.5 1 1 1 1 1 1\n"),                // 9
      str("viewport 8 8\n", kTri, " 1 1 1 1 1 1 1 1 1 1 -0.25 1\n"),              // 10
      str("# only a comment\n", kTri, "\n"),                                      // 11
      str("# nothing\n\ncull back\n"),                                            // 12
      str("viewport 8 8\ncull none\nviewport 8 8\n"),                             // 13
      str("viewport 0 8\n"),                                                      // 14
      str("viewport 8 4097\n"),                                                   // 15
      str("viewport 8\n"),                                                        // 16
      str("viewport 8 8.5\n"),                                                    // 17
      str("viewport 8 8\n", kTri, "\ncull back\n"),                               // 18
      str("viewport 8 8\ncull front\n"),                                          // 19
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 1e400 0 1\n"),                 // 20
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 1 0 1 extra\n"),               // 21
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 1 0 1 0 0 0 1 0 0 0 1 0 0 0 abc\n"),  // 22
      str(""),                                                                    // 23
      str("viewport 8 8\ncull back\ncull none\n"),                                // 24
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 1 0 1 1 # one too many\n"),   // 25
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 1 0 \x01\xff\n"),             // 26
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 1 0 "),                      // 27: NUL appended below
      str("viewport 8 8\n\xEF\xBB\xBFtri 0 0 0 1 1 0 0 1 0 1 0 1\n"),           // 28
      str("viewport 8 8\n", "tri 0 0 0 1 1 0 0 1 0 1 0 1\\\n"),                // 29
      str("viewport 8 8\ndraw cull=sideways\n"),                                  // 30
      str("viewport 8 8\ndraw depth=lessish\n"),                                  // 31
      str("viewport 8 8\n", kTri, "\ndraw zwrite=2\n"),                           // 32
      str("viewport 8 8\ndraw cwrite=rgbx\n"),                                    // 33
      str("viewport 8 8\ndraw cwrite=rr\n"),                                      // 34
      str("viewport 8 8\ndraw cull\n"),                                           // 35
      str("viewport 8 8\ndraw shading=flat\n"),                                   // 36
      str("viewport 8 8\ndraw cull=back cull=none\n"),                            // 37
      str("viewport 8 8\ndraw attrs=Z,,R\n"),                                     // 38
      str("viewport 8 8\ncull back\ndraw cull=none\n"),                           // 39
      str("viewport 8 8\ndraw cull=none\ncull back\n"),                           // 40
      str("viewport 8 8\ndraw attrs=Z;R\n"),                                      // 41
  };
  return t;
}

INSTANTIATE_TEST_SUITE_P(
    TriangleFile, BadInput,
    ::testing::Values(BadCase{"unknown_keyword", texts()[0].c_str(), 2, "unknown keyword 'quad'"},
                      BadCase{"missing_numbers", texts()[1].c_str(), 2, "missing numbers"},
                      BadCase{"missing_colour_numbers", texts()[2].c_str(), 2, "missing colour numbers"},
                      BadCase{"extra_numbers", texts()[3].c_str(), 2, "extra numbers"},
                      BadCase{"trailing_garbage", texts()[4].c_str(), 3, "'1.0x' is not a number"},
                      BadCase{"nan", texts()[5].c_str(), 2, "vertex 1 z is NaN"},
                      BadCase{"inf", texts()[6].c_str(), 2, "vertex 2 y is infinite"},
                      BadCase{"colour_above_one", texts()[9].c_str(), 2, "vertex 1 colour g = 1.5 outside [0, 1]"},
                      BadCase{"colour_below_zero", texts()[10].c_str(), 2, "vertex 2 colour b = -0.25 outside"},
                      BadCase{"viewport_missing_before_tri", texts()[11].c_str(), 2, "missing 'viewport"},
                      BadCase{"viewport_missing_at_end", texts()[12].c_str(), 3, "missing 'viewport"},
                      BadCase{"viewport_duplicate", texts()[13].c_str(), 3, "duplicate 'viewport' line"},
                      BadCase{"viewport_zero", texts()[14].c_str(), 1, "viewport width 0 not in 1..4096"},
                      BadCase{"viewport_too_tall", texts()[15].c_str(), 1, "viewport height 4097 not in 1..4096"},
                      BadCase{"viewport_one_number", texts()[16].c_str(), 1, "'viewport' needs 2 numbers"},
                      BadCase{"viewport_not_integer", texts()[17].c_str(), 1, "'8.5' is not an integer"},
                      BadCase{"cull_after_tri", texts()[18].c_str(), 3, "'cull' must come before"},
                      BadCase{"cull_unknown_mode", texts()[19].c_str(), 2, "unknown cull mode 'front'"},
                      BadCase{"double_overflow", texts()[20].c_str(), 2, "'1e400' is too large for a double"},
                      BadCase{"extra_token", texts()[21].c_str(), 2, "unknown word 'extra' after 12 numbers"},
                      BadCase{"colour_not_number", texts()[22].c_str(), 2, "'abc' is not a number"},
                      BadCase{"empty_file", texts()[23].c_str(), 1, "missing 'viewport"},
                      BadCase{"cull_duplicate", texts()[24].c_str(), 3, "duplicate 'cull' line"},
                      BadCase{"comment_after_too_many", texts()[25].c_str(), 2, "'tri' with colours needs 24 numbers, got 13"},
                      BadCase{"control_and_binary_bytes_escaped", texts()[26].c_str(), 2, "'\\x01\\xff' is not a number"},
                      BadCase{"byte_order_mark_inside_escaped", texts()[28].c_str(), 2,
                              "unknown keyword '\\xef\\xbb\\xbftri'"},
                      BadCase{"backslash_escaped", texts()[29].c_str(), 2, "'1\\\\' is not a number"},
                      BadCase{"draw_cull_unknown", texts()[30].c_str(), 2,
                              "unknown cull mode 'sideways' (expected none, back or front)"},
                      BadCase{"draw_depth_unknown", texts()[31].c_str(), 2, "unknown depth function 'lessish'"},
                      BadCase{"draw_zwrite_not_bit", texts()[32].c_str(), 3, "zwrite '2' is not 0 or 1"},
                      BadCase{"draw_cwrite_letter", texts()[33].c_str(), 2, "colour write mask 'rgbx' is not none"},
                      BadCase{"draw_cwrite_twice", texts()[34].c_str(), 2, "colour write mask 'rr' names a channel twice"},
                      BadCase{"draw_not_key_value", texts()[35].c_str(), 2, "draw setting 'cull' is not KEY=VALUE"},
                      BadCase{"draw_unknown_key", texts()[36].c_str(), 2, "unknown draw setting 'shading'"},
                      BadCase{"draw_key_twice", texts()[37].c_str(), 2, "draw setting 'cull' given twice"},
                      BadCase{"draw_attrs_empty_name", texts()[38].c_str(), 2, "attribute list 'Z,,R' has an empty name"},
                      BadCase{"draw_after_cull", texts()[39].c_str(), 3, "'draw' cannot follow a 'cull' line"},
                      BadCase{"cull_after_draw", texts()[40].c_str(), 3, "'cull' cannot follow a 'draw' line"},
                      BadCase{"draw_attrs_not_word", texts()[41].c_str(), 2, "attribute name 'Z;R' is not a word"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.label); });

// Texture lines and the draws' texture settings.
constexpr const char* kChecker = "texture 0 checker 4 4 2 ff000000 ffffffff\n";

const std::vector<std::string>& texture_texts() {
  static const std::vector<std::string> t = [] {
    std::string nine = "viewport 8 8\n";
    for (int k = 0; k <= int(fmt::TEX_DESCS); ++k)
      nine += "texture " + std::to_string(k) + " checker 1 1 1 00000000 ffffffff\n";
    return std::vector<std::string>{
        str("viewport 8 8\ndraw tex=decal\n"),                                               // 0
        str("viewport 8 8\ndraw filter=cubic\n"),                                            // 1
        str("viewport 8 8\ndraw wrap=border\n"),                                             // 2
        str("viewport 8 8\ndraw wrapv=clamp wrap=clamp\n"),                                  // 3
        str("viewport 8 8\ndraw proj=ortho\n"),                                              // 4
        str("viewport 8 8\ndraw lod_bias=x\n"),                                              // 5
        str("viewport 8 8\ndraw lod_max=200\n"),                                             // 6
        str("viewport 8 8\ndraw texture=0\n"),                                               // 7
        str("viewport 8 8\n", kChecker, "draw texture=1\n"),                                 // 8
        str("viewport 8 8\n", kChecker, "draw tex=replace\ndraw tex=modulate texture=1\n"),  // 9
        str("viewport 8 8\ndraw tex=replace\n", kChecker),                                   // 10
        str("viewport 8 8\ntexture 1 checker 4 4 2 ff000000 ffffffff\n"),                    // 11
        str("viewport 8 8\n", kChecker, kChecker),                                           // 12
        nine,                                                                                // 13
        str("viewport 8 8\n", kTri, "\ntexture 0 checker 4 4 2 ff000000 ffffffff\n"),        // 14
        str("viewport 8 8\ntexture 0 checker 4 4 2 ff00zz00 ffffffff\n"),                    // 15
        str("viewport 8 8\ntexture 0 checker 4 4 2 ff000000 fffffff\n"),                     // 16
        str("viewport 8 8\ntexture 0 checker 4 4 2 0xff0000 ffffffff\n"),                    // 17
        str("viewport 8 8\ntexture 0 noise 4 4\n"),                                          // 18
        str("viewport 8 8\ntexture 0 checker 4 4 2 ff000000\n"),                             // 19
        str("viewport 8 8\ntexture 0 checker 12 4 2 ff000000 ffffffff\n"),                   // 20
        str("viewport 8 8\ntexture 0 checker 4 -1 2 ff000000 ffffffff\n"),                   // 21
        str("viewport 8 8\ntexture 0 checker 4 4 0 ff000000 ffffffff\n"),                    // 22
        str("viewport 8 8\ntexture 0\n"),                                                    // 23
        str("viewport 8 8\ntexture 0 checker 4 4 2 ff000000 ffffffff levels=0\n"),           // 24
        str("viewport 8 8\ntexture 0 checker 4 4 2 ff000000 ffffffff levels=6\n"),           // 25
        str("viewport 8 8\ntexture 0 file absent.png\n"),                                    // 26
        str("viewport 8 8\ntexture 0 file a.png b.png\n"),                                   // 27
        str("viewport 8 8\ntexture zero checker 4 4 2 ff000000 ffffffff\n"),                 // 28
        str("viewport 8 8\ndraw texture=-1\n"),                                              // 29
        str("viewport 8 8\ndraw lod_min=-128.5\n"),                                          // 30
    };
  }();
  return t;
}

INSTANTIATE_TEST_SUITE_P(
    TriangleFileTextures, BadInput,
    ::testing::Values(
        BadCase{"tex_unknown", texture_texts()[0].c_str(), 2,
                "unknown texture combine 'decal' (expected off, replace or modulate)"},
        BadCase{"filter_unknown", texture_texts()[1].c_str(), 2,
                "unknown texture filter 'cubic' (expected nearest, bilinear, nearest_mip_nearest, "
                "bilinear_mip_nearest or trilinear)"},
        BadCase{"wrap_unknown", texture_texts()[2].c_str(), 2,
                "unknown wrap mode 'border' (expected repeat, clamp or mirror)"},
        BadCase{"wrap_and_wrapv", texture_texts()[3].c_str(), 2, "'wrap' sets both axes"},
        BadCase{"proj_unknown", texture_texts()[4].c_str(), 2, "unknown projection 'ortho' (expected persp or affine)"},
        BadCase{"lod_not_number", texture_texts()[5].c_str(), 2, "lod_bias 'x' is not a number"},
        BadCase{"lod_above_range", texture_texts()[6].c_str(), 2, "lod_max 200 not in [-128, 127.99609375]"},
        BadCase{"texture_undefined", texture_texts()[7].c_str(), 2,
                "texture=0 names no texture (no texture line above)"},
        BadCase{"texture_beyond_defined", texture_texts()[8].c_str(), 3,
                "texture=1 names no texture (the texture lines above define 0..0)"},
        BadCase{"texture_key_beyond_defined", texture_texts()[9].c_str(), 4, "texture=1 names no texture"},
        BadCase{"textured_draw_before_texture", texture_texts()[10].c_str(), 2,
                "the draw textures (tex=replace) with texture 0, which no texture line above defines"},
        BadCase{"texture_index_skips", texture_texts()[11].c_str(), 2, "texture index 1 out of order: expected 0"},
        BadCase{"texture_index_repeated", texture_texts()[12].c_str(), 3, "texture index 0 out of order: expected 1"},
        BadCase{"too_many_textures", texture_texts()[13].c_str(), 2 + int(fmt::TEX_DESCS),
                "too many textures: at most 8"},
        BadCase{"texture_after_triangle", texture_texts()[14].c_str(), 3,
                "'texture' lines come before the first triangle"},
        BadCase{"colour_not_hex", texture_texts()[15].c_str(), 2,
                "checker colour 'ff00zz00' is not 8 hex digits (AABBGGRR: R in bits 7:0)"},
        BadCase{"colour_seven_digits", texture_texts()[16].c_str(), 2, "checker colour 'fffffff' is not 8 hex digits"},
        BadCase{"colour_with_0x", texture_texts()[17].c_str(), 2, "checker colour '0xff0000' is not 8 hex digits"},
        BadCase{"texture_kind_unknown", texture_texts()[18].c_str(), 2,
                "unknown texture kind 'noise' (expected checker, gray_scott or file)"},
        BadCase{"checker_too_few", texture_texts()[19].c_str(), 2,
                "'texture INDEX checker' needs 5 values (LOG2W LOG2H CELL C0 C1), got 4"},
        BadCase{"checker_too_wide", texture_texts()[20].c_str(), 2, "checker width log2 12 not in 0..11"},
        BadCase{"checker_negative_height", texture_texts()[21].c_str(), 2, "checker height log2 -1 not in 0..11"},
        BadCase{"checker_cell_zero", texture_texts()[22].c_str(), 2, "checker cell 0 not in 1..2048"},
        BadCase{"texture_no_kind", texture_texts()[23].c_str(), 2, "'texture' needs an index and a kind"},
        BadCase{"levels_zero", texture_texts()[24].c_str(), 2, "texture levels=0 is not at least 1"},
        BadCase{"levels_beyond_pyramid", texture_texts()[25].c_str(), 2,
                "texture levels=6: the full pyramid of a 16 x 16 texture has 5"},
        BadCase{"texture_file_missing", texture_texts()[26].c_str(), 2, "absent.png"},
        BadCase{"texture_file_two_words", texture_texts()[27].c_str(), 2, "'texture INDEX file' needs one PATH"},
        BadCase{"texture_index_not_integer", texture_texts()[28].c_str(), 2, "texture index 'zero' is not an integer"},
        BadCase{"texture_key_negative", texture_texts()[29].c_str(), 2, "texture=-1 names no texture"},
        BadCase{"lod_below_range", texture_texts()[30].c_str(), 2, "lod_min -128.5 not in [-128, 127.99609375]"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.label); });

// A NUL byte in a number: the message shows it as \x00 (std::string
// literals cannot hold it in the table above).
TEST(TriangleFile, NulByteIsShownEscaped) {
  const std::string path = scratch("nul");
  std::ofstream(path, std::ios::binary) << texts()[27] << std::string("1\0002\n", 4);
  try {
    read_triangle_file(path);
    FAIL() << "accepted a NUL byte";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'1\\x002' is not a number"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\0'), std::string::npos) << "a raw NUL in the message";
  }
  fs::remove(path);
}

// What a user may reasonably write: a comment after a statement, a '+' on
// an integer, a value below a double's range (it is 0), a byte-order mark
// from an editor at the start of the file.
TEST(TriangleFile, AcceptsTrailingCommentsPlusSignsTinyValuesAndAByteOrderMark) {
  const std::string path = write_text("lenient",
                                      "\xEF\xBB\xBF# written by an editor that marks UTF-8\n"
                                      "viewport +64 48   # the size\n"
                                      "cull none# no blank before the comment\n"
                                      "tri -0.5 -0.5 0 1 0.5 -0.5 0 1 0 0.5 1e-50 1 # z underflows to 0\n"
                                      "tri -0.5 -0.5 0 1 0.5 -0.5 0 1 0 0.5 -1e-400 1\n");
  const ClipStream s = read_triangle_file(path);
  EXPECT_EQ(s.width, 64);
  EXPECT_EQ(s.height, 48);
  ASSERT_EQ(s.tris.size(), 2u);
  EXPECT_EQ(s.tris[0].v[2].pos, glm::dvec4(0, 0.5, 1e-50, 1));
  EXPECT_EQ(s.tris[1].v[2].pos.z, 0.0);
  EXPECT_TRUE(std::signbit(s.tris[1].v[2].pos.z)) << "-1e-400 is -0";
  fs::remove(path);
}

// Draw lines: each opens a draw of the triangles after it, with its state;
// keys left out take their defaults; triangles before the first draw line
// are a draw of the defaults; an empty draw is kept.
TEST(TriangleFile, DrawLinesOpenDrawsWithTheirState) {
  const std::string path = write_text("draws",
                                      "viewport 64 48\n"
                                      "tri -1 -1 0 1  1 -1 0 1  0 1 0 1\n"
                                      "draw cull=front depth=gequal zwrite=0 cwrite=rb attrs=depth,R\n"
                                      "tri -1 -1 0 1  1 -1 0 1  0 1 0 1\n"
                                      "tri -1 -1 0 1  1 -1 0 1  0 1 0 1\n"
                                      "draw   # every default\n"
                                      "draw depth=off cwrite=none\n"
                                      "tri -1 -1 0 1  1 -1 0 1  0 1 0 1\n");
  const ClipStream s = read_triangle_file(path);
  fs::remove(path);
  ASSERT_EQ(s.tris.size(), 4u);
  ASSERT_EQ(s.draws.size(), 4u);
  EXPECT_EQ(s.draws[0].first, 0u);
  EXPECT_EQ(s.draws[0].state, DrawState{});
  EXPECT_EQ(s.draws[1].first, 1u);
  const DrawState& d = s.draws[1].state;
  EXPECT_EQ(d.cull, fmt::cull_mode_e::CullFront);
  EXPECT_TRUE(d.depth_test);
  EXPECT_EQ(d.depth_func, fmt::depth_func_e::DepthGequal);
  EXPECT_FALSE(d.depth_write);
  EXPECT_EQ(d.color_write, 0x5u) << "r and b";
  EXPECT_EQ(d.attrs, (std::vector<std::string>{"depth", "R"}));
  EXPECT_EQ(s.draws[2].first, 3u);
  EXPECT_EQ(s.draws[2].state, DrawState{});
  EXPECT_EQ(s.draws[3].first, 3u) << "the draw before it is empty";
  EXPECT_FALSE(s.draws[3].state.depth_test);
  EXPECT_EQ(s.draws[3].state.color_write, 0u);
}

// Every setting of a draw line writes and reads back: each depth function,
// cull mode and colour mask, the attribute lists, empty draws, and the
// triangles in their draws.
TEST(TriangleFile, DrawsRoundTrip) {
  ClipStream s = build_scene("fan", 64, 64);
  const std::vector<ClipTriangle> tris = s.tris;
  s.tris.clear();
  s.draws.clear();
  size_t next = 0;
  for (int k = 0; k < 16; ++k) {
    DrawState st;
    st.cull = fmt::cull_mode_e(k % 3);
    st.depth_test = k % 5 != 4;
    // depth=off carries no function (it means nothing then): the default's.
    st.depth_func = st.depth_test ? fmt::depth_func_e(k % 8) : DrawState{}.depth_func;
    st.depth_write = k % 2 == 0;
    st.color_write = unsigned(k) % 16;
    if (k % 4 == 1) st.attrs = {"color"};
    if (k % 4 == 2) st.attrs = {"Z", "rhw", "texcoord", "G"};
    s.begin_draw(st);
    for (int t = 0; t < k % 3 && next < tris.size(); ++t) s.tris.push_back(tris[next++]);  // some draws empty
  }
  const std::string path = scratch("draws_round_trip");
  write_triangle_file(path, s);
  const ClipStream r = read_triangle_file(path);
  fs::remove(path);
  expect_same_bits(s, r);
  EXPECT_EQ(r.draws, s.draws);
}

// Positions are doubles: values that a float cannot hold (every step of
// 2^-20 up to the input range's end, 2^18) read and write back exactly.
TEST(TriangleFile, PositionsKeepEveryInputStep) {
  ClipStream s;
  s.width = 8;
  s.height = 8;
  const double step = std::ldexp(1.0, -20);
  const double vals[] = {262144.0 - step, -(262144.0 - step), 262143.995, 8.0 + step, 1.0 / 3.0, 1e-300};
  ClipTriangle t;
  for (int k = 0; k < 12; ++k) t.v[k / 4].pos[k % 4] = vals[k % 6];
  s.tris.push_back(t);
  const std::string path = scratch("steps");
  write_triangle_file(path, s);
  const ClipStream r = read_triangle_file(path);
  expect_same_bits(s, r);
  EXPECT_NE(double(float(vals[0])), vals[0]) << "the case a float loses";
  fs::remove(path);
}

// Texture lines, the draws' texture settings and uv groups: a file naming a
// checkerboard and an image (relative to the file's folder) reads as written
// there, and what the writer writes of it (elsewhere) reads back bit for bit.
TEST(TriangleFile, TexturedStreamRoundTripsBitExactly) {
  const fs::path dir = fs::path(scratch("textured")).replace_extension(".dir");
  fs::remove_all(dir);
  fs::create_directories(dir / "img");
  std::vector<uint8_t> px;
  for (int i = 0; i < 8 * 4 * 3; ++i) px.push_back(uint8_t(i * 11 + 5));
  write_png((dir / "img" / "wood.png").string(), 8, 4, 3, px);
  const std::string src = (dir / "in.tri").string();
  std::ofstream(src, std::ios::binary)
      << "viewport 64 48\n"
         "texture 0 checker 4 3 2 ff0000ff 80FFffFF levels=2   # red and translucent white\n"
         "texture 1 file img/wood.png\n"
         "draw cull=back tex=modulate texture=1 filter=bilinear_mip_nearest wrapu=mirror wrapv=clamp "
         "lod_bias=-0.5 lod_min=0.25 lod_max=3 proj=affine\n"
         "tri -1 -1 0 1  1 -1 0 1  0 1 0 1  1 0 0 1 0 1 0 1 0 0 1 1  uv 0 0 1 0 0.5 1\n"
         "draw tex=replace filter=nearest wrap=clamp\n"
         "tri -1 -1 0 1  1 -1 0 1  0 1 0 1  1 1 1 1 1 1 1 1 1 1 1 1  uv -15.5 0.1 15.999 0.333333343 2 -3\n"
         "draw proj=affine   # no texturing, the projection still applies\n";
  const ClipStream s = read_triangle_file(src);
  ASSERT_EQ(s.textures.size(), 2u);
  const host::Texture& c = *s.textures[0];
  EXPECT_EQ(c.log2_w, 4);
  EXPECT_EQ(c.log2_h, 3);
  ASSERT_EQ(c.levels.size(), 2u) << "levels=2";
  EXPECT_EQ(c.levels[0].at(0, 0), 0xFF0000FFu);
  EXPECT_EQ(c.levels[0].at(1, 1), 0xFF0000FFu);
  EXPECT_EQ(c.levels[0].at(2, 0), 0x80FFFFFFu);
  EXPECT_EQ(c.source, "checker 4 3 2 ff0000ff 80ffffff levels=2");
  const host::Texture& w = *s.textures[1];
  EXPECT_EQ(w.log2_w, 3);
  EXPECT_EQ(w.log2_h, 2);
  EXPECT_EQ(w.levels.size(), 4u) << "the full pyramid";
  EXPECT_EQ(w.levels[0].at(1, 0), uint32_t(px[3]) | uint32_t(px[4]) << 8 | uint32_t(px[5]) << 16 | 0xFF000000u);
  ASSERT_EQ(s.draws.size(), 3u);
  const TexDraw& a = s.draws[0].state.tex;
  EXPECT_EQ(s.draws[0].state.cull, fmt::cull_mode_e::CullBack);
  EXPECT_EQ(a.combine, fmt::tex_combine_e::TexModulate);
  EXPECT_EQ(a.texture, 1u);
  EXPECT_EQ(a.filter, fmt::tex_filter_e::TexBilinearMipNearest);
  EXPECT_EQ(a.wrap_u, fmt::tex_wrap_e::WrapMirroredRepeat);
  EXPECT_EQ(a.wrap_v, fmt::tex_wrap_e::WrapClampToEdge);
  EXPECT_EQ(a.lod_bias, -0.5);
  EXPECT_EQ(a.lod_min, 0.25);
  EXPECT_EQ(a.lod_max, 3.0);
  EXPECT_TRUE(a.affine);
  const TexDraw& b = s.draws[1].state.tex;
  EXPECT_EQ(b.combine, fmt::tex_combine_e::TexReplace);
  EXPECT_EQ(b.texture, 0u);
  EXPECT_EQ(b.filter, fmt::tex_filter_e::TexNearest);
  EXPECT_EQ(b.wrap_u, fmt::tex_wrap_e::WrapClampToEdge);
  EXPECT_EQ(b.wrap_v, fmt::tex_wrap_e::WrapClampToEdge);
  EXPECT_EQ(b.lod_bias, TexDraw{}.lod_bias);
  EXPECT_FALSE(b.affine);
  TexDraw affine_only;
  affine_only.affine = true;
  EXPECT_EQ(s.draws[2].state.tex, affine_only);
  EXPECT_EQ(s.tris[0].v[2].uv, glm::vec2(0.5f, 1.0f));
  EXPECT_EQ(s.tris[1].v[1].uv, glm::vec2(15.999f, 0.333333343f));

  // Written into another folder: the image's path is written absolute.
  const std::string out = scratch("textured_out");
  write_triangle_file(out, s);
  const ClipStream r = read_triangle_file(out);
  expect_same_bits(s, r);
  EXPECT_EQ(r.draws, s.draws);
  // Written again, the same text.
  const std::string again = scratch("textured_again");
  write_triangle_file(again, r);
  auto text = [](const std::string& p) {
    std::ostringstream t;
    t << std::ifstream(p, std::ios::binary).rdbuf();
    return t.str();
  };
  EXPECT_EQ(text(out), text(again));
  EXPECT_NE(text(out).find("\ntexture 0 checker 4 3 2 ff0000ff 80ffffff levels=2\n"), std::string::npos) << text(out);
  EXPECT_NE(text(out).find("\ntexture 1 file " + fs::absolute(dir / "img" / "wood.png").string() + "\n"),
            std::string::npos)
      << text(out);
  EXPECT_NE(text(out).find("\ndraw cull=none depth=less zwrite=1 cwrite=rgba attrs=all proj=affine\n"),
            std::string::npos)
      << "only the texture settings that differ from the defaults";
  fs::remove(out);
  fs::remove(again);
  fs::remove_all(dir);
}

// Texture settings of awkward values, set on a stream, round trip exactly.
TEST(TriangleFile, TextureStatesRoundTrip) {
  ClipStream s = build_scene("fan", 64, 64);
  const std::vector<ClipTriangle> tris = s.tris;
  s.tris.clear();
  s.draws.clear();
  for (int k = 0; k < int(fmt::TEX_DESCS); ++k)
    s.textures.push_back(std::make_shared<const host::Texture>(
        host::checker_texture(k % 4, 3 - k % 4, 1 + k, 0x01020304u * uint32_t(k), ~0u - uint32_t(k), k % 3)));
  size_t next = 0;
  for (int k = 0; k < 15; ++k) {
    DrawState st;
    st.tex.combine = fmt::tex_combine_e(k % 3);
    st.tex.texture = size_t(k % fmt::TEX_DESCS);
    st.tex.filter = fmt::tex_filter_e(k % 5);
    st.tex.wrap_u = fmt::tex_wrap_e(k % 3);
    st.tex.wrap_v = fmt::tex_wrap_e((k / 3) % 3);
    st.tex.affine = k % 2 == 1;
    if (k % 4 == 1) st.tex.lod_bias = 1.0 / 3.0;
    if (k % 4 == 2) st.tex.lod_min = -127.99609375;
    if (k % 4 == 3) st.tex.lod_max = 0.1;
    s.begin_draw(st);
    for (int t = 0; t < 2 && next < tris.size(); ++t) {
      ClipTriangle tri = tris[next++];
      for (auto& v : tri.v) v.uv = {1.0f / 3.0f + float(k), -std::nextafter(16.0f, 0.0f)};
      s.tris.push_back(tri);
    }
  }
  const std::string path = scratch("tex_states");
  write_triangle_file(path, s);
  const ClipStream r = read_triangle_file(path);
  fs::remove(path);
  expect_same_bits(s, r);
  EXPECT_EQ(r.draws, s.draws);
}

// A file of the format before textures (no texture lines, no uv groups, no
// texture settings) reads as it did: no textures, every draw untextured, uv
// derived from the position; and an untextured stream writes as it did.
TEST(TriangleFile, FilesWithoutTexturesReadAndWriteAsBefore) {
  const std::string path = write_text("old",
                                      "viewport 16 16\n"
                                      "draw cull=back depth=lequal\n"
                                      "tri -1 -1 0 1  1 -1 0.5 2  0 1 0 1\n"
                                      "tri -1 -1 0 1  1 -1 0 1  0 1 0 1  1 0 0 1 0 1 0 1 0 0 1 1\n");
  const ClipStream s = read_triangle_file(path);
  fs::remove(path);
  EXPECT_TRUE(s.textures.empty());
  ASSERT_EQ(s.draws.size(), 1u);
  EXPECT_EQ(s.draws[0].state.tex, TexDraw{});
  ASSERT_EQ(s.tris.size(), 2u);
  for (const ClipTriangle& t : s.tris)
    for (const ClipVertex& v : t.v) {
      ClipVertex d = v;
      derive_surface_values(d);
      EXPECT_EQ(v.uv, d.uv);
    }
  EXPECT_EQ(s.tris[0].v[1].uv, glm::vec2(0.75f, 0.25f)) << "(p.xy + 1) / 2 of (0.5, -0.5)";
  const std::string out = scratch("old_out");
  write_triangle_file(out, s);
  std::ifstream in(out);
  std::string l1, l2, l3;
  std::getline(in, l1);
  std::getline(in, l2);
  std::getline(in, l3);
  in.close();
  fs::remove(out);
  EXPECT_EQ(l2, "viewport 16 16");
  EXPECT_EQ(l3, "draw cull=back depth=lequal zwrite=1 cwrite=rgba attrs=all") << "no texture lines or settings";
}

// The writer names what it cannot write, before making the file: a texture
// without a source, a draw naming a texture the stream lacks.
TEST(TriangleFile, WriterRefusesTexturesItCannotName) {
  const std::string path = scratch("unnamed");
  fs::remove(path);
  auto refusal = [&path](const ClipStream& s) -> std::string {
    try {
      write_triangle_file(path, s);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  ClipStream s;
  s.textures.push_back(std::make_shared<const host::Texture>(host::checker_texture(1, 1, 1, 0u, ~0u)));
  s.textures.push_back(
      std::make_shared<const host::Texture>(host::procedural_texture(2, 1, host::checkerboard(1, 0u, ~0u))));
  std::string msg = refusal(s);
  EXPECT_NE(msg.find("texture 1 (4 x 2) has no source"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(path));
  s.textures.pop_back();
  DrawState st;
  st.tex.combine = fmt::tex_combine_e::TexReplace;
  st.tex.texture = 1;
  s.begin_draw(st);
  msg = refusal(s);
  EXPECT_NE(msg.find("draw 0 names texture 1, but the stream has 1 textures"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(path));
  host::Texture spaced = host::checker_texture(1, 1, 1, 0u, ~0u);
  spaced.source = "file /a folder/x.png";
  s.draws.clear();
  s.textures = {std::make_shared<const host::Texture>(spaced)};
  msg = refusal(s);
  EXPECT_NE(msg.find("has a blank or '#'"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(path));
}

// Image files a texture line cannot take: the message names the triangle
// file and line, and the image and what is wrong with it.
TEST(TriangleFile, TextureFileRefusalsNameFileLineAndImage) {
  const fs::path dir = fs::path(scratch("images")).replace_extension(".dir");
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_png((dir / "npot.png").string(), 3, 4, 3, std::vector<uint8_t>(36, 9));
  std::ofstream(dir / "garbage.png") << "not an image at all";
  struct Bad {
    std::string texture, words;
  };
  for (const Bad& b : {Bad{"texture 0 file npot.png", "power of two"}, Bad{"texture 0 file garbage.png", "garbage.png"},
                       Bad{"texture 0 file absent.png", "absent.png"}}) {
    const std::string path = (dir / "t.tri").string();
    std::ofstream(path, std::ios::binary) << "viewport 8 8\n" << b.texture << "\n";
    try {
      read_triangle_file(path);
      ADD_FAILURE() << b.texture << " was accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path + ":2: ", 0), 0u) << msg;
      EXPECT_NE(msg.find(b.words), std::string::npos) << msg;
      EXPECT_NE(msg.find((dir / b.texture.substr(15)).string()), std::string::npos) << "the image's path: " << msg;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
// Vertices behind the eye (w <= 0) are the clipper's business, not the reader's.
TEST(TriangleFile, AcceptsVerticesBehindTheEye) {
  for (int k : {7, 8}) {
    const std::string path = ::testing::TempDir() + "/behind_eye_" + std::to_string(k) + ".tri";
    {
      std::ofstream f(path);
      f << texts()[size_t(k)];
    }
    const rs::ClipStream s = rs::read_triangle_file(path);
    ASSERT_EQ(s.tris.size(), 1u);
    EXPECT_LE(std::min({s.tris[0].v[0].pos.w, s.tris[0].v[1].pos.w, s.tris[0].v[2].pos.w}), 0.0);
  }
}

}  // namespace rs


namespace rs {
namespace {

// Draw lines with blend= settings: the named forms and the factor lists read
// as their states, every state round-trips, and bad values name the line.
TEST(TriangleFile, BlendSettingsReadRoundTripAndRefuseBadValues) {
  using enum fmt::blend_factor_e;
  const std::string path = write_text("blend",
                                      "viewport 8 8\n"
                                      "draw blend=alpha\n" + std::string(kTri) + "\n"
                                      "draw blend=add\n" + kTri + "\n"
                                      "draw blend=one,zero\n" + kTri + "\n"
                                      "draw blend=dst_alpha,one_minus_dst_alpha,zero,src_alpha\n" + kTri + "\n"
                                      "draw blend=off\n" + kTri + "\n");
  ClipStream s = read_triangle_file(path);
  fs::remove(path);
  ASSERT_EQ(s.draws.size(), 5u);
  EXPECT_EQ(s.draws[0].state.blend, BlendDraw::alpha());
  EXPECT_EQ(s.draws[1].state.blend, BlendDraw::additive());
  EXPECT_EQ(s.draws[2].state.blend, (BlendDraw{true, BlendOne, BlendZero, BlendOne, BlendZero}));
  EXPECT_EQ(s.draws[3].state.blend, (BlendDraw{true, BlendDstAlpha, BlendOneMinusDstAlpha, BlendZero, BlendSrcAlpha}));
  EXPECT_EQ(s.draws[4].state.blend, BlendDraw{});
  // Every factor in every position round-trips.
  for (int k = 0; k < 6; ++k) {
    DrawState st;
    st.blend = {true, fmt::blend_factor_e(k), fmt::blend_factor_e((k + 1) % 6), fmt::blend_factor_e((k + 2) % 6),
                fmt::blend_factor_e((k + 3) % 6)};
    s.begin_draw(st);
    s.tris.push_back(s.tris.front());
  }
  const std::string out = scratch("blend_rt");
  write_triangle_file(out, s);
  const ClipStream r = read_triangle_file(out);
  fs::remove(out);
  EXPECT_EQ(r.draws, s.draws);
  const struct {
    const char* line;
    const char* fragment;
  } bad[] = {{"draw blend=over\n", "unknown blend factor 'over'"},
             {"draw blend=one,zero,one\n", "has 3 factors"},
             {"draw blend=one,,zero\n", "unknown blend factor ''"},
             {"draw blend=one\n", "has 1 factors"}};
  for (const auto& b : bad) {
    const std::string p = write_text("bad_blend", std::string("viewport 8 8\n") + b.line);
    try {
      read_triangle_file(p);
      ADD_FAILURE() << "accepted: " << b.line;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(p + ":2:", 0), 0u) << msg;
      EXPECT_NE(msg.find(b.fragment), std::string::npos) << msg;
    }
    fs::remove(p);
  }
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// Draw lines with shade= and the material keys: read as their states,
// round-trip, bad values name the line; a Gouraud draw writes none of them.
TEST(TriangleFile, ShadeSettingsReadRoundTripAndRefuseBadValues) {
  const std::string path = write_text("shade",
                                      "viewport 8 8\n"
                                      "draw shade=phong kd=0.5,0.25,1 ks=1,1,1 ambient=0.1,0.2,0.3 le=1,0.9,0.8 shine=96\n" +
                                          std::string(kTri) + "\ndraw shade=toon kd=base\n" + kTri + "\ndraw\n" + kTri +
                                          "\n");
  ClipStream s = read_triangle_file(path);
  fs::remove(path);
  ASSERT_EQ(s.draws.size(), 3u);
  const ShadeDraw& p = s.draws[0].state.shade;
  EXPECT_EQ(p.mode, fmt::shade_mode_e::ShadePhong);
  EXPECT_FALSE(p.kd_from_base);
  EXPECT_EQ(p.kd, glm::vec3(0.5f, 0.25f, 1.0f));
  EXPECT_EQ(p.ks, glm::vec3(1.0f));
  EXPECT_EQ(p.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(p.le, glm::vec3(1.0f, 0.9f, 0.8f));
  EXPECT_EQ(p.shine, 96);
  EXPECT_EQ(s.draws[1].state.shade.mode, fmt::shade_mode_e::ShadeToon);
  EXPECT_TRUE(s.draws[1].state.shade.kd_from_base);
  EXPECT_EQ(s.draws[2].state.shade, ShadeDraw{});
  const std::string out = scratch("shade_rt");
  write_triangle_file(out, s);
  const ClipStream r = read_triangle_file(out);
  std::ifstream text(out);
  const std::string written((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
  fs::remove(out);
  EXPECT_EQ(r.draws, s.draws);
  EXPECT_EQ(written.find("shade=gouraud"), std::string::npos) << "a Gouraud draw writes no shading:\n" << written;
  const struct {
    const char* line;
    const char* fragment;
  } bad[] = {{"draw shade=flat\n", "unknown shading 'flat'"},
             {"draw ks=1,1\n", "is not three numbers R,G,B"},
             {"draw le=1,2,0\n", "le component 2 outside [0, 1]"},
             {"draw shine=256\n", "shine 256 outside 0..255"},
             {"draw kd=red\n", "kd=red is not three numbers R,G,B"}};
  for (const auto& b : bad) {
    const std::string q = write_text("bad_shade", std::string("viewport 8 8\n") + b.line);
    try {
      read_triangle_file(q);
      ADD_FAILURE() << "accepted: " << b.line;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(q + ":2:", 0), 0u) << msg;
      EXPECT_NE(msg.find(b.fragment), std::string::npos) << msg;
    }
    fs::remove(q);
  }
}

// Light and view groups read, and round-trip; a triangle without them writes none.
TEST(TriangleFile, LightAndViewGroupsReadAndRoundTrip) {
  const std::string path = write_text("dirs", "viewport 8 8\n" + std::string(kTri) +
                                                  " light 1 0 0 0 1 0 0 0 -1 view 0 0.6 0.8 0 0 1 -0.6 0 0.8\n" + kTri +
                                                  "\n");
  ClipStream s = read_triangle_file(path);
  fs::remove(path);
  ASSERT_EQ(s.tris.size(), 2u);
  EXPECT_EQ(s.tris[0].v[2].light, glm::vec3(0, 0, -1));
  EXPECT_EQ(s.tris[0].v[0].view, glm::vec3(0, 0.6f, 0.8f));
  EXPECT_EQ(s.tris[1].v[1].light, glm::vec3(0, 0, 1)) << "the default";
  const std::string out = scratch("dirs_rt");
  write_triangle_file(out, s);
  const ClipStream r = read_triangle_file(out);
  std::ifstream text(out);
  std::string line, last;
  while (std::getline(text, line))
    if (line.rfind("tri", 0) == 0) last = line;
  fs::remove(out);
  expect_same_bits(s, r);
  EXPECT_EQ(last.find(" light"), std::string::npos) << last;
  EXPECT_EQ(last.find(" view"), std::string::npos) << last;
  const std::string bad = write_text("bad_dirs", "viewport 8 8\n" + std::string(kTri) + " light 2 0 0 0 1 0 0 0 1\n");
  try {
    read_triangle_file(bad);
    ADD_FAILURE() << "accepted a light component of 2";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 0 light 0 = 2 outside [-1, 1]"), std::string::npos) << e.what();
  }
  fs::remove(bad);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// A Gray-Scott texture line reads as the texture gray_scott_texture() makes
// and writes back as the same line; bad values name the line.
TEST(TriangleFile, GrayScottTextureLineReadsAndRoundTrips) {
  const std::string path =
      write_text("gs", "viewport 8 8\ntexture 0 gray_scott 5 0.0545 0.062 1 0.5 1 300 4 ff000000 ffffffff\n"
                       "draw tex=replace texture=0\n" + std::string(kTri) + "\n");
  const ClipStream s = read_triangle_file(path);
  fs::remove(path);
  ASSERT_EQ(s.textures.size(), 1u);
  host::GrayScottParams p = host::gray_scott_stripes(4, 300);
  const host::Texture want = host::gray_scott_texture(5, p, 0xff000000u, 0xffffffffu);
  EXPECT_EQ(s.textures[0]->levels[0].texels, want.levels[0].texels);
  EXPECT_EQ(s.textures[0]->source, want.source);
  const std::string out = scratch("gs_rt");
  write_triangle_file(out, s);
  const ClipStream r = read_triangle_file(out);
  fs::remove(out);
  EXPECT_EQ(r.textures.at(0)->levels[0].texels, want.levels[0].texels);
  const std::string bad = write_text("gs_bad", "viewport 8 8\ntexture 0 gray_scott 5 0.05 0.06 1 0.5 1 300 4 ff000000\n");
  try {
    read_triangle_file(bad);
    ADD_FAILURE() << "accepted a gray_scott line without its second colour";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: 'texture INDEX gray_scott' needs 10 values"), std::string::npos) << e.what();
  }
  fs::remove(bad);
}

}  // namespace
}  // namespace rs
