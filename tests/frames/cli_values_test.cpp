// Impossible values through the rastersim program, run as a user runs it:
// NaN, infinities, negative and overflowing numbers given to render's,
// animate's and report's options; scene files whose camera cannot be made,
// whose numbers are past the bounds or a double's range, whose tessellations
// cannot fit in memory, or whose OBJ meshes hold NaN or overflowing indices;
// a triangle file with a misnamed group. Each is refused where it is given:
// exit 2 (bad usage) for an option, naming the option, the range and the
// value; exit 1 (bad input) for a file, naming the file and its key path or
// line. Nothing is left behind: no --out folder, no staging, no other file.
// The last case checks that --time reaches the animated built-in scenes.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../cli_run.hpp"
#include "../test_files.hpp"

namespace rs::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;


// `text` with every occurrence of `part` taken out: a message without the
// paths it names (a random temporary folder's name may hold any letters).
std::string without(std::string text, const std::string& part) {
  for (size_t p; !part.empty() && (p = text.find(part)) != std::string::npos;) text.erase(p, part.size());
  return text;
}

// The one sphere of the minimal scene file, seen from `camera` (a JSON object).
std::string sphere_seen_from(const std::string& camera) {
  return R"({ "camera": )" + camera + R"(, "objects": [ { "geometry": { "sphere": {} } } ] })";
}

// Inputs in in/ (the exact set of files the test wrote, checked after every
// run), outputs in work/ (so that whatever a run leaves shows).
class ValuesCli : public ::testing::Test {
 protected:
  TempDir tmp;
  fs::path in = tmp.path() / "in", work = tmp.path() / "work";
  std::set<std::string> inputs;  // the names written into in/
  void SetUp() override {
    fs::create_directories(in);
    fs::create_directories(work);
  }
  std::string write_input(const std::string& name, const std::string& text) {
    std::ofstream(in / name, std::ios::binary) << text;
    inputs.insert(name);
    return (in / name).string();
  }
  std::string out() const { return (work / "out").string(); }
  // `args --out work/out` refused with exit `code`, each of `parts` in the
  // message; no --out folder and nothing else in work/, and in/ as written.
  Cmd expect_refused(const std::string& args, int code, const std::vector<std::string>& parts, int limit_s = 120) {
    SCOPED_TRACE(args);
    const Cmd r = rastersim(args + " --out " + q(out()), limit_s);
    EXPECT_EQ(r.code, code) << r.out;
    for (const std::string& p : parts) EXPECT_TRUE(contains(r.out, p)) << "'" << p << "' not in:\n" << r.out;
    EXPECT_FALSE(fs::exists(out())) << r.out;
    EXPECT_EQ(names_in(work), std::set<std::string>{}) << r.out;
    EXPECT_EQ(names_in(in), inputs) << r.out;
    return r;
  }
};

// ---- Command-line options: refused by their own check, as bad usage

// The stall chances took NaN (every comparison with it is false, so a range
// check let it through), infinities, negative numbers and 1e400 (read as
// infinity); the seeds took "-1" as the largest unsigned value. Each is
// refused naming the option, its range and the value given.
TEST_F(ValuesCli, RenderStallOptionsTakeFiniteNumbersInTheirRange) {
  const std::string base = "render --scene fan --size 16x16 --engine model --quiet";
  for (const char* v : {"nan", "inf", "-inf", "-1", "1e400", "0.995", "NaN"})
    expect_refused(base + " --stall-in " + v, 2,
                   {"--stall-in: want a finite number in [0, 0.99], got '" + std::string(v) + "'"});
  for (const char* v : {"nan", "inf", "-0.5"})
    expect_refused(base + " --stall-out " + v, 2,
                   {"--stall-out: want a finite number in [0, 0.99], got '" + std::string(v) + "'"});
  for (const char* v : {"-1", "4294967296", "1e3", "nan"})
    expect_refused(base + " --stall-seed " + v, 2,
                   {"--stall-seed: want an integer in 0..4294967295, got '" + std::string(v) + "'"});
  for (const char* v : {"-1", "18446744073709551615", "99999999999999999999"})
    expect_refused(base + " --freeze-after " + v, 2,
                   {"--freeze-after: want an integer in 0..18446744073709551614, got '" + std::string(v) + "'"});
  // The bounds themselves are taken (the checks refuse what is past them only).
  const Cmd ok = rastersim(base + " --stall-in 0.99 --stall-out 0 --stall-seed 4294967295 --freeze-after 0 --out " +
                           q((work / "ok").string()));
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_EQ(names_in(work), std::set<std::string>{"ok"});
}

// render --time: a finite number of seconds in [0, 1e6].
TEST_F(ValuesCli, RenderTimeTakesAFiniteNumberInItsRange) {
  const std::string base = "render --scene flag --size 16x16 --engine model --quiet";
  for (const char* v : {"nan", "inf", "-1", "1e400", "1000001"})
    expect_refused(base + " --time " + v, 2,
                   {"--time: want a finite number in [0, 1e+06], got '" + std::string(v) + "'"});
}

// animate --dt: NaN made every frame's time NaN; the last frame's time
// (frames - 1) * dt is held to the same 1e6 s as --time, before the --out
// folder is made.
TEST_F(ValuesCli, AnimateDtAndTheLastFramesTimeAreBounded) {
  const std::string base = "animate --scene flag --size 16x16 --engine model";
  for (const char* v : {"nan", "inf", "-1", "1e400"})
    expect_refused(base + " --frames 2 --dt " + v, 2,
                   {"--dt: want a finite number in [0, 1e+06], got '" + std::string(v) + "'"});
  expect_refused(base + " --frames 3 --dt 1e6", 2,
                 {"--dt 1e+06 with --frames 3: the last frame's time 2e+06 s is past the 1e+06 s a scene may be asked "
                  "for"});
  // The last frame exactly at the bound is taken.
  const Cmd ok = rastersim(base + " --frames 2 --dt 1e6 --out " + q((work / "ok").string()));
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_EQ(names_in(work / "ok"), (std::set<std::string>{"animation.gif", "frame_0000.png", "frame_0001.png",
                                                            "stats.json"}));
}

// report error-vs-runtime's lists of scales and edge lengths and its time,
// each element checked (a NaN among them drew nothing and charted NaN); and
// report stability's --upset CASE:TRI:Y, digits only (no sign, no overflow).
// Each refused before any report file is written.
TEST_F(ValuesCli, ReportOptionsAreCheckedBeforeAnyReportIsWritten) {
  const std::string evr = "report error-vs-runtime --scene snakes --size 16x16";
  expect_refused(evr + " --scales nan", 2, {"--scales: want a finite number in [0.015625, 64], got 'nan'"});
  expect_refused(evr + " --scales 1,inf,2", 2, {"--scales: want a finite number in [0.015625, 64], got 'inf'"});
  expect_refused(evr + " --scales 0", 2, {"--scales: want a finite number in [0.015625, 64], got '0'"});
  expect_refused(evr + " --edges 4,nan", 2, {"--edges: want a finite number in [1, 1024], got 'nan'"});
  expect_refused(evr + " --edges -3", 2, {"--edges: want a finite number in [1, 1024], got '-3'"});
  expect_refused(evr + " --time nan", 2, {"--time: want a finite number in [0, 1e+06], got 'nan'"});
  expect_refused(evr + " --time -1", 2, {"--time: want a finite number in [0, 1e+06], got '-1'"});
  for (const char* v : {"fan:-1:3", "fan:1:99999999999999999999", "fan:1:2x", "fan:1", "fan::3"})
    expect_refused(std::string("report stability --upset ") + v, 2,
                   {"--upset " + std::string(v) + ": want CASE:TRI:Y (TRI and Y unsigned integers)"});
}

// ---- Scene files: refused at their key path or line:column, exit 1

// A camera that cannot be made: an up vector of zero length, or parallel to
// the view direction (given, or the default [0, 1, 0] looking straight
// down), made a NaN camera basis; an eye at 1e300 overflowed single
// precision on the way to the hardware; 1e400 is past a double's range, and
// is reported where it stands in the text. None of the messages says "nan".
TEST_F(ValuesCli, SceneFileCamerasThatCannotBeMadeAreRefused) {
  const std::string base = "render --size 64x48 --engine model --scene ";
  struct Case {
    const char* name;
    std::string text;
    std::vector<std::string> parts;  // after the file's path
  };
  const std::vector<Case> cases = {
      {"up_zero.json", sphere_seen_from(R"({ "eye": [0, 0, 3], "up": [0, 0, 0] })"),
       {": camera.up: expected a vector other than [0, 0, 0]"}},
      {"up_parallel.json", sphere_seen_from(R"({ "eye": [0, 0, 3], "up": [0, 0, -2] })"),
       {": camera.up: expected a vector not parallel to the view direction (lookat - eye = "}},
      {"up_default.json", sphere_seen_from(R"({ "eye": [0, 5, 0] })"),
       {": camera.up: expected a vector not parallel to the view direction", "(the default)"}},
      {"eye_far.json", sphere_seen_from(R"({ "eye": [1e300, 0, 0] })"),
       {": camera.eye[0]: expected an array of 3 numbers, got 1e+300: a scene file's numbers lie within +-1e+06"}},
      {"overflow.json",
       "{\n  \"camera\": { \"eye\": [1e400, 0, 3] },\n  \"objects\": [ { \"geometry\": { \"sphere\": {} } } ]\n}\n",
       {":2:23: JSON number 1e400 is out of a double's range"}},
  };
  for (const Case& c : cases) {
    const std::string file = write_input(c.name, c.text);
    std::vector<std::string> parts = c.parts;
    parts[0] = file + parts[0];
    const Cmd r = expect_refused(base + q(file), 1, parts);
    EXPECT_FALSE(contains(without(r.out, tmp.path().string()), "nan")) << r.out;
  }
  // The same camera with an up vector off the view direction renders.
  const std::string good = write_input("good.json", sphere_seen_from(R"({ "eye": [0, 5, 0], "up": [0, 0, -1] })"));
  const Cmd ok = rastersim(base + q(good) + " --quiet --out " + q((work / "ok").string()));
  EXPECT_EQ(ok.code, 0) << ok.out;
}

// A tessellation of more triangles than a stream may hold is refused before
// any is made, with the count, the memory it would take and the limit (a
// sphere at 4096 x 4096 ran for 25 s and ended in std::bad_alloc): from a
// scene file at its key path, from two objects that only together pass the
// limit at the second one, and from a built-in scene's NAME:NxM. The wall
// time bound is generous: the refusal comes before any work.
TEST_F(ValuesCli, TessellationsThatCannotFitAreRefusedAtOnce) {
  const std::string estimate = "33554432 triangles, about 36.9 GB; the limit is 4194304 triangles (about 4.6 GB)";
  const std::string big = write_input(
      "big.json", R"({ "camera": { "eye": [0, 0, 3] },
                       "objects": [ { "geometry": { "sphere": {} }, "tessellation": [4096, 4096] } ] })");
  const std::string two = write_input(
      "two.json", R"({ "camera": { "eye": [0, 0, 3] },
                       "objects": [ { "geometry": { "sphere": {} }, "tessellation": [2048, 1024] },
                                    { "geometry": { "torus": {} }, "tessellation": [2048, 1024] } ] })");
  struct Case {
    std::string scene;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {big, {big + ": objects[0].tessellation [4096, 4096] makes " + estimate}},
      {two, {two + ": objects[1].tessellation [2048, 1024] makes 8388608 triangles, about 9.2 GB; the limit is "
                   "4194304 triangles",
             "(with the objects before it)"}},
      {"sphere:4096x4096",
       {"scene 'sphere:4096x4096': scenes/sphere.json: objects[0].tessellation [4096, 4096] makes " + estimate}},
  };
  for (const Case& c : cases) {
    const auto t0 = Clock::now();
    const Cmd r = expect_refused("render --size 64x48 --engine model --scene " + q(c.scene), 1, c.parts, 60);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_LT(seconds, 10.0) << c.scene << ": the refusal took " << seconds << " s\n" << r.out;
    for (const char* word : {"triangles", "GB", "limit"}) EXPECT_TRUE(contains(r.out, word)) << r.out;
    EXPECT_FALSE(contains(r.out, "bad_alloc")) << r.out;
  }
}

// An OBJ mesh's numbers are checked line by line before its data is used:
// tinyobjloader reads "nan" as a number and an index past int's range as
// whatever its overflow gives. Both are refused at the scene file's key and
// the OBJ file's line.
TEST_F(ValuesCli, MeshNumbersAreCheckedAtTheirLine) {
  const auto scene_of = [&](const std::string& name, const std::string& obj) {
    return write_input(name, R"({ "camera": { "eye": [0, 0, 3] },
                                  "objects": [ { "geometry": { "mesh": { "file": ")" + obj + R"(" } } } ] })");
  };
  const std::string base = "render --size 64x48 --engine model --scene ";
  const std::string nan_obj = write_input("nan.obj", "# a triangle\nv 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string nan_scene = scene_of("nan.json", "nan.obj");
  expect_refused(base + q(nan_scene), 1,
                 {nan_scene + ": objects[0].geometry.mesh.file: " + nan_obj +
                  ":3: 'v' value 'nan' is not a finite number within +-1000000"});
  const std::string index_obj = write_input("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n");
  const std::string index_scene = scene_of("index.json", "index.obj");
  expect_refused(base + q(index_scene), 1,
                 {index_scene + ": objects[0].geometry.mesh.file: " + index_obj +
                  ":4: face index '99999999999999999999' is out of range (an OBJ index lies within +-2147483647)"});
  // The same triangle with good numbers renders.
  write_input("good.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
  const std::string good = scene_of("good.json", "good.obj");
  const Cmd ok = rastersim(base + q(good) + " --quiet --out " + q((work / "ok").string()));
  EXPECT_EQ(ok.code, 0) << ok.out;
}

// ---- Triangle files

// A group word misspelt after the 12 (or 24) numbers of a 'tri' line is
// named as an unknown word, at the file's line, not as a number that is
// not one.
TEST_F(ValuesCli, AMisnamedTriangleGroupIsNamedAtItsLine) {
  const std::string tri12 =
      write_input("color12.tri", "viewport 16 16\n# one triangle\ntri -1 -1 0 1 1 -1 0 1 0 1 0 1 color 1 1 1 1 1 1 1 1 1\n");
  expect_refused("render --engine model --triangles " + q(tri12), 1,
                 {tri12 + ":3: unknown word 'color' after 12 numbers ('tri' takes 12 numbers"});
  const std::string tri24 = write_input(
      "color24.tri", "viewport 16 16\ntri -1 -1 0 1 1 -1 0 1 0 1 0 1 1 0 0 1 0 1 0 1 0 0 1 1 colour 1 1 1 1 1 1 1 1 1\n");
  expect_refused("render --engine model --triangles " + q(tri24), 1,
                 {tri24 + ":2: unknown word 'colour' after 24 numbers"});
}

// ---- --time reaches the animated built-in scenes

// render --time draws an animated built-in scene at that time: the same time
// twice gives the same colour image byte for byte, another time another one.
TEST_F(ValuesCli, RenderTimeMovesTheAnimatedBuiltInScenes) {
  for (const std::string scene : {"snakes", "flag"}) {
    SCOPED_TRACE(scene);
    const auto color_at = [&](const std::string& time, const std::string& dir) {
      const Cmd r = rastersim("render --scene " + scene + " --time " + time +
                              " --size 64x48 --engine model --quiet --out " + q((work / dir).string()));
      EXPECT_EQ(r.code, 0) << r.out;
      return read_file(work / dir / "color.png");
    };
    const std::string a = color_at("0", scene + "_0"), b = color_at("0", scene + "_0_again"),
                      c = color_at("1.5", scene + "_1.5");
    ASSERT_FALSE(a.empty());
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(a, b) << "the same time drew two different frames";
    EXPECT_NE(a, c) << "--time 1.5 drew the frame of --time 0";
  }
  EXPECT_EQ(names_in(work), (std::set<std::string>{"flag_0", "flag_0_again", "flag_1.5", "snakes_0", "snakes_0_again",
                                                    "snakes_1.5"}));
}

}  // namespace
}  // namespace rs::test
