// The reports: their measures against hand-made frames, the plots written,
// and `rastersim report` run as a user would: the files it leaves, its
// figures (the tessellation error falls as N^-2), and its refusals.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <set>
#include <sstream>

#include "../cli_run.hpp"
#include "../test_files.hpp"
#include "report/metrics.hpp"
#include "report/plot.hpp"
#include "report/stability.hpp"

namespace rs::test {
namespace {

namespace fs = std::filesystem;
using report::compare_with_ideal;

IdealFrame blank_ideal(int w, int h) { return empty_ideal_frame(w, h, 1); }

TEST(ReportMetrics, CoverageColourAndDepthAgainstHandMadeFrames) {
  IdealFrame ideal = blank_ideal(4, 2);
  Frame f(4, 2);
  for (uint32_t& c : f.color) c = 0xFF000000u;  // opaque black, the ideal's background
  EXPECT_EQ(compare_with_ideal(f, ideal).color_rmse, 0.0);
  EXPECT_TRUE(std::isinf(compare_with_ideal(f, ideal).psnr_db));
  // Pixel 1: covered in both, red 200 against 0.8 * 255 = 204, depth 1000 against 1002.5.
  ideal.centre_hit[1] = 1;
  ideal.centre_color[1] = {0.8, 0.0, 0.0};
  ideal.centre_depth[1] = 1002.5;
  f.ids[1] = 7;
  f.color[1] = 0xFF000000u | 200u;
  f.depth[1] = 1000;
  // Pixel 2: the ideal covers it, the frame does not; pixel 5 the other way round.
  ideal.centre_hit[2] = 1;
  f.ids[5] = 3;
  const report::ImageError e = compare_with_ideal(f, ideal);
  EXPECT_EQ(e.pixels, 8u);
  EXPECT_EQ(e.coverage_missing, 1u);
  EXPECT_EQ(e.coverage_extra, 1u);
  EXPECT_EQ(e.coverage_wrong, 2u);
  EXPECT_DOUBLE_EQ(e.color_max, 4.0);
  EXPECT_DOUBLE_EQ(e.color_rmse, std::sqrt(16.0 / 24.0));
  EXPECT_NEAR(e.psnr_db, 20.0 * std::log10(255.0 / std::sqrt(16.0 / 24.0)), 1e-12);
  EXPECT_EQ(e.depth_pixels, 1u);
  EXPECT_DOUBLE_EQ(e.depth_max, 2.5);
  EXPECT_THROW(compare_with_ideal(Frame(3, 2), ideal), std::invalid_argument);
}

TEST(ReportMetrics, SlopeAndParetoFront) {
  const std::vector<double> n{4, 8, 16, 32}, e{1.0, 0.25, 0.0625, 0.015625};
  EXPECT_NEAR(report::loglog_slope(n, e), -2.0, 1e-12);
  EXPECT_TRUE(std::isnan(report::loglog_slope({1.0}, {1.0})));
  // Point 2 costs more than point 1 and is no better: off the front.
  const std::vector<double> cost{10, 20, 30, 40}, err{5, 3, 4, 1};
  EXPECT_EQ(report::pareto_front(cost, err), (std::vector<size_t>{0, 1, 3}));
}

TEST(ReportPlot, WritesAPngAndRefusesAPathItCannotWrite) {
  TempDir dir;
  report::Plot p;
  p.title = "t";
  p.series.push_back({"s", {1, 10, 100}, {3, 0.3, 0.03}});
  p.series.push_back({"zero", {1, 2}, {0, 1}});  // a point at 0 cannot be shown on a log axis
  report::write_loglog_png(dir.file("a.png"), p);
  std::ifstream in(dir.file("a.png"), std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_THROW(report::write_loglog_png(dir.file("no/such/dir/a.png"), p), std::runtime_error);
}

TEST(ReportPlot, StackedBarsWriteAPngAndRefuseMismatchedData) {
  TempDir dir;
  report::BarChart c;
  c.title = "where the cycles go";
  c.xlabel = "cycles";
  c.categories = {"rs_clipper", "rs_setup"};
  c.segments = {"busy", "stalled", "idle"};
  c.colors = {2, 3, 7};
  c.values = {{10, 2, 88}, {60, 30, 10}};
  report::write_stacked_bars_png(dir.file("bars.png"), c);
  std::ifstream in(dir.file("bars.png"), std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  report::BarChart bad = c;
  bad.values[1].pop_back();
  EXPECT_THROW(report::write_stacked_bars_png(dir.file("bad.png"), bad), std::invalid_argument);
  bad = c;
  bad.values[0][0] = -1.0;
  EXPECT_THROW(report::write_stacked_bars_png(dir.file("bad.png"), bad), std::invalid_argument);
  EXPECT_THROW(report::write_stacked_bars_png(dir.file("no/such/dir/b.png"), c), std::runtime_error);
}


std::set<std::string> files_in(const fs::path& d) {
  std::set<std::string> s;
  for (const auto& e : fs::directory_iterator(d)) s.insert(e.path().filename().string());
  return s;
}

TEST(ReportCli, ErrorVsRuntimeWritesItsFilesAndTheErrorFallsAsNMinus2) {
  TempDir dir;
  const fs::path out = dir.path() / "rep";
  const Cmd r = rastersim("report error-vs-runtime --scene sphere --size 320x240 --levels 8x4,16x8,32x16,64x32 "
                          "--samples 2 --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  const std::set<std::string> want = {"report.md",          "report.json",        "points.csv",
                                      "ideal.png",          "rmse_vs_cycles.png", "rmse_vs_seconds.png",
                                      "coverage_vs_cycles.png", "depth_vs_cycles.png", "rmse_vs_level.png",
                                      "shading_vs_triangles.png",
                                      "color_8x4.png",      "color_16x8.png",     "color_32x16.png",
                                      "color_64x32.png",    "color_8x4_phong.png", "color_16x8_phong.png",
                                      "color_32x16_phong.png", "color_64x32_phong.png"};
  EXPECT_EQ(files_in(out), want);
  std::ifstream in(out / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("bit_exact").get<bool>());
  // Silhouette pixels wrong: the sagitta of the polygon shrinks as N^-2.
  EXPECT_LT(j.at("slope_coverage_vs_n").get<double>(), -1.6);
  EXPECT_GT(j.at("slope_coverage_vs_n").get<double>(), -2.6);
  EXPECT_LT(j.at("slope_rmse_vs_n").get<double>(), -0.8);
  std::ifstream csv(out / "points.csv");
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 8) << "four levels, Gouraud and Phong";
  // Per-pixel shading: inside the silhouette below Gouraud at the lecture's
  // 16 x 8, and the Gouraud level that matches 16 x 8 Phong is a finer one.
  double g16 = -1, p16 = -1;
  for (const auto& p : j.at("points")) {
    if (p.at("level") != "16x8") continue;
    (p.at("shading") == "phong" ? p16 : g16) = p.at("inside_rmse").get<double>();
  }
  ASSERT_GT(g16, 0.0);
  ASSERT_GT(p16, 0.0);
  EXPECT_LT(p16, 0.5 * g16) << "Phong " << p16 << ", Gouraud " << g16;
  ASSERT_EQ(j.at("phong").size(), 4u);
  for (const auto& m : j.at("phong"))
    if (m.at("level") == "16x8" && !m.at("gouraud_level_at_or_below").is_null()) {
      EXPECT_GT(m.at("gouraud_triangles").get<uint64_t>(), m.at("triangles").get<uint64_t>());
    }
  // A second run into the same folder replaces it as a whole: fewer levels, fewer files.
  const Cmd again = rastersim("report error-vs-runtime --size 160x120 --levels 4x2 --samples 1 --out " +
                              q(out.string()));
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_EQ(files_in(out).count("color_64x32.png"), 0u);
  EXPECT_EQ(files_in(out).count("color_4x2.png"), 1u);
}

// mipmap-plane: the sweep of the filters. Towards the horizon the mip-mapped
// filters beat the level-0 ones (which alias); affine coordinates are far
// worse than perspective-correct ones; a trilinear sample between two levels
// takes a second clock; RTL = model throughout.
TEST(ReportCli, ErrorVsRuntimeSweepsTheFiltersOnMipmapPlane) {
  TempDir dir;
  const fs::path out = dir.path() / "rep";
  const Cmd r = rastersim("report error-vs-runtime --scene mipmap-plane --size 320x240 --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(out / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("bit_exact").get<bool>());
  EXPECT_EQ(j.at("sweep"), "filter");
  std::map<std::string, nlohmann::json> p;
  for (const auto& e : j.at("points"))
    p[e.at("filter").get<std::string>() + (e.at("affine").get<bool>() ? " affine" : "")] = e;
  ASSERT_EQ(p.size(), 6u);
  auto far = [&](const std::string& k) { return p.at(k).at("rmse_far").get<double>(); };
  EXPECT_LT(far("TexTrilinear"), 0.7 * far("TexNearest"));
  EXPECT_LT(far("TexTrilinear"), 0.7 * far("TexBilinear"));
  EXPECT_LT(far("TexBilinearMipNearest"), 0.7 * far("TexBilinear"));
  EXPECT_GT(p.at("TexTrilinear affine").at("color_rmse").get<double>(),
            2.0 * p.at("TexTrilinear").at("color_rmse").get<double>());
  EXPECT_GT(p.at("TexTrilinear").at("cycles").get<uint64_t>(), p.at("TexBilinear").at("cycles").get<uint64_t>());
  EXPECT_EQ(p.at("TexNearest").at("cycles"), p.at("TexBilinear").at("cycles"));  // one sample a clock either way
  for (const char* f : {"report.md", "points.csv", "ideal.png", "rmse_vs_cycles.png", "color_TexTrilinear.png",
                        "color_TexTrilinear__affine.png"})
    EXPECT_EQ(files_in(out).count(f), 1u) << f;
}

// A scene file of two spheres, near and far: every point drawn by RTL and
// model alike, the error falling as either knob refines, the auto cut
// finer for finer edges, and the table of auto against fixed written.
TEST(ReportCli, ErrorVsRuntimeOnASceneFileSweepsFixedAgainstAuto) {
  TempDir dir;
  const fs::path scene = dir.path() / "two.json";
  std::ofstream(scene) << R"({
    "camera": { "eye": [0, 0, 6], "fov": 45, "fp": 1, "bp": 40 },
    "light": { "position": [-2, 3, 5, 1] },
    "objects": [
      { "geometry": { "sphere": { "radius": 1 } }, "tessellation": [12, 6], "transform": { "position": [-1, 0, 1] },
        "material": { "kd": [0.8, 0.3, 0.1], "ka": [0.8, 0.3, 0.1], "ks": [0.6, 0.6, 0.6], "shine": 30 } },
      { "geometry": { "torus": { "R": 1, "r": 0.3 } }, "tessellation": "auto", "transform": { "position": [1.5, 0, -6] },
        "material": { "kd": [0.2, 0.5, 0.9], "ka": [0.2, 0.5, 0.9] } }
    ]
  })";
  const fs::path out = dir.path() / "rep";
  const Cmd r = rastersim("report error-vs-runtime --scene " + q(scene.string()) +
                          " --size 160x120 --scales 0.5,1,2 --edges 24,12,6 --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(out / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("bit_exact").get<bool>());
  std::vector<nlohmann::json> fixed, autos;
  for (const auto& e : j.at("points")) (e.at("way") == "fixed" ? fixed : autos).push_back(e);
  ASSERT_EQ(fixed.size(), 3u);
  ASSERT_EQ(autos.size(), 3u);
  for (const auto* ps : {&fixed, &autos})
    for (size_t i = 1; i < ps->size(); ++i) {
      const auto &a = (*ps)[i - 1], &b = (*ps)[i];
      EXPECT_GT(b.at("triangles").get<uint64_t>(), a.at("triangles").get<uint64_t>()) << b.dump();
      EXPECT_LT(b.at("color_rmse").get<double>(), a.at("color_rmse").get<double>()) << b.dump();
    }
  // Fixed at scale 1 is the file's cut: 12 x 6 and the torus's class default 48 x 24.
  EXPECT_EQ(fixed[1].at("triangles").get<uint64_t>(), uint64_t(2 * (12 * 6 + 48 * 24)));
  EXPECT_LT(j.at("reference_triangles").get<uint64_t>(), 2 * 1024 * 1024 * 2u);
  EXPECT_GT(j.at("reference_triangles").get<uint64_t>(), autos.back().at("triangles").get<uint64_t>());
  EXPECT_EQ(j.at("auto_against_fixed").size(), 3u);
  for (const char* f : {"report.md", "points.csv", "reference.png", "rmse_vs_cycles.png", "rmse_vs_seconds.png",
                        "rmse_vs_triangles.png", "color_auto_12.png", "color_fixed_1.png"})
    EXPECT_EQ(files_in(out).count(f), 1u) << f;
  // A bad scene file: refused, nothing written.
  std::ofstream(dir.path() / "bad.json") << R"({"objects": [{"geometry": {"cube": {}}}]})";
  const Cmd b = rastersim("report error-vs-runtime --scene " + q((dir.path() / "bad.json").string()) + " --out " +
                          q((dir.path() / "rep2").string()));
  EXPECT_EQ(b.code, 2) << b.out;
  EXPECT_NE(b.out.find("objects[0].geometry: unknown key \"cube\""), std::string::npos) << b.out;
  EXPECT_FALSE(fs::exists(dir.path() / "rep2"));
}

TEST(ReportCli, BadArgumentsAreRefusedAndLeaveNothing) {
  TempDir dir;
  const std::string out = q((dir.path() / "rep").string());
  struct Case {
    std::string args, words;
    int code;
  };
  for (const Case& c : {Case{"report error-vs-runtime --scene fill --out " + out, "'fill' has no tessellation", 2},
                        Case{"report error-vs-runtime --scene teapot --out " + out, "unknown scene 'teapot'", 2},
                        Case{"report error-vs-runtime --levels 8y4 --out " + out, "'8y4' is not NxM", 2},
                        Case{"report error-vs-runtime --size 0x10 --out " + out, "--size 0x10", 2},
                        Case{"report error-vs-runtime", "--out is required", 2},
                        Case{"report nonsense --out " + out, "unknown report 'nonsense'", 2},
                        Case{"report", "usage: rastersim report", 2}}) {
    const Cmd r = rastersim(c.args);
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.words), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir.path() / "rep")) << c.args;
  }
  // A folder holding somebody else's file is refused before anything runs.
  fs::create_directories(dir.path() / "mine");
  std::ofstream(dir.path() / "mine" / "notes.txt") << "keep me";
  const Cmd r = rastersim("report error-vs-runtime --levels 4x2 --out " + q((dir.path() / "mine").string()));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("notes.txt"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir.path() / "mine" / "notes.txt"));
}

TEST(ReportStability, CommonChecksFailOnAnyCoverageErrorAndOnMoreThanOneLsb) {
  const std::vector<report::Check> checks = report::common_checks();
  ASSERT_EQ(checks.size(), 2u);
  report::CaseRun r;
  r.max_error.assign(size_t(fmt::attr_group_e::AttrView) + 1, -1.0);  // one per group, as the report sizes it
  r.max_error[size_t(fmt::attr_group_e::AttrDepth)] = 0.5;
  r.max_error[size_t(fmt::attr_group_e::AttrColor)] = 1.0;
  EXPECT_TRUE(checks[0].judge(r).pass);
  EXPECT_TRUE(checks[1].judge(r).pass) << checks[1].judge(r).measured;
  r.max_error[size_t(fmt::attr_group_e::AttrColor)] = 1.0001;
  EXPECT_FALSE(checks[1].judge(r).pass);
  EXPECT_NE(checks[1].judge(r).measured.find("colour 1"), std::string::npos) << checks[1].judge(r).measured;
  r.coverage_extra = 1;
  EXPECT_FALSE(checks[0].judge(r).pass);
  r.coverage_extra = 0;
  r.coverage_missing = 1;
  EXPECT_FALSE(checks[0].judge(r).pass);
}

TEST(ReportStability, TheLecturesZfightFormula) {
  // One step of 2 / (2^24 - 1) in z* = -alpha - beta / s: delta = step / (dz*/ds), dz*/ds = 2 fp bp / ((bp - fp) s^2).
  const double fp = 0.01, bp = 1000.0, s = 60.0;
  const double dzds = 2.0 * fp * bp / ((bp - fp) * s * s);
  EXPECT_NEAR(report::zfight_formula(s, fp, bp), 2.0 / double((1u << 24) - 1) / dzds, 1e-15);
  EXPECT_GT(report::zfight_input_step(s, fp, bp), 0.0);
}

TEST(ReportCli, StabilityRunsEveryCaseThroughRtlAndModelAndPasses) {
  TempDir dir;
  const fs::path out = dir.path() / "stab";
  const Cmd list = rastersim("report stability --list");
  ASSERT_EQ(list.code, 0) << list.out;
  const size_t cases = size_t(std::count(list.out.begin(), list.out.end(), '\n'));
  EXPECT_GE(cases, 20u) << list.out;
  const Cmd r = rastersim("report stability --zfight-distances 3 --zfight-phases 2 --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(files_in(out), (std::set<std::string>{"report.md", "report.json", "cases.csv", "zfight.csv", "zfight.png"}));
  std::ifstream in(out / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("pass").get<bool>());
  EXPECT_TRUE(j.at("bit_exact").get<bool>());
  ASSERT_EQ(j.at("cases").size(), cases);
  for (const auto& c : j.at("cases")) {
    EXPECT_TRUE(c.at("bit_exact").get<bool>()) << c.at("name");
    EXPECT_TRUE(c.at("pass").get<bool>()) << c.at("name");
    if (c.at("group") == "zfight") {
      EXPECT_EQ(c.at("points").size(), 3u);
      // The measured separation is the lecture's step, within the stated bound, not far below it.
      for (const auto& p : c.at("points")) {
        ASSERT_FALSE(p.at("resolved").is_null()) << c.at("name");
        const double resolved = p.at("resolved").get<double>(), delta = p.at("formula").get<double>();
        EXPECT_LE(resolved, 2.0 * (delta + p.at("input_step").get<double>())) << c.at("name");
        EXPECT_GE(resolved, 0.25 * delta) << c.at("name");
      }
    } else {
      EXPECT_GT(c.at("values").get<uint64_t>() + (c.at("fragments").get<uint64_t>() == 0 ? 1u : 0u), 0u) << c.at("name");
    }
  }
}

TEST(ReportCli, CyclesShowsTheUnitsAndWhatEachSavingSaves) {
  TempDir dir;
  const fs::path out = dir.path() / "cyc";
  const Cmd r = rastersim("report cycles --scene sphere --size 160x120 --out " + q(out.string()));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(files_in(out), (std::set<std::string>{"report.md", "report.json", "units.csv", "savings.csv", "units.png",
                                                  "savings.png"}));
  std::ifstream in(out / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("bit_exact").get<bool>());
  const uint64_t cycles = j.at("cycles").get<uint64_t>();
  EXPECT_GE(cycles, j.at("bound").get<uint64_t>());
  ASSERT_EQ(j.at("units").size(), size_t(fmt::NUM_TAP_UNITS));
  for (const auto& u : j.at("units"))
    EXPECT_EQ(u.at("busy").get<uint64_t>() + u.at("stalled").get<uint64_t>() + u.at("idle").get<uint64_t>(), cycles)
        << u.at("unit");
  ASSERT_EQ(j.at("savings").size(), 5u);
  for (const auto& v : j.at("savings")) {
    EXPECT_GE(v.at("saved_cycles").get<int64_t>(), 0) << v.at("saving");
    if (v.at("frame_must_match").get<bool>()) {
      EXPECT_TRUE(v.at("same_frame").get<bool>()) << v.at("saving");
    }
  }
  // The savings the sphere takes do save cycles: culling its back half, never sending what is out of view.
  EXPECT_GT(j.at("savings")[1].at("saved_cycles").get<int64_t>(), 0);
  EXPECT_GT(j.at("savings")[4].at("saved_cycles").get<int64_t>(), 0);
  // ... and their three 256 x 256 textures are not loaded: a clock per texel of each pyramid and per descriptor.
  const int64_t pyramid = (256 * 256 * 4 - 1) / 3;  // 256^2 + 128^2 + ... + 1
  EXPECT_GE(j.at("savings")[4].at("saved_cycles").get<int64_t>(), 3 * (pyramid + 1));
  EXPECT_GT(j.at("savings")[0].at("saved_cycles").get<int64_t>(), 0);  // the clipping engine costs clocks
}

TEST(ReportCli, StabilityFailsWhenRtlAndModelDifferAndRefusesUnknownCases) {
  TempDir dir;
  const fs::path out = dir.path() / "stab";
  // An upset flop in the RTL of one case: RTL and model differ, the report says so and exits 3.
  const Cmd r = rastersim("report stability --cases colors-0-1 --upset colors-0-1:0:10 --out " + q(out.string()));
  EXPECT_EQ(r.code, 3) << r.out;
  std::ifstream in(out / "report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_FALSE(j.at("bit_exact").get<bool>());
  EXPECT_FALSE(j.at("pass").get<bool>());
  ASSERT_EQ(j.at("cases").size(), 1u);
  const Cmd bad = rastersim("report stability --cases nonesuch --out " + q((dir.path() / "x").string()));
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("no case or group 'nonesuch'"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(dir.path() / "x"));
}

}  // namespace
}  // namespace rs::test
