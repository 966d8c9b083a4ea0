// The rastersim program, run as a user would (popen of the built binary):
// bad input of every kind is refused with a non-zero exit, a message naming
// the flag or the file and line, and no files in the --out directory; good
// runs write every output, with values a reader gets back exactly.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../cli_run.hpp"
#include "frames_common.hpp"
#include "host/triangle_file.hpp"
#include "output/images.hpp"

namespace rs::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Starts rastersim with `args` (stdout and stderr into one pipe).
FILE* start(const std::string& args) {
  const std::string cmd = q(RASTERSIM_EXE) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) ADD_FAILURE() << "popen failed: " << cmd;
  return p;
}


// Several runs at once: the program takes most of a second just to start
// (it links OpenImageIO and its ~250 libraries), which adds up over dozens
// of bad inputs.
std::vector<Cmd> rastersim_all(const std::vector<std::string>& args, size_t at_once = 4) {
  std::vector<Cmd> out;
  for (size_t i = 0; i < args.size(); i += at_once) {
    std::vector<FILE*> running;
    for (size_t j = i; j < std::min(args.size(), i + at_once); ++j) running.push_back(start(args[j]));
    for (FILE* p : running) out.push_back(finish(p));
  }
  return out;
}

// Every entry below `dir`, relative, with file contents: "unchanged" means equal.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  if (!fs::exists(dir)) return m;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::string content;
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      content = s.str();
    }
    m[fs::relative(e.path(), dir).string()] = content;
  }
  return m;
}

// A scratch area: inputs in in/, outputs go to work/out (work/ otherwise empty,
// so a leftover staging directory would show).
class FramesCli : public ::testing::Test {
 protected:
  TempDir tmp;
  fs::path in = tmp.path() / "in";
  fs::path work = tmp.path() / "work";
  fs::path out = work / "out";
  void SetUp() override {
    fs::create_directories(in);
    fs::create_directories(work);
  }

  // A command that must fail: non-zero exit, each of `names` in the message,
  // and nothing written (each case has its own --out under work/, and work/
  // must stay empty). Cases are collected and run together by
  // run_refusals(), at the latest when the test ends.
  struct Refusal {
    std::string args;
    std::vector<std::string> names;
    std::string label;
  };
  std::vector<Refusal> pending_;

  void expect_refused(const std::string& args, const std::vector<std::string>& names, const std::string& label = "") {
    pending_.push_back({args, names, label});
  }

  void run_refusals() {
    std::vector<std::string> cmds;
    for (size_t i = 0; i < pending_.size(); ++i)
      cmds.push_back(pending_[i].args + " --out " + q((work / ("out" + std::to_string(i))).string()));
    const std::vector<Cmd> res = rastersim_all(cmds);
    for (size_t i = 0; i < pending_.size(); ++i) {
      const Refusal& c = pending_[i];
      const Cmd& r = res[i];
      SCOPED_TRACE(c.label.empty() ? c.args : c.label + ": " + c.args);
      EXPECT_NE(r.code, 0) << r.out;
      EXPECT_LT(r.code, 3) << "bad input is exit code 1 or 2\n" << r.out;
      for (const auto& n : c.names) EXPECT_NE(r.out.find(n), std::string::npos) << "'" << n << "' not in:\n" << r.out;
      EXPECT_FALSE(fs::exists(work / ("out" + std::to_string(i))));
    }
    for (const auto& e : fs::directory_iterator(work)) ADD_FAILURE() << "a refused run left " << e.path();
    pending_.clear();
  }

  void TearDown() override {
    if (!pending_.empty()) run_refusals();
  }

  // A triangle file in in/ that must be refused naming file:line and `what`.
  void expect_bad_file(const std::string& name, const std::string& text, int line, const std::string& what) {
    const std::string path = write_file(in / (name + ".tri"), text);
    expect_refused("render --triangles " + q(path), {path + ":" + std::to_string(line) + ":", what}, name);
  }
};

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

struct Image {
  int w = 0, h = 0, channels = 0;
  OIIO::TypeDesc format;
  std::vector<uint32_t> u32;  // UINT32 images
  std::vector<float> f32;     // FLOAT images
  std::vector<uint8_t> u8;    // UINT8 images
};

Image read_image(const fs::path& p) {
  Image img;
  auto file = OIIO::ImageInput::open(p.string());
  if (!file) {
    ADD_FAILURE() << "cannot open " << p << ": " << OIIO::geterror();
    return img;
  }
  const OIIO::ImageSpec& spec = file->spec();
  img.w = spec.width;
  img.h = spec.height;
  img.channels = spec.nchannels;
  img.format = spec.format;
  const size_t n = size_t(img.w) * img.h * img.channels;
  bool ok = true;
  if (spec.format == OIIO::TypeDesc::UINT32) {
    img.u32.resize(n);
    ok = file->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT32, img.u32.data());
  } else if (spec.format == OIIO::TypeDesc::FLOAT) {
    img.f32.resize(n);
    ok = file->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.f32.data());
  } else {
    img.u8.resize(n);
    ok = file->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT8, img.u8.data());
  }
  EXPECT_TRUE(ok) << p << ": " << file->geterror();
  file->close();
  return img;
}

const std::vector<std::string> kOutputs = {"color.png", "depth.tif", "ids.tif",
                                           "overdraw.tif", "overdraw.png", "stats.json"};

// The files of an output directory, as the frame they encode.
void expect_outputs_show(const fs::path& dir, const Frame& want) {
  for (const auto& f : kOutputs) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const Image ids = read_image(dir / "ids.tif");
  EXPECT_EQ(ids.format, OIIO::TypeDesc::UINT32);
  EXPECT_EQ(ids.channels, 1);
  EXPECT_EQ(ids.w, want.width);
  EXPECT_EQ(ids.h, want.height);
  EXPECT_EQ(ids.u32, want.ids);
  const Image od = read_image(dir / "overdraw.tif");
  EXPECT_EQ(od.format, OIIO::TypeDesc::UINT32);
  EXPECT_EQ(od.u32, want.overdraw);
  const Image depth = read_image(dir / "depth.tif");
  EXPECT_EQ(depth.format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(depth.channels, 1);
  ASSERT_EQ(depth.f32.size(), want.depth.size());
  size_t depth_bad = 0;
  for (size_t i = 0; i < want.depth.size(); ++i) depth_bad += depth.f32[i] != depth_to_float(want.depth[i]);
  EXPECT_EQ(depth_bad, 0u);
  const Image col = read_image(dir / "color.png");
  EXPECT_EQ(col.format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(col.channels, 4);
  ASSERT_EQ(col.u8.size(), want.color.size() * 4);
  size_t col_bad = 0;
  for (size_t i = 0; i < want.color.size(); ++i)
    for (int c = 0; c < 4; ++c) col_bad += col.u8[4 * i + c] != ((want.color[i] >> (8 * c)) & 0xFF);
  EXPECT_EQ(col_bad, 0u);
}

const char* kTri = "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0 1\n";
const std::string kHead = "# a test\nviewport 160 120\n";  // the first triangle is on line 3

TEST_F(FramesCli, UnknownScene) { expect_refused("render --scene bogus", {"unknown scene 'bogus'", "sphere"}); }

TEST_F(FramesCli, BadEngine) { expect_refused("render --scene sphere --engine gpu", {"--engine", "gpu"}); }

TEST_F(FramesCli, BadSizes) {
  for (const char* s : {"0x5", "5000x10", "10x4097", "abc", "10x", "x10", "10x5x3", "-1x5", ""}) {
    expect_refused(std::string("render --scene sphere --engine model --size ") + q(s), {"--size"});
  }
}

TEST_F(FramesCli, WaveFlagsMustGoTogether) {
  const std::string wave = (tmp.path() / "w.fst").string();
  expect_refused("render --scene sphere --size 16x16 --wave " + q(wave), {"--wave"});
  expect_refused("render --scene sphere --size 16x16 --wave-span 1:2", {"--wave"});
  expect_refused("render --scene sphere --size 16x16 --wave-cycles 1:2", {"--wave"});
  expect_refused("render --scene sphere --size 16x16 --engine model --wave " + q(wave) + " --wave-span 1:2",
                 {"--wave", "--engine"});
  for (const char* s : {"1:", "12", "a:b", "-1:2"}) {
    expect_refused("render --scene sphere --size 16x16 --wave " + q(wave) + " --wave-span " + q(s), {"--wave-span"});
  }
  expect_refused("render --scene sphere --size 16x16 --wave " + q(wave) + " --wave-cycles 5:3", {"--wave-cycles"});
  run_refusals();
  EXPECT_FALSE(fs::exists(wave));
}

TEST_F(FramesCli, OtherBadFlags) {
  expect_refused("render --scene sphere --bogus", {"--bogus"});
  expect_refused("render --scene sphere --stall-in 2", {"--stall-in"});
  expect_refused("render --scene sphere --stall-out -1", {"--stall-out"});
  expect_refused("render --triangles " + q((in / "absent.tri").string()), {"absent.tri"});
  expect_refused("frobnicate", {});
  expect_refused("render --scene sphere --freeze-after x", {"--freeze-after"});
  expect_refused("render --scene sphere --fault-span 3", {"--fault-span"});
  expect_refused("render --scene sphere --engine model --fault-span 3:4", {"--fault-span"});
  expect_refused("render --scene sphere --engine rtl --fault-span 3:4", {"--fault-span"});
  // --out itself missing.
  const Cmd r = rastersim("render --scene sphere");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
}

// Failures found after the outputs were set up leave nothing either: no
// file, no staging, and no folder made on the way to an output.
TEST_F(FramesCli, LateFailuresLeaveNoFiles) {
  // The centre pixel of the sphere scene needs the model: with --engine rtl, auto cannot pick a span.
  expect_refused("render --scene sphere --size 16x16 --engine rtl --wave " + q((work / "w.fst").string()) +
                     " --wave-span auto --dump-triangles " + q((work / "no/dir/d.tri").string()),
                 {"--wave-span auto"});
  // A bad triangle file, with outputs whose folders do not exist yet.
  const std::string bad = write_file(in / "late_bad.tri", kHead + "tri 1 2 3\n");
  expect_refused("render --triangles " + q(bad) + " --dump-triangles " + q((work / "a/b/d.tri").string()) +
                     " --wave " + q((work / "c/w.fst").string()) + " --wave-span 0:8",
                 {bad + ":3:"});
}

// An output that cannot be written is named before anything is read or
// simulated: a file in the way of --out is reported even though the
// triangle file is bad too (which would be found first otherwise).
TEST_F(FramesCli, OutputPathsAreCheckedFirst) {
  const fs::path blocker = in / "a_file";
  write_file(blocker, "x");
  const std::string bad = write_file(in / "first_bad.tri", kHead + "tri 1 2 3\n");
  const Cmd r = rastersim("render --triangles " + q(bad) + " --out " + q(blocker.string()) + " --dump-triangles " +
                          q((work / "d.tri").string()));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("--out " + blocker.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Not a directory"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("first_bad.tri"), std::string::npos) << "the input was read before the outputs were checked\n"
                                                             << r.out;
  EXPECT_TRUE(fs::is_empty(work));
  // Each output flag names its own path.
  expect_refused("render --scene fill --size 8x8 --dump-triangles " + q((blocker / "d.tri").string()),
                 {"--dump-triangles", (blocker / "d.tri").string(), "Not a directory"});
  expect_refused("render --scene fill --size 8x8 --dump-triangles " + q(in.string()), {"--dump-triangles", "Is a directory"});
  expect_refused("render --scene fill --size 8x8 --wave " + q((blocker / "w.fst").string()) + " --wave-cycles 0:9",
                 {"--wave", "Not a directory"});
}

TEST_F(FramesCli, BadInputLeavesExistingOutputUnchanged) {
  fs::create_directories(out);
  write_file(out / "color.png", "an older run's file");
  write_file(out / "stats.json", "{}");
  const auto before = snapshot(work);
  const std::string bad = write_file(in / "bad.tri", kHead + "tri 1 2 3\n");
  const Cmd r = rastersim("render --triangles " + q(bad) + " --out " + q(out.string()));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(snapshot(work), before);
  const Cmd r2 = rastersim("render --scene nope --out " + q(out.string()));
  EXPECT_NE(r2.code, 0) << r2.out;
  EXPECT_EQ(snapshot(work), before);
}

TEST_F(FramesCli, MalformedTriangleFiles) {
  expect_bad_file("missing_numbers", kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0\n", 3, "missing numbers");
  expect_bad_file("missing_colours", kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0 1  1\n", 3, "colour");
  expect_bad_file("extra_numbers", kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0 1" + std::string(13 * 2, ' ') +
                                       " 1 1 1 1 1 1 1 1 1 1 1 1 1\n",
                  3, "extra numbers");
  expect_bad_file("nan", kHead + kTri + "tri -0.5 -0.5 0 1  nan -0.5 0 1  0 0.5 0 1\n", 4, "NaN");
  expect_bad_file("minus_nan", kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 -nan 1  0 0.5 0 1\n", 3, "NaN");
  expect_bad_file("inf", kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 inf 0 1\n", 3, "infinite");
  expect_bad_file("minus_inf", kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0 -inf\n", 3, "infinite");
  expect_bad_file("huge", kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 1e400 0 1\n", 3, "'1e400' is too large");
  expect_bad_file("garbage", kHead + "tri -0.5 -0.5 0 1  1.0x -0.5 0 1  0 0.5 0 1\n", 3, "'1.0x' is not a number");
  expect_bad_file("truncated", kHead + kTri + "tri -0.5 -0.5 0 1  0.5 -0.5 0", 4, "missing numbers");
  expect_bad_file("truncated_colours",
                  kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0 1  1 0 0 1  0 1 0 1  0 0", 3, "colour");
  expect_bad_file("no_viewport", std::string("# no viewport\n") + kTri, 2, "viewport");
  expect_bad_file("no_viewport_no_tris", "# nothing\n# at all\n", 2, "viewport");
  expect_bad_file("empty", "", 1, "viewport");
  expect_bad_file("viewport_late", std::string(kTri) + "viewport 160 120\n", 1, "viewport");
  expect_bad_file("viewport_twice", kHead + "viewport 160 120\n", 3, "duplicate");
  expect_bad_file("viewport_zero", "viewport 0 120\n", 1, "viewport width");
  expect_bad_file("viewport_huge", "viewport 160 5000\n", 1, "viewport height");
  expect_bad_file("viewport_float", "viewport 160.5 120\n", 1, "160.5");
  expect_bad_file("colour_range", kHead + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0 1  1 0 0 1  0 1 0 1  0 0 1.5 1\n",
                  3, "outside [0, 1]");
  expect_bad_file("cull_bad", kHead + "cull front\n", 3, "front");
  expect_bad_file("keyword", kHead + "triangle 1 2 3\n", 3, "unknown keyword 'triangle'");
}

// Refused by the hardware's input range, after parsing: named by triangle
// index. (w <= 0, |z| > w and vertices beyond the guard band are the
// clipper's since rs_clipper, and are rendered: see ClippedTrianglesRender.)
TEST_F(FramesCli, TrianglesOutsideTheInputRange) {
  const std::string head = "viewport 640 480\n";
  const std::string path = write_file(in / "range.tri", head + kTri + "tri -0.5 -0.5 0 1  300000 0 0 1  0 0.5 0 1\n");
  expect_refused("render --triangles " + q(path), {path, "triangle 1", "vertex 1", "range"});
  const std::string path_w = write_file(in / "range_w.tri", head + "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0 1e6\n");
  expect_refused("render --triangles " + q(path_w), {"triangle 0", "vertex 2", "range"});
  const std::string path_neg = write_file(in / "range_neg.tri", head + kTri + kTri + "tri -0.5 -0.5 0 1  0 -262144 0 1  0 0.5 0 1\n");
  expect_refused("render --triangles " + q(path_neg), {"triangle 2", "range"});
}

// What the clipper takes care of renders, bit exact against the model.
TEST_F(FramesCli, ClippedTrianglesRender) {
  const std::string path = write_file(in / "clip.tri", "viewport 160 120\ncull none\n"
                                      "tri -0.5 -0.5 0.5 1  0.5 -0.5 0.5 1  0 0.5 -3 -1\n"   // w < 0
                                      "tri -0.5 -0.5 0 1  100 0 0 1  0 0.5 0 1\n"            // x = 100 w
                                      "tri -0.5 0.5 0 1  0.5 0.5 0 1  0 -0.5 3 1\n"          // z > w
                                      "tri -0.5 0.5 0 0  0.5 0.5 0 1  0 -0.5 0 1\n"          // w = 0
                                      "tri 2 0 0 1  3 0 0 1  2 1 0 1\n");                    // outside: rejected
  const Cmd r = rastersim("render --triangles " + q(path) + " --engine both --quiet --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st.value("bit_exact", false), true);
  EXPECT_EQ(st["triangles_in"], 5);
  EXPECT_GT(st["fragments"].get<uint64_t>(), 0u);
  expect_outputs_show(out, run_model(hardware_input(read_triangle_file(path))).frame);
}

// A file of draws renders bit exact; stats.json names each draw with its
// state, the attributes and units it used and what it drew, the same for
// the RTL and the model, and the draws add up to the whole.
TEST_F(FramesCli, DrawsInStats) {
  const std::string path = write_file(in / "draws.tri", "viewport 64 48\n"
                                      "draw cull=back depth=less\n"
                                      "tri -0.9 -0.9 0.5 1  0.9 -0.9 0.5 1  0 0.9 0.5 1\n"
                                      "tri -0.9 -0.9 0 1  0 0.9 0 1  0.9 -0.9 0 1\n"  // a back face
                                      "draw depth=off zwrite=0 cwrite=rg attrs=color\n"
                                      "tri -0.5 -0.5 0 1  0.5 -0.5 0 1  0 0.5 0 1\n");
  const Cmd r = rastersim("render --triangles " + q(path) + " --engine both --quiet --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st.value("bit_exact", false), true);
  ASSERT_TRUE(st.contains("draws")) << st.dump(2);
  const json& d = st["draws"];
  ASSERT_EQ(d.size(), 2u) << d.dump(2);
  EXPECT_EQ(st["rtl"]["draws"], st["model"]["draws"]);
  EXPECT_EQ(d, st["rtl"]["draws"]);
  EXPECT_EQ(d[0]["draw_id"], 0);
  EXPECT_EQ(d[0]["state"]["cull"], "CullBack");
  EXPECT_EQ(d[0]["state"]["depth_func"], "DepthLess");
  EXPECT_EQ(d[0]["triangles_in"], 2);
  EXPECT_EQ(d[0]["triangles_culled"], 1);
  EXPECT_EQ(d[0]["triangles_drawn"], 1);
  EXPECT_EQ(d[0]["units"], json::array({"depth_test", "depth_write", "color_write"}));
  EXPECT_EQ(d[0]["attributes"].size(), size_t(fmt::NUM_ATTRS));
  EXPECT_EQ(d[1]["draw_id"], 1);
  EXPECT_EQ(d[1]["state"]["depth_test"], false);
  EXPECT_EQ(d[1]["state"]["color_write"], "rg");
  EXPECT_EQ(d[1]["units"], json::array({"color_write"}));
  json colour_rows = json::array();  // attrs=color: the table's colour rows, in its order
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
    if (fmt::ATTR_GROUP[k] == fmt::attr_group_e::AttrColor) colour_rows.push_back(fmt::ATTR_NAME[k]);
  EXPECT_EQ(d[1]["attributes"], colour_rows);
  EXPECT_EQ(d[1]["depth_fail"], 0);
  EXPECT_EQ(d[0]["fragments"].get<uint64_t>() + d[1]["fragments"].get<uint64_t>(), st["fragments"].get<uint64_t>());
  EXPECT_GT(d[1]["fragments"].get<uint64_t>(), 0u);
}

// A textured scene's stats: the draw says it textures and how, texels and
// textured fragments agree between model and RTL, rs_texture's busy clocks
// are counted (and are the draw's: the trilinear sphere is bound by them).
TEST_F(FramesCli, TexturedSceneStats) {
  const Cmd r = rastersim("render --scene textured --size 160x120 --engine both --quiet --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st.value("bit_exact", false), true);
  const json& d = st["draws"].at(0);
  EXPECT_NE(std::find(d["units"].begin(), d["units"].end(), "texture"), d["units"].end()) << d.dump(2);
  EXPECT_EQ(d["state"]["texture"]["combine"], "TexModulate");
  EXPECT_EQ(d["state"]["texture"]["filter"], "TexTrilinear");
  EXPECT_EQ(d["state"]["texture"]["size"], "512x256");
  EXPECT_EQ(d["fragments_textured"], d["fragments"]);
  EXPECT_EQ(st["rtl"]["texels_fetched"], st["model"]["texels_fetched"]);
  const uint64_t frags = st["fragments"].get<uint64_t>();
  EXPECT_GE(st["rtl"]["texels_fetched"].get<uint64_t>(), 4 * frags);
  EXPECT_LE(st["rtl"]["texels_fetched"].get<uint64_t>(), 8 * frags);
  EXPECT_GT(st["texture_load_cycles"].get<uint64_t>(), 512u * 256u);  // every texel of the pyramid, one a clock
  const uint64_t busy = st["units"]["rs_texture"]["busy_cycles"].get<uint64_t>();
  EXPECT_GT(busy, frags);
  EXPECT_LE(busy, st["cycles"].get<uint64_t>());
}

// rastersim bench writes its figures: per scene the cycles against the
// whole-stream bound and the bound per window (a sum of the windows' maxima,
// never below the whole stream's; the cycles exceed it unless the pipeline's
// few buffered triangles and spans carry work across windows), and the
// attributes table with every row against depth alone, like with like: the
// same fragments and cycles. The 256-triangle sphere is one window (its two
// bounds agree); the 64 x 32 sphere has eight. And the fuzzer's rate, on one
// stream of each profile.
TEST_F(FramesCli, BenchFigures) {
  const fs::path j = work / "bench.json";
  const Cmd r =
      rastersim("bench --scenes sphere sphere:64x32 --memory-size 256 --fuzz-streams 1 --json " + q(j.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("win bound"), std::string::npos) << r.out;
  const json b = read_json(j);
  std::map<std::string, json> scenes;
  std::map<std::pair<std::string, std::string>, json> attrs;  // (scene, "all" or "depth only")
  std::map<std::string, json> memory;                         // per engine
  std::map<std::string, json> fuzz;                           // per profile
  for (const json& e : b) {
    if (e.contains("structural_bound_cycles")) scenes[e.at("scene")] = e;
    if (e.contains("attributes_stream")) attrs[{e.at("attributes_scene"), e.at("attributes_stream")}] = e;
    if (e.contains("memory_engine")) memory[e.at("memory_engine")] = e;
    if (e.contains("fuzz_profile")) fuzz[e.at("fuzz_profile")] = e;
  }
  // The fuzzer's figures: one stream of each profile, checked and by the model alone.
  ASSERT_EQ(fuzz.size(), 2u) << b.dump(1);
  for (const auto& [profile, e] : fuzz) {
    SCOPED_TRACE(profile);
    EXPECT_EQ(e.at("streams"), 1);
    EXPECT_GT(e.at("triangles").get<uint64_t>(), 0u);
    EXPECT_GT(e.at("check_triangles_per_second").get<double>(), 0.0);
    EXPECT_GT(e.at("model_triangles_per_second").get<double>(), e.at("check_triangles_per_second").get<double>())
        << "the model alone is faster than the RTL with the model beside it";
  }
  EXPECT_NE(r.out.find("fuzzer (campaign seed 1"), std::string::npos) << r.out;
  // The memory figures: each engine's render of one triangle over 256 x 256,
  // in a process of its own; the checker's run bit exact, its queues a span's
  // beats and the triangle's rows, not its fragments'.
  ASSERT_EQ(memory.size(), 3u) << b.dump(1);
  for (const auto& [engine, e] : memory) {
    SCOPED_TRACE(engine);
    EXPECT_EQ(e.at("fragments"), 256u * 256u);
    EXPECT_GT(e.at("peak_rss_bytes").get<uint64_t>(), 256u * 256u * 4u);
  }
  EXPECT_TRUE(memory.at("both").at("bit_exact").get<bool>());
  EXPECT_LT(memory.at("both").at("checker_peak_queued_beats").get<uint64_t>(), 256u * 256u / 4);
  EXPECT_NE(r.out.find("memory: one triangle over 256 x 256"), std::string::npos) << r.out;
  ASSERT_EQ(scenes.size(), 2u) << b.dump(1);
  for (const auto& [name, e] : scenes) {
    SCOPED_TRACE(name);
    const uint64_t bound = e.at("structural_bound_cycles"), win = e.at("window_bound_cycles"), cycles = e.at("cycles");
    EXPECT_EQ(bound, std::max({e.at("fragments").get<uint64_t>(), e.at("rows").get<uint64_t>(),
                               e.at("triangles").get<uint64_t>()}));
    EXPECT_GE(win, bound);
    EXPECT_LE(win, cycles);
    EXPECT_GT(e.at("model_fragments_per_second").get<double>(), 1e3);
  }
  EXPECT_EQ(scenes.at("sphere").at("window_bound_cycles"), scenes.at("sphere").at("structural_bound_cycles"));
  // Some of the 64 x 32 sphere's windows are bound by other work than the
  // stream as a whole: its windows' bound is above the whole stream's.
  EXPECT_GT(scenes.at("sphere:64x32").at("window_bound_cycles").get<uint64_t>(),
            scenes.at("sphere:64x32").at("structural_bound_cycles").get<uint64_t>());
  ASSERT_EQ(attrs.size(), 4u) << "sphere and fill, all rows and depth alone";
  for (const char* scene : {"sphere", "fill"}) {
    SCOPED_TRACE(scene);
    const json &all = attrs.at({scene, "all"}), &z = attrs.at({scene, "depth only"});
    EXPECT_EQ(all.at("rows"), int(fmt::NUM_ATTRS));
    EXPECT_EQ(z.at("rows"), 1);
    EXPECT_GT(all.at("fragments").get<uint64_t>(), 0u);
    EXPECT_EQ(all.at("fragments"), z.at("fragments"));
    EXPECT_EQ(all.at("cycles"), z.at("cycles")) << "disabled rows cost no cycle";
    EXPECT_GT(z.at("model_fragments_per_second").get<double>(), 1e3);
  }
}

// What the host left out, in stats.json: an object behind the eye (never
// sent, its texture not loaded) and a texture no object names; the texture
// load then writes only the one texture used.
TEST_F(FramesCli, LeftOutInStats) {
  const fs::path scene = in / "left_out.json";
  std::ofstream(scene) << R"({
    "camera": { "eye": [0, 0, 5], "fov": 50 },
    "leave_out_unseen": true,
    "textures": [ { "checker": { "log2_w": 4, "log2_h": 4 } }, { "checker": { "log2_w": 5, "log2_h": 3 } },
                  { "checker": { "log2_w": 2, "log2_h": 2 } } ],
    "objects": [
      { "geometry": { "sphere": {} }, "tessellation": [10, 5], "texture": { "index": 1 } },
      { "geometry": { "sphere": {} }, "tessellation": [6, 3], "texture": { "index": 0 },
        "transform": { "position": [0, 0, 12] } }
    ]
  })";
  const Cmd r = rastersim("render --scene " + q(scene.string()) + " --size 160x120 --engine both --quiet --out " +
                          q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st.value("bit_exact", false), true);
  const json& lo = st.at("left_out");
  EXPECT_EQ(lo.at("objects"), 1);
  EXPECT_EQ(lo.at("triangles"), 6 * 3 * 2);
  EXPECT_EQ(lo.at("textures"), 2);
  // Texture 0 (the hidden object's) is made and left out: its full pyramid,
  // 16x16 .. 1x1. Texture 2, which no object names, is never made: no texels.
  const uint64_t t0 = 256 + 64 + 16 + 4 + 1, t1 = 32 * 8 + 16 * 4 + 8 * 2 + 4 + 2 + 1;
  EXPECT_EQ(lo.at("texels"), t0);
  EXPECT_EQ(lo.at("texture_load_cycles_saved"), t0 + 2);
  EXPECT_EQ(st.at("texture_load_cycles"), t1 + 1) << "one descriptor and the texels of the texture used";
  EXPECT_EQ(st.at("triangles_in"), 10 * 5 * 2);
}

// The transparency scene's stats: the pane draws blend (their factors, the
// unit, every passed fragment blended), the opaque ones read no destination,
// RTL and model count the same, and the interlock's clocks are reported.
TEST_F(FramesCli, TransparencySceneStats) {
  const Cmd r = rastersim("render --scene transparency --size 160x120 --engine both --quiet --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st.value("bit_exact", false), true);
  size_t blending = 0, opaque = 0;
  for (const json& d : st["draws"]) {
    const bool blends = !d["state"]["blend"].is_null();
    const bool listed = std::find(d["units"].begin(), d["units"].end(), "blend") != d["units"].end();
    EXPECT_EQ(blends, listed) << d.dump(2);
    if (blends) {
      ++blending;
      EXPECT_EQ(d["state"]["blend"]["src_rgb"], "BlendSrcAlpha");
      EXPECT_EQ(d["state"]["blend"]["dst_rgb"], "BlendOneMinusSrcAlpha");
      EXPECT_EQ(d["state"]["depth_write"], false);
      EXPECT_EQ(d["fragments_blended"], d["depth_pass"]);
      EXPECT_EQ(d["skipped"]["destination_reads"], 0);
    } else {
      ++opaque;
      EXPECT_EQ(d["fragments_blended"], 0);
      EXPECT_EQ(d["skipped"]["destination_reads"], d["depth_pass"]);
    }
  }
  EXPECT_EQ(blending, 1u) << "the six panes share one state, so one draw";
  EXPECT_EQ(opaque, 1u) << "the backdrop and the spheres likewise";
  EXPECT_GT(st["rtl"]["fragments_blended"].get<uint64_t>(), 0u);
  EXPECT_EQ(st["rtl"]["fragments_blended"], st["model"]["fragments_blended"]);
  EXPECT_TRUE(st.contains("blend_interlock_cycles")) << st.dump(2);
  EXPECT_GT(st["units"]["rs_rop"]["busy_cycles"].get<uint64_t>(), st["rtl"]["fragments_blended"].get<uint64_t>() - 1);
}

// The phong-vs-gouraud scene's stats: the Gouraud draw skips the shading of
// every fragment, the Phong draw shades each (its mode, material and the
// shading unit listed), and RTL and model count the same.
TEST_F(FramesCli, PhongVsGouraudSceneStats) {
  const Cmd r = rastersim("render --scene phong-vs-gouraud --size 160x120 --engine both --quiet --out " +
                          q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st.value("bit_exact", false), true);
  ASSERT_EQ(st["draws"].size(), 2u) << st["draws"].dump(2);
  const json &g = st["draws"][0], &p = st["draws"][1];
  EXPECT_EQ(g["state"]["shading"]["mode"], "ShadeGouraud");
  EXPECT_EQ(g["fragments_shaded"], 0);
  EXPECT_EQ(g["skipped"]["shading"], g["fragments"]);
  EXPECT_EQ(std::find(g["units"].begin(), g["units"].end(), "shading"), g["units"].end());
  EXPECT_EQ(p["state"]["shading"]["mode"], "ShadePhong");
  EXPECT_EQ(p["state"]["shading"]["shine"], 60);
  EXPECT_EQ(p["fragments_shaded"], p["fragments"]);
  EXPECT_EQ(p["skipped"]["shading"], 0);
  EXPECT_NE(std::find(p["units"].begin(), p["units"].end(), "shading"), p["units"].end());
  for (const char* row : {"NX", "LY", "VZ"})
    EXPECT_NE(std::find(p["attributes"].begin(), p["attributes"].end(), row), p["attributes"].end()) << row;
  EXPECT_EQ(std::find(g["attributes"].begin(), g["attributes"].end(), "NX"), g["attributes"].end());
  EXPECT_EQ(st["rtl"]["fragments_shaded"], st["model"]["fragments_shaded"]);
  EXPECT_GE(st["units"]["rs_shading"]["busy_cycles"].get<uint64_t>(), p["fragments"].get<uint64_t>());
}

// rastersim animate on the snakes: every frame bit exact, numbered PNGs, a
// GIF of as many frames; the frames move (t and t + period/2 differ) and the
// scene repeats with its period (t = 0 and t = 12 s give the same picture).
TEST_F(FramesCli, AnimateSnakesWritesFramesAndAGifAndRepeatsWithItsPeriod) {
  const Cmd r = rastersim("animate --scene snakes --frames 3 --dt 6 --size 160x120 --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("bit exact: yes"), std::string::npos) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st["bit_exact"], true);
  ASSERT_EQ(st["frame_stats"].size(), 3u);
  for (const json& f : st["frame_stats"]) {
    EXPECT_EQ(f["bit_exact"], true);
    EXPECT_GT(f["cycles"].get<uint64_t>(), 0u);
    EXPECT_GE(f["cycles"].get<uint64_t>(), f["structural_bound_cycles"].get<uint64_t>());
  }
  const Image f0 = read_image(out / "frame_0000.png"), f1 = read_image(out / "frame_0001.png"),
              f2 = read_image(out / "frame_0002.png");
  ASSERT_EQ(f0.u8.size(), size_t(160 * 120 * 4));
  EXPECT_NE(f0.u8, f1.u8) << "half a period later the snakes are elsewhere";
  EXPECT_EQ(f0.u8, f2.u8) << "a whole period later the same picture";
  auto gif = OIIO::ImageInput::open((out / "animation.gif").string());
  ASSERT_TRUE(gif) << OIIO::geterror();
  int subimages = 0;
  while (gif->seek_subimage(subimages, 0)) ++subimages;
  EXPECT_EQ(subimages, 3);
  ASSERT_TRUE(gif->seek_subimage(0, 0));
  EXPECT_EQ(gif->spec().width, 160);
  gif->close();
  // A scene that does not move is refused, and nothing is written.
  const fs::path other = out.parent_path() / "still";
  const Cmd still = rastersim("animate --scene sphere --frames 2 --out " + q(other.string()));
  EXPECT_EQ(still.code, 2) << still.out;
  EXPECT_NE(still.out.find("not animated"), std::string::npos) << still.out;
  EXPECT_FALSE(fs::exists(other));
}

TEST_F(FramesCli, HelpAndScenes) {
  const Cmd h = rastersim("--help");
  EXPECT_EQ(h.code, 0) << h.out;
  EXPECT_NE(h.out.find("render"), std::string::npos) << h.out;
  const Cmd rh = rastersim("render --help");
  EXPECT_EQ(rh.code, 0) << rh.out;
  EXPECT_NE(rh.out.find("--wave-span"), std::string::npos) << rh.out;
  const Cmd s = rastersim("scenes");
  EXPECT_EQ(s.code, 0) << s.out;
  for (const auto& n : scene_names()) EXPECT_NE(s.out.find(n + " "), std::string::npos) << n << " not in\n" << s.out;
  EXPECT_EQ(s.out.rfind("sphere", 0), 0u) << s.out;
  const Cmd none = rastersim("");
  EXPECT_NE(none.code, 0);
}

// ---- Good runs

// A built-in scene by name (its file embedded in the program) and by its file
// in scenes/ give the same stream, from any working directory; `scenes
// --print NAME` writes the file as it is in the source tree.
TEST_F(FramesCli, SceneByNameAndByFileGiveTheSameStream) {
  // Run in a folder of its own, where no scenes/ is.
  auto elsewhere = [&](const std::string& args) {
    return finish(::popen(("cd " + q(in.string()) + " && " + q(RASTERSIM_EXE) + " " + args + " 2>&1").c_str(), "r"));
  };
  for (const std::string n : {"sphere", "textured", "mipmap-plane", "transparency", "snakes"}) {
    SCOPED_TRACE(n);
    const std::string file = std::string(RS_SCENES_DIR) + "/" + n + ".json";
    const fs::path by_name = work / (n + "-name.tri"), by_file = work / (n + "-file.tri");
    const Cmd a = elsewhere("render --scene " + n + " --engine model --size 160x120 --quiet --out " +
                            q((tmp.path() / (n + "-name")).string()) + " --dump-triangles " + q(by_name.string()));
    ASSERT_EQ(a.code, 0) << a.out;
    const Cmd b = elsewhere("render --scene " + q(file) + " --engine model --size 160x120 --quiet --out " +
                            q((tmp.path() / (n + "-file")).string()) + " --dump-triangles " + q(by_file.string()));
    ASSERT_EQ(b.code, 0) << b.out;
    const std::string ta = read_file(by_name), tb = read_file(by_file);
    EXPECT_GT(ta.size(), 1000u);
    EXPECT_TRUE(ta == tb) << "the dumps differ";
    // The printed file is the file.
    const Cmd p = elsewhere("scenes --print " + n);
    ASSERT_EQ(p.code, 0) << p.out;
    EXPECT_TRUE(p.out == read_file(file)) << p.out.substr(0, 200);
  }
  // What a printed file says, copied and edited, renders.
  const Cmd p = elsewhere("scenes --print sphere > my.json && sed -i 's/\"tessellation\": \\[16, 8\\]/\"tessellation\": [6, 3]/' my.json && " +
                          q(RASTERSIM_EXE) + " render --scene my.json --engine model --size 64x48 --quiet --out " +
                          q((tmp.path() / "mine").string()));
  ASSERT_EQ(p.code, 0) << p.out;
  EXPECT_EQ(read_json(tmp.path() / "mine" / "stats.json")["triangles_in"], 2 * 6 * 3);
  // The generated streams and unknown names have no file.
  const Cmd fill = elsewhere("scenes --print fill");
  EXPECT_EQ(fill.code, 2);
  EXPECT_NE(fill.out.find("--print fill: scene 'fill' is a clip-space stream generated in code"), std::string::npos) << fill.out;
  EXPECT_NE(fill.out.find("snakes"), std::string::npos) << fill.out;
  const Cmd bogus = elsewhere("scenes --print bogus");
  EXPECT_EQ(bogus.code, 2);
  EXPECT_NE(bogus.out.find("no built-in scene file 'bogus'"), std::string::npos) << bogus.out;
}

TEST_F(FramesCli, RenderBothWritesEveryOutput) {
  const Cmd r = rastersim("render --scene sphere --engine both --size 160x120 --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("bit exact: yes"), std::string::npos) << r.out;
  // Exactly the outputs (no diff.png: the frames agree), and no staging leftovers.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::vector<std::string> want = kOutputs;
  std::sort(want.begin(), want.end());
  EXPECT_EQ(names, want);
  EXPECT_EQ(std::distance(fs::directory_iterator(work), fs::directory_iterator()), 1);

  const json st = read_json(out / "stats.json");
  for (const char* k : {"cycles", "clear_cycles", "fragments", "triangles_in", "triangles_drawn", "bit_exact",
                        "wall_seconds", "sim_cycles_per_second"})
    EXPECT_TRUE(st.contains(k)) << k << " missing from\n" << st.dump(2);
  EXPECT_EQ(st.value("bit_exact", false), true);

  // The values are those of the model run here.
  const Input in = scene_input("sphere", 160, 120);
  const Result model = run_model(in);
  EXPECT_EQ(st["fragments"].get<uint64_t>(), model.counts.fragments);
  EXPECT_EQ(st["triangles_in"].get<uint64_t>(), in.triangles());
  EXPECT_EQ(st["triangles_drawn"].get<uint64_t>(), model.counts.triangles_drawn);
  EXPECT_EQ(st["clear_cycles"].get<uint64_t>(), fast_clear_cycles(160, 120));
  EXPECT_GT(st["cycles"].get<uint64_t>(), 0u);
  EXPECT_GT(st["wall_seconds"].get<double>(), 0.0);
  EXPECT_GT(st["sim_cycles_per_second"].get<double>(), 0.0);
  EXPECT_EQ(st["rtl"]["depth_fail"], st["model"]["depth_fail"]);
  EXPECT_EQ(st["rtl"]["spans"], st["model"]["spans"]);
  expect_outputs_show(out, model.frame);
  // Ids are k + 1 of visible triangles: some pixels show triangles, each a drawn one.
  size_t shown = 0;
  for (uint32_t id : model.frame.ids) {
    EXPECT_LE(id, in.triangles());
    shown += id != 0;
  }
  EXPECT_GT(shown, 0u);
}

TEST_F(FramesCli, EnginesAgree) {
  const Input in = scene_input("fan", 97, 61);
  const Frame want = run_model(in).frame;
  for (const char* engine : {"rtl", "model"}) {
    SCOPED_TRACE(engine);
    const fs::path o = work / engine;
    const Cmd r = rastersim(std::string("render --scene fan --size 97x61 --quiet --engine ") + engine + " --out " +
                            q(o.string()));
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out, "") << "--quiet prints nothing";
    expect_outputs_show(o, want);
  }
}

TEST_F(FramesCli, StalledRenderIsBitExact) {
  const Cmd r = rastersim("render --scene fill --size 64x48 --stall-in 0.3 --stall-out 0.3 --quiet --out " +
                          q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st.value("bit_exact", false), true);
  expect_outputs_show(out, run_model(scene_input("fill", 64, 48)).frame);
}

TEST_F(FramesCli, DumpedTrianglesRenderTheSameFrame) {
  const fs::path dump = in / "sphere.tri", dump2 = in / "again.tri";
  const fs::path o1 = work / "scene", o2 = work / "file";
  const Cmd r1 = rastersim("render --scene sphere --size 160x120 --quiet --out " + q(o1.string()) +
                           " --dump-triangles " + q(dump.string()));
  ASSERT_EQ(r1.code, 0) << r1.out;
  ASSERT_TRUE(fs::exists(dump));
  EXPECT_FALSE(fs::exists(dump.string() + ".tmp"));
  const Cmd r2 = rastersim("render --triangles " + q(dump.string()) + " --quiet --out " + q(o2.string()) +
                           " --dump-triangles " + q(dump2.string()));
  ASSERT_EQ(r2.code, 0) << r2.out;
  // The dump of the dump is the dump (the file holds the stream exactly).
  EXPECT_EQ(snapshot(in)["sphere.tri"], snapshot(in)["again.tri"]);
  // The same frame, the same counts and cycles.
  const json s1 = read_json(o1 / "stats.json"), s2 = read_json(o2 / "stats.json");
  json m1 = s1["model"], m2 = s2["model"];
  for (json* m : {&m1, &m2}) m->erase("wall_seconds"), m->erase("fragments_per_second");
  EXPECT_EQ(m1, m2);
  for (const char* k : {"cycles", "clear_cycles", "fragments", "triangles_in", "triangles_drawn", "spans",
                        "bit_exact", "width", "height", "rtl", "beats_checked", "diff"})
    EXPECT_EQ(s1[k], s2[k]) << k;
  for (const char* f : {"color.png", "depth.tif", "ids.tif", "overdraw.tif", "overdraw.png"}) {
    SCOPED_TRACE(f);
    const Image a = read_image(o1 / f), b = read_image(o2 / f);
    EXPECT_EQ(a.w, 160);
    EXPECT_EQ(a.w, b.w);
    EXPECT_EQ(a.h, b.h);
    EXPECT_EQ(a.channels, b.channels);
    EXPECT_EQ(a.u8, b.u8);
    EXPECT_EQ(a.u32, b.u32);
    EXPECT_EQ(a.f32, b.f32);
  }
  // The stream read back is the scene's, bit for bit: positions, colours and
  // the other vertex values (the uv, normal and generic groups).
  const ClipStream s = read_triangle_file(dump.string());
  const ClipStream scene = build_scene("sphere", 160, 120);
  ASSERT_EQ(s.tris.size(), scene.tris.size());
  EXPECT_EQ(s.draw_list(), scene.draw_list());
  for (size_t t = 0; t < s.tris.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(std::memcmp(&s.tris[t].v[i].pos, &scene.tris[t].v[i].pos, sizeof(glm::dvec4)), 0) << t;
      ASSERT_EQ(std::memcmp(&s.tris[t].v[i].rgba, &scene.tris[t].v[i].rgba, sizeof(glm::vec4)), 0) << t;
      ASSERT_EQ(std::memcmp(&s.tris[t].v[i], &scene.tris[t].v[i], sizeof(ClipVertex)), 0) << t;
    }
}

// A stuck core (the colour write frozen by fault injection) ends with the
// watchdog's exit code 4, a message, and the evidence: stats.json and a
// waveform of the last cycles.
TEST_F(FramesCli, WatchdogEndsAStuckRun) {
  const Cmd r = rastersim("render --scene sphere --size 160x120 --freeze-after 300 --out " + q(out.string()));
  EXPECT_EQ(r.code, 4) << r.out;
  EXPECT_NE(r.out.find("watchdog"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(out / "stats.json")) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_TRUE(st.contains("watchdog")) << st.dump(2);
  ASSERT_TRUE(fs::exists(out / "watchdog.fst"));
  EXPECT_GT(fs::file_size(out / "watchdog.fst"), 0u);
  EXPECT_FALSE(fs::exists(out / "color.png")) << "no frame from a stuck run";
}

// RTL and model parting (a flop of the span interpolator upset by fault
// injection): exit code 3, the first differing beat named with its stream,
// triangle and cycle, the run carried on to the end, and the frames
// compared: a difference heat map, the first differing pixel with its
// triangle, and a colour image that differs from the model's exactly where
// the upset span went on (red only, on that row, in that triangle).
TEST_F(FramesCli, MismatchShowsTheDifference) {
  const Input in = scene_input("sphere", 160, 120);
  const Frame model = run_model(in).frame;
  const uint32_t id = model.ids[model.index(80, 60)];
  ASSERT_NE(id, 0u);
  const uint64_t tri = id - 1;
  const Cmd r = rastersim("render --scene sphere --size 160x120 --out " + q(out.string()) + " --fault-span " +
                          std::to_string(tri) + ":60");
  ASSERT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("RTL and model differ at rs_interp -> rs_texture"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(triangle " + std::to_string(tri) + ") differs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mismatch.fst"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames differ in"), std::string::npos) << r.out;
  for (const auto& f : kOutputs) EXPECT_TRUE(fs::exists(out / f)) << f;
  ASSERT_TRUE(fs::exists(out / "diff.png"));
  ASSERT_TRUE(fs::exists(out / "mismatch.fst"));
  EXPECT_GT(fs::file_size(out / "mismatch.fst"), 0u);

  const json st = read_json(out / "stats.json");
  EXPECT_FALSE(st["bit_exact"].get<bool>());
  EXPECT_EQ(st["mismatch"]["stage"], "rs_interp -> rs_texture");
  EXPECT_EQ(st["mismatch"]["triangle"].get<uint64_t>(), tri);
  const uint64_t differing = st["diff"]["differing_pixels"].get<uint64_t>();
  EXPECT_EQ(st["diff"]["first"]["y"].get<int>(), 60);
  EXPECT_EQ(st["diff"]["first"]["id_a"].get<uint32_t>(), id);
  // The upset shows from the very next fragment of the span.
  ASSERT_TRUE(st["fault"]["applied"].get<bool>()) << st.dump(2);
  EXPECT_EQ(st["diff"]["first"]["x"].get<uint64_t>(), st["fault"]["x"].get<uint64_t>());
  EXPECT_NE(r.out.find("first at (" + std::to_string(st["diff"]["first"]["x"].get<int>()) + ", 60): model triangle " +
                       std::to_string(tri)),
            std::string::npos)
      << r.out;

  // The RTL's colour image against the model's frame.
  const Image col = read_image(out / "color.png");
  ASSERT_EQ(col.u8.size(), model.color.size() * 4);
  size_t bad = 0;
  for (int y = 0; y < model.height; ++y)
    for (int x = 0; x < model.width; ++x) {
      const size_t i = size_t(model.index(x, y));
      for (int c = 0; c < 4; ++c) {
        if (col.u8[4 * i + c] == ((model.color[i] >> (8 * c)) & 0xFF)) continue;
        ++bad;
        EXPECT_EQ(c, 0) << "only red was upset, at " << x << "," << y;
        EXPECT_EQ(y, 60) << "only the upset span";
        EXPECT_EQ(model.ids[i], id) << "only the upset triangle";
      }
    }
  EXPECT_GT(bad, 0u);
  EXPECT_EQ(bad, differing);
  // The heat map shows something where the frames differ.
  const Image heat = read_image(out / "diff.png");
  ASSERT_EQ(heat.w, model.width);
  const int x0 = st["diff"]["first"]["x"].get<int>();
  bool lit = false;
  for (int c = 0; c < std::min(heat.channels, 3); ++c)
    lit |= heat.u8[(size_t(60) * heat.w + x0) * heat.channels + c] != 0;
  EXPECT_TRUE(lit) << "diff.png is dark at the first differing pixel";
}

// A fault that finds no span to upset says so, and the run is otherwise clean.
TEST_F(FramesCli, FaultThatFindsNothingSaysSo) {
  const Cmd r = rastersim("render --scene sphere --size 160x120 --out " + q(out.string()) + " --fault-span 99999:0");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: --fault-span 99999:0"), std::string::npos) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_FALSE(st["fault"]["applied"].get<bool>());
  EXPECT_TRUE(st["bit_exact"].get<bool>());
}

TEST_F(FramesCli, WaveSpanAndCycles) {
  const Input in = scene_input("sphere", 160, 120);
  const Frame model = run_model(in).frame;
  const uint32_t id = model.ids[model.index(80, 60)];
  ASSERT_NE(id, 0u);
  const std::string span = std::to_string(id - 1) + ":60";
  {
    SCOPED_TRACE("span " + span);
    const fs::path w = tmp.path() / "span.fst";
    const Cmd r = rastersim("render --scene sphere --size 160x120 --engine rtl --out " + q((work / "a").string()) +
                            " --wave " + q(w.string()) + " --wave-span " + span);
    ASSERT_EQ(r.code, 0) << r.out;
    ASSERT_TRUE(fs::exists(w));
    EXPECT_GT(fs::file_size(w), 0u);
    EXPECT_NE(r.out.find("waveform: " + w.string()), std::string::npos) << r.out;
    // Its GTKWave save file beside it, opening that trace.
    const fs::path g = tmp.path() / "span.gtkw";
    ASSERT_TRUE(fs::exists(g));
    const std::string save = read_file(g);
    EXPECT_NE(save.find("[dumpfile] \"" + w.string() + "\""), std::string::npos);
    EXPECT_NE(r.out.find("gtkwave " + g.string()), std::string::npos) << r.out;
    // The span's registers, the fragment it sends and its texture planes are in the view.
    for (const char* sig : {"u_interp.val_q[0]", "u_interp.frag.x", "u_interp.frag.attr[0]", "u_interp.tex.u"})
      EXPECT_NE(save.find(sig), std::string::npos) << sig << " not in the save file:\n" << save;
  }
  {
    SCOPED_TRACE("auto");
    const fs::path w = tmp.path() / "auto.fst";
    const Cmd r = rastersim("render --scene sphere --size 160x120 --quiet --out " + q((work / "b").string()) +
                            " --wave " + q(w.string()) + " --wave-span auto");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_GT(fs::file_size(w), 0u);
    const json st = read_json(work / "b" / "stats.json");
    EXPECT_EQ(st["wave_span"]["triangle"], id - 1);
    EXPECT_EQ(st["wave_span"]["y"], 60);
  }
  {
    SCOPED_TRACE("cycles");
    const fs::path w = tmp.path() / "cycles.fst";
    // 100 cycles into the draw, after the clear.
    const uint64_t first = fast_clear_cycles(160, 120) + 100;
    const Cmd r = rastersim("render --scene sphere --size 160x120 --engine rtl --quiet --out " +
                            q((work / "c").string()) + " --wave " + q(w.string()) + " --wave-cycles " +
                            std::to_string(first) + ":" + std::to_string(first + 100));
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_GT(fs::file_size(w), 0u);
  }
  {
    SCOPED_TRACE("span never hit");
    const fs::path w = tmp.path() / "never.fst";
    write_file(w, "an older run's waveform");  // not this run's: it goes
    write_file(tmp.path() / "never.gtkw", "an older run's save file");  // and so does its save file
    const Cmd r = rastersim("render --scene sphere --size 160x120 --engine rtl --out " + q((work / "d").string()) +
                            " --wave " + q(w.string()) + " --wave-span 99999:0");
    EXPECT_EQ(r.code, 0) << r.out;  // the frame is fine; the window just never came
    EXPECT_FALSE(fs::exists(w));
    EXPECT_FALSE(fs::exists(tmp.path() / "never.gtkw"));
    EXPECT_NE(r.out.find("--wave-span"), std::string::npos) << "no word about the missing waveform:\n" << r.out;
    EXPECT_EQ(r.out.find("waveform: "), std::string::npos) << r.out;
  }
}

// ---- The output promise: a finished run's folder holds exactly its files

// Exactly `want` in the folder, and stats.json lists exactly what is there.
void expect_folder(const fs::path& dir, std::set<std::string> want) {
  EXPECT_EQ(names_in(dir), want);
  const json st = read_json(dir / "stats.json");
  std::set<std::string> listed;
  for (const auto& f : st.at("files")) listed.insert(f.get<std::string>());
  EXPECT_EQ(listed, want) << "stats.json's files";
}

// A run into the folder of an earlier one replaces it as a whole: after a
// failed comparison (diff.png, mismatch.fst), a clean run leaves none of
// the earlier evidence; after a clean run, a watchdog run leaves only its
// stats.json and waveform, not the earlier frames.
TEST_F(FramesCli, AFinishedRunsFolderHoldsExactlyItsFiles) {
  const std::string tri = write_file(in / "ok.tri", "viewport 64 48\ntri -0.5 -0.5 0 1 0.5 -0.5 0 1 0 0.5 0 1\n");
  const std::set<std::string> frames(kOutputs.begin(), kOutputs.end());
  const std::string base = "render --triangles " + q(tri) + " --quiet --out " + q(out.string());

  Cmd r = rastersim(base + " --engine both --fault-span 0:20");
  ASSERT_EQ(r.code, 3) << r.out;
  std::set<std::string> want = frames;
  want.insert({"diff.png", "mismatch.fst"});
  expect_folder(out, want);

  r = rastersim(base);
  ASSERT_EQ(r.code, 0) << r.out;
  expect_folder(out, frames);
  EXPECT_TRUE(read_json(out / "stats.json").at("bit_exact").get<bool>());

  r = rastersim(base + " --freeze-after 10");
  ASSERT_EQ(r.code, 4) << r.out;
  expect_folder(out, {"stats.json", "watchdog.fst"});

  r = rastersim(base + " --engine model");
  ASSERT_EQ(r.code, 0) << r.out;
  expect_folder(out, frames);
  EXPECT_EQ(names_in(work), std::set<std::string>{"out"}) << "no staging left beside it";
}

// A --wave or --dump-triangles file named directly in the --out folder is
// one of the run's files: listed in stats.json, and so the next run may
// replace the folder. One in a folder below it, or one with a name that
// rastersim writes itself, is refused.
TEST_F(FramesCli, OutputFilesInsideTheFolderBelongToTheRun) {
  const std::string base = "render --scene fan --size 32x32 --quiet --out " + q(out.string());
  Cmd r = rastersim(base + " --wave " + q((out / "span.fst").string()) + " --wave-cycles 0:40 --dump-triangles " +
                    q((out / "fan.tri").string()));
  ASSERT_EQ(r.code, 0) << r.out;
  std::set<std::string> want(kOutputs.begin(), kOutputs.end());
  want.insert({"span.fst", "span.gtkw", "fan.tri"});  // the trace's save file comes with it
  expect_folder(out, want);
  EXPECT_GT(fs::file_size(out / "span.fst"), 0u);
  EXPECT_EQ(read_triangle_file((out / "fan.tri").string()).tris.size(), build_scene("fan", 32, 32).tris.size());
  r = rastersim(base);
  ASSERT_EQ(r.code, 0) << r.out;
  expect_folder(out, std::set<std::string>(kOutputs.begin(), kOutputs.end()));
  const auto before = snapshot(work);
  r = rastersim(base + " --wave " + q((out / "sub/w.fst").string()) + " --wave-cycles 0:9");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("--wave " + (out / "sub/w.fst").string() + ": the --out folder is flat"), std::string::npos)
      << r.out;
  r = rastersim(base + " --dump-triangles " + q((out / "stats.json").string()));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("rastersim writes stats.json itself"), std::string::npos) << r.out;
  EXPECT_EQ(snapshot(work), before);
}

// A folder holding anything rastersim did not write is refused, naming the
// file, and left as it was; --overwrite replaces it, with all it held.
TEST_F(FramesCli, AFolderWithOtherFilesIsRefusedUnlessOverwrite) {
  fs::create_directories(out / "sub");
  write_file(out / "notes.txt", "mine");
  write_file(out / "color.png", "an older run's");
  const auto before = snapshot(work);
  const std::string base = "render --scene fan --size 16x16 --quiet --out " + q(out.string());
  Cmd r = rastersim(base);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("--out " + out.string()), std::string::npos) << r.out;
  EXPECT_TRUE(r.out.find("'notes.txt'") != std::string::npos || r.out.find("'sub'") != std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--overwrite"), std::string::npos) << r.out;
  EXPECT_EQ(snapshot(work), before);
  r = rastersim(base + " --overwrite");
  ASSERT_EQ(r.code, 0) << r.out;
  expect_folder(out, std::set<std::string>(kOutputs.begin(), kOutputs.end()));
  // The folder a run starts in (or one holding it) is never replaced.
  const Cmd here = finish(::popen(("cd " + q(out.string()) + " && " + q(RASTERSIM_EXE) +
                                   " render --scene fan --size 8x8 --overwrite --out .. 2>&1")
                                      .c_str(),
                                  "r"));
  EXPECT_EQ(here.code, 1) << here.out;
  EXPECT_NE(here.out.find("holds the current directory"), std::string::npos) << here.out;
}

// SIGTERM or SIGINT stops a run with nothing left behind: no staging, no
// folder, no --dump-triangles file, and the run ends by that signal (a
// shell sees 143 or 130). The run is long (a 4096 x 4096 fill); the signal
// comes half a second after its staging folder appears, however long the
// program took to start on a loaded machine, so it finds the run at work.
TEST_F(FramesCli, AStopSignalCleansUp) {
  for (const char* sig : {"TERM", "INT"}) {
    SCOPED_TRACE(sig);
    // A watcher in the background signals the shell's own pid, which exec
    // hands to rastersim (a background job of a script would ignore SIGINT).
    const std::string script =
        "{ i=0; until ls -a " + q(work.string()) +
        " | grep -q '^\\.killed\\.staging-'; do i=$((i+1)); [ $i -gt 600 ] && break; sleep 0.05; done; "
        "sleep 0.5; kill -" + std::string(sig) + " $$; } & exec " + q(RASTERSIM_EXE) +
        " render --scene fill --size 4096x4096 --engine both --out " + q((work / "killed").string()) +
        " --dump-triangles " + q((work / "fill.tri").string()) + " 2>&1";
    const Cmd r = finish(::popen(("sh -c " + q(script) + " 2>&1").c_str(), "r"));
    EXPECT_EQ(r.code, std::string(sig) == "TERM" ? 128 + 15 : 128 + 2) << r.out;
    EXPECT_NE(r.out.find("stopped by SIG" + std::string(sig) + "; no output written"), std::string::npos) << r.out;
    for (const auto& e : fs::directory_iterator(work)) ADD_FAILURE() << "a stopped run left " << e.path();
  }
}

// Input a user may reasonably write renders; what cannot be used is
// refused with the flag or the bytes named, escaped.
TEST_F(FramesCli, InputEdges) {
  const std::string lenient = write_file(in / "lenient.tri",
                                         "\xEF\xBB\xBFviewport +64 48  # a byte-order mark, a plus, a comment\n"
                                         "tri -0.5 -0.5 1e-50 1 0.5 -0.5 0 1 0 0.5 0 1 # trailing comment\n"
                                         "tri 262143.995 0 0 1 0 0 0 1 0 -262143.995 0 1\n");
  const Cmd r = rastersim("render --triangles " + q(lenient) + " --quiet --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const json st = read_json(out / "stats.json");
  EXPECT_EQ(st["width"], 64);
  EXPECT_EQ(st["triangles_in"], 2);
  EXPECT_GT(st["fragments"].get<uint64_t>(), 0u);
  EXPECT_TRUE(st["bit_exact"].get<bool>());

  const Cmd both = rastersim("render --scene fan --triangles " + q(lenient) + " --out " + q((work / "o2").string()));
  EXPECT_EQ(both.code, 2) << both.out;
  EXPECT_NE(both.out.find("--scene excludes --triangles"), std::string::npos) << both.out;
  const Cmd empty = rastersim("render --scene fan --out ''");
  EXPECT_EQ(empty.code, 2) << empty.out;
  EXPECT_NE(empty.out.find("--out: empty path"), std::string::npos) << empty.out;
  EXPECT_EQ(names_in(work), std::set<std::string>{"out"});
  fs::remove_all(out);
  const std::string junk = write_file(in / "junk.tri", std::string("viewport 8 8\ntri 0 0 0 1 1 0 0 1 0 1 0 1\0\x01\xfe\n", 44));
  expect_refused("render --triangles " + q(junk), {junk + ":2:", "'1\\x00\\x01\\xfe' is not a number"});
}

// A vertex at the clip-space origin (or one that rounds to it) no longer
// drops its triangle in the viewport: the clipper's W plane takes it. Such a
// triangle's plane passes through the eye, so it is seen edge-on and culled
// as zero-area; a triangle with a vertex below w = 2^-12 and real area is
// clipped and drawn. Through the whole core, RTL against model.
TEST_F(FramesCli, VerticesAtAndNearTheOriginAreClippedNotDropped) {
  const std::string edge_on = write_file(in / "origin.tri",
                                         "viewport 64 48\n"
                                         "tri -0.5 -0.5 0 1 0 0 0 0 0.5 -0.5 0 1\n"
                                         "tri -0.5 -0.5 0 1 4e-7 4e-7 4e-7 4e-7 0.5 -0.5 0 1\n");
  Cmd r = rastersim("render --triangles " + q(edge_on) + " --quiet --out " + q((work / "a").string()));
  ASSERT_EQ(r.code, 0) << r.out;
  json st = read_json(work / "a" / "stats.json");
  EXPECT_TRUE(st["bit_exact"].get<bool>());
  for (const char* e : {"rtl", "model"}) {
    EXPECT_EQ(st[e]["triangles_dropped_range"], 0) << e;
    EXPECT_EQ(st[e]["triangles_clipped"], 2) << e;
    EXPECT_GE(st[e]["triangles_culled_zero_area"].get<int>(), 2) << e;
  }
  EXPECT_EQ(st["fragments"], 0);
  // (1, 1, 1, 1) 2^-14: the top right corner of the far plane, at a w below
  // the W plane. The triangle is clipped at w = 2^-12 and drawn.
  const std::string near_eye = write_file(in / "near_eye.tri",
                                          "viewport 64 48\n"
                                          "tri -0.5 -0.5 0 1 0.5 -0.5 0 1 6.103515625e-05 6.103515625e-05 "
                                          "6.103515625e-05 6.103515625e-05\n");
  r = rastersim("render --triangles " + q(near_eye) + " --quiet --out " + q((work / "b").string()));
  ASSERT_EQ(r.code, 0) << r.out;
  st = read_json(work / "b" / "stats.json");
  EXPECT_TRUE(st["bit_exact"].get<bool>());
  EXPECT_EQ(st["rtl"]["triangles_dropped_range"], 0);
  EXPECT_EQ(st["rtl"]["triangles_clipped"], 1);
  EXPECT_GT(st["fragments"].get<uint64_t>(), 100u) << "its visible part is drawn";
  // Its pixels are the triangle's: every covered pixel has id 1.
  const Image ids = read_image(work / "b" / "ids.tif");
  size_t covered = 0;
  for (uint32_t id : ids.u32) {
    EXPECT_LE(id, 1u);
    covered += id == 1;
  }
  EXPECT_EQ(covered, st["fragments"].get<uint64_t>());
}

}  // namespace
}  // namespace rs::test
