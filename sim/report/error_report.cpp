// rastersim report error-vs-runtime: the error against the ideal renderer
// as the tessellation level trades accuracy for time.
//
// For each level N x M of the scene's surface: triangles, fragments, RTL
// cycles, RTL simulation seconds, model seconds, whether RTL and model made
// the same frame, and the error at the pixel centres against the ideal
// frame (model/reference/ideal.hpp): coverage, colour RMSE / maximum / PSNR,
// depth in depth-buffer LSBs. Writes report.md, points.csv, report.json
// and log-log plots (PLplot) into --out, all or nothing.
#include "report/report.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "core_sim.hpp"
#include "host/scene_file.hpp"
#include "host/scenes.hpp"
#include "host/to_hardware.hpp"
#include "interrupt.hpp"
#include "output/images.hpp"
#include "output/output_dir.hpp"
#include "output/progress.hpp"
#include "output/stats.hpp"
#include "reference/ideal.hpp"
#include "report/common.hpp"
#include "report/dual_run.hpp"
#include "report/metrics.hpp"
#include "report/plot.hpp"

namespace rs::report {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Level {
  int N = 0, M = 0;
  std::string name() const { return std::to_string(N) + "x" + std::to_string(M); }
};

// What a point of a sweep measured of its run through model and RTL.
struct RunFigures {
  uint64_t triangles = 0, drawn = 0, fragments = 0, texels = 0, cycles = 0, bound = 0;
  double rtl_seconds = 0.0, model_seconds = 0.0;
  bool bit_exact = false;
  // The report tables' run columns: their heads, and this point's cells.
  static constexpr const char* kHead = "cycles | cycles / bound | RTL s | model s";
  std::string cells() const {
    return std::to_string(cycles) + " | " + fmt_num(double(cycles) / double(std::max<uint64_t>(bound, 1)), 3) + " | " +
           fmt_num(rtl_seconds, 3) + " | " + fmt_num(model_seconds, 3);
  }
};

// The end of a sweep: report.json names the folder's files (those of the
// points, already in files, and the report's own, in names), the folder is
// committed, and its report is announced. Exit 0, or 3 if RTL and model differ.
int finish_report(OutputDir& out, const std::string& out_dir, nlohmann::json& j, nlohmann::json& files,
                  std::initializer_list<const char*> names, bool all_exact) {
  for (const char* f : names) files.push_back(f);
  j["files"] = files;
  write_json(out.path("report.json"), j);
  out.commit();
  std::cout << "rastersim report: " << fs::path(out_dir).string() << "/report.md"
            << (all_exact ? "" : " (RTL and model differ)") << "\n";
  return all_exact ? 0 : 3;
}

// "RTL and model frames identical <at> every <what>." (or "DIFFER <at> some <what>."), a paragraph.
std::string rtl_model_line(bool exact, const std::string& at, const std::string& what) {
  return "RTL and model frames " + std::string(exact ? "identical " : "DIFFER ") + at + (exact ? " every " : " some ") +
         what + ".\n\n";
}

struct Point : RunFigures {
  Level level;
  bool phong = false;  // shaded per pixel by the shading unit, else Gouraud (per vertex)
  ImageError error;
  std::string shading() const { return phong ? "phong" : "gouraud"; }
};

// The files a report folder holds besides the per-level frames it lists in report.json.
const std::set<std::string> kReportFiles = {"report.md",          "report.json",         "points.csv",
                                            "ideal.png",          "rmse_vs_cycles.png",  "rmse_vs_seconds.png",
                                            "coverage_vs_cycles.png", "depth_vs_cycles.png", "rmse_vs_level.png",
                                            "shading_vs_triangles.png", "reference.png", "rmse_vs_triangles.png"};

Frame ideal_as_frame(const IdealFrame& f) {
  Frame out(f.width, f.height);
  for (size_t i = 0; i < out.color.size(); ++i) {
    uint32_t c = 0xFF000000u;
    for (int k = 0; k < 3; ++k) c |= uint32_t(std::lround(255.0 * std::clamp(f.color[i][k], 0.0, 1.0))) << (8 * k);
    out.color[i] = c;
  }
  return out;
}

std::vector<Level> parse_levels(const std::vector<std::string>& words) {
  std::vector<Level> out;
  for (const std::string& w : words) {
    Level l;
    char x = 0;
    std::istringstream in(w);
    if (!(in >> l.N >> x >> l.M) || x != 'x' || !in.eof() || l.N < 1 || l.M < 1 || l.N > 4096 || l.M > 4096)
      throw std::invalid_argument("--levels: '" + w + "' is not NxM with N, M in 1..4096");
    out.push_back(l);
  }
  return out;
}

// A stream through the model, then the RTL without the stage checker (its
// time is the RTL's alone): frames and counts compared.
DualRun run_both(const ClipStream& s, const std::function<void(size_t)>& on_model = {},
                 const std::function<void(uint64_t)>& on_rtl = {}) {
  DualRunOptions o;
  o.check = false;
  o.on_model_beat = on_model;
  o.on_rtl_progress = on_rtl;
  return run_model_and_rtl(s, o);
}

// A run's figures into a point of a sweep.
void take(RunFigures& p, const DualRun& b) {
  const CoreCounts& c = b.model_counts;
  p.cycles = b.cycles;
  p.rtl_seconds = b.rtl_seconds;
  p.model_seconds = b.model_seconds;
  p.bit_exact = b.bit_exact;
  p.triangles = c.triangles_in;
  p.drawn = c.triangles_drawn;
  p.fragments = c.fragments;
  p.texels = c.texels;
  p.bound = std::max({c.fragments, c.rows, c.triangles_in});
}

// The error-against-run-time report of a textured scene of planes
// (mipmap-plane): the sampler's filters in turn, and the trilinear filter
// with affine coordinates, each frame against the supersampled texture
// (render_ideal_textured_planes), next to its cycles and texels.
struct FilterPoint : RunFigures {
  std::string name;
  fmt::tex_filter_e filter{};
  bool affine = false;
  double rmse = 0.0, max = 0.0, psnr = 0.0;
  double rmse_far = 0.0, rmse_near = 0.0;  // rows above the screen's middle (the distance: minified) and below
};

int filter_sweep(OutputDir& out, const std::string& out_dir, int W, int H, int samples) {
  using fmt::tex_filter_e;
  std::vector<FilterPoint> points;
  for (tex_filter_e f : {tex_filter_e::TexNearest, tex_filter_e::TexBilinear, tex_filter_e::TexNearestMipNearest,
                         tex_filter_e::TexBilinearMipNearest, tex_filter_e::TexTrilinear})
    points.push_back({{}, fmt::to_string(f), f, false});
  points.push_back({{}, "TexTrilinear, affine", tex_filter_e::TexTrilinear, true});

  const int S = std::max(samples, 8);  // a texel pattern needs more samples than a silhouette
  auto t0 = Clock::now();
  const std::vector<glm::dvec3> ideal = render_ideal_textured_planes(mipmap_plane_scene(W, H), W, H, S);
  const double ideal_seconds = since(t0);
  {
    IdealFrame f = empty_ideal_frame(W, H, S);
    f.color = ideal;
    write_color_png(out.path("ideal.png"), ideal_as_frame(f));
  }
  std::cerr << "rastersim report: ideal " << W << "x" << H << ", " << S * S
            << " samples per pixel of the level-0 texture: " << fmt_num(ideal_seconds, 3) << " s\n";
  nlohmann::json files = nlohmann::json::array();
  Progress progress("error-vs-runtime mipmap-plane", points.size(), "filters");
  for (size_t i = 0; i < points.size(); ++i) {
    throw_if_interrupted();
    FilterPoint& p = points[i];
    const DualRun b = run_both(mipmap_plane_scene(W, H, p.filter, p.affine).Render(W, H));
    take(p, b);
    const Frame& rf = b.rtl_frame;
    double se = 0.0, se_far = 0.0;
    size_t n_far = 0;
    for (size_t k = 0; k < rf.color.size(); ++k) {
      const bool far = k / size_t(W) < size_t(H / 2);
      n_far += far;
      for (int ch = 0; ch < 3; ++ch) {
        const double e = double((rf.color[k] >> (8 * ch)) & 0xFFu) - 255.0 * ideal[k][ch];
        se += e * e;
        if (far) se_far += e * e;
        p.max = std::max(p.max, std::fabs(e));
      }
    }
    p.rmse = std::sqrt(se / double(3 * rf.color.size()));
    p.rmse_far = std::sqrt(se_far / double(3 * std::max<size_t>(n_far, 1)));
    p.rmse_near = std::sqrt((se - se_far) / double(3 * std::max<size_t>(rf.color.size() - n_far, 1)));
    p.psnr = p.rmse > 0 ? 20.0 * std::log10(255.0 / p.rmse) : INFINITY;
    std::string png = "color_" + p.name + ".png";
    for (char& ch : png)
      if (ch == ' ' || ch == ',') ch = '_';
    write_color_png(out.path(png), rf);
    files.push_back(png);
    progress.note("rastersim report: mipmap-plane " + p.name + ": " + std::to_string(p.cycles) + " cycles, RMSE " +
                  fmt_num(p.rmse) + " LSB" + (p.bit_exact ? "" : "  RTL AND MODEL DIFFER"));
    progress.update(i + 1);
  }
  progress.finish();

  std::ofstream csv(out.path("points.csv"));
  csv << "filter,affine,fragments,cycles,bound,texels,rtl_seconds,model_seconds,bit_exact,color_rmse,color_max,"
         "psnr_db,rmse_far,rmse_near\n";
  for (const FilterPoint& p : points)
    csv << fmt::to_string(p.filter) << "," << (p.affine ? 1 : 0) << "," << p.fragments << "," << p.cycles << ","
        << p.bound << "," << p.texels << "," << p.rtl_seconds << "," << p.model_seconds << ","
        << (p.bit_exact ? 1 : 0) << "," << p.rmse << "," << p.max << "," << fmt_num(p.psnr, 6) << ","
        << p.rmse_far << "," << p.rmse_near << "\n";
  csv.close();
  if (!csv) throw std::runtime_error("cannot write " + out.path("points.csv"));

  Plot pl;
  pl.title = "Colour error against cycles, by filter (mipmap-plane)";
  pl.xlabel = "RTL cycles";
  pl.ylabel = "colour RMSE (UNORM8 LSB)";
  pl.notes = {"against the supersampled level-0 texture"};
  const int colors[] = {2, 3, 4, 5, 6, 1};
  for (size_t i = 0; i < points.size(); ++i) {
    Series se;
    se.label = points[i].name;
    se.x = {double(points[i].cycles)};
    se.y = {points[i].rmse};
    se.color = colors[i % 6];
    se.line = false;
    pl.series.push_back(se);
  }
  write_loglog_png(out.path("rmse_vs_cycles.png"), pl);

  bool all_exact = true;
  for (const FilterPoint& p : points) all_exact = all_exact && p.bit_exact;
  std::ofstream md(out.path("report.md"));
  md << "# Error against run time: mipmap-plane, " << W << "x" << H << ", by filter\n\n";
  md << "The checkerboard ground plane drawn with each of the sampler's filters (and the trilinear filter with "
        "affine, screen-linear coordinates), its frame compared with the ideal: the level-0 texture point-sampled "
        "at the exact (u, v) of "
     << S * S << " rays per pixel and averaged (`ideal.png`, " << fmt_num(ideal_seconds, 3)
     << " s), the box-filtered picture the filters approximate. Colour RMSE and maximum over R, G, B of every "
        "pixel in UNORM8 LSBs. Cycles against the bound max(triangles, rows, fragments): a trilinear sample "
        "between two levels takes a second clock. RMSE far: the rows above the screen's middle (the plane "
        "towards the horizon, minified: where the mip-maps matter); near: the rows below (magnified and mildly "
        "minified; there the ideal is the texels themselves, which the nearest filter reproduces exactly where "
        "it magnifies, and the bilinear filters blur).\n\n";
  md << rtl_model_line(all_exact, "for", "filter");
  md << md_table_head({"filter", "fragments", "texels", RunFigures::kHead, "RMSE", "max", "PSNR dB", "RMSE far",
                       "RMSE near"});
  for (const FilterPoint& p : points)
    md << "| " << p.name << " | " << p.fragments << " | " << p.texels << " | " << p.cells() << " | " << fmt_num(p.rmse, 3) << " | " << fmt_num(p.max, 3) << " | "
       << fmt_num(p.psnr, 3) << " | " << fmt_num(p.rmse_far, 3) << " | " << fmt_num(p.rmse_near, 3) << " |\n";
  md << "\n![](rmse_vs_cycles.png)\n";
  md.close();
  if (!md) throw std::runtime_error("cannot write " + out.path("report.md"));

  nlohmann::json j;
  j["report"] = "error-vs-runtime";
  j["scene"] = "mipmap-plane";
  j["sweep"] = "filter";
  j["width"] = W;
  j["height"] = H;
  j["ideal_samples_per_pixel"] = S * S;
  j["bit_exact"] = all_exact;
  nlohmann::json pts = nlohmann::json::array();
  for (const FilterPoint& p : points)
    pts.push_back({{"filter", fmt::to_string(p.filter)}, {"affine", p.affine}, {"cycles", p.cycles},
                   {"texels", p.texels}, {"color_rmse", p.rmse}, {"color_max", p.max}, {"rmse_far", p.rmse_far},
                   {"rmse_near", p.rmse_near}, {"bit_exact", p.bit_exact}});
  j["points"] = pts;
  return finish_report(out, out_dir, j, files,
                       {"report.md", "report.json", "points.csv", "ideal.png", "rmse_vs_cycles.png"}, all_exact);
}

// The error-against-run-time report of a scene file of several objects
// (the snakes): two ways of choosing the tessellation, each swept.
//   fixed: every object at its file's (or class's) N x M times a scale;
//   auto:  every surface tessellated from its projected size
//          (view_tessellation), the target edge length swept.
// The reference is the same scene cut far finer (auto, 2-pixel edges,
// up to 1024 x 1024; an auto point may also pass the scene's max), drawn by
// the model: the frame the tessellation
// converges to. Its own distance from the exact surfaces is not in the
// figures; the error measured is what coarser tessellations add.
struct ScenePoint : RunFigures {
  std::string way;  // fixed | auto
  double knob = 0;  // the scale, or the edge length in pixels
  double rmse = 0, max = 0, wrong_share = 0;  // against the reference; pixels off by more than 8 LSB
};

ClipStream scene_stream(SceneDesc d, bool autom, double knob, double t, int W, int H) {
  for (ObjectDesc& o : d.objects) {
    if (o.geometry.kind == GeometryDesc::Kind::Mesh) continue;
    if (autom) {
      o.tessellation_auto = true;
    } else {
      const std::array<int, 2> base = o.tessellation_auto ? default_tessellation(o.geometry.kind) : o.tessellation;
      o.tessellation_auto = false;
      for (int k = 0; k < 2; ++k) o.tessellation[size_t(k)] = std::clamp(int(std::lround(base[size_t(k)] * knob)), 1, 4096);
    }
  }
  if (autom) {
    d.auto_tessellation.edge_pixels = knob;
    d.auto_tessellation.max = std::max(d.auto_tessellation.max, 1024);  // the sweep may cut finer than the scene's bound
  }
  return instantiate(d, t, W, H).Render(W, H);
}

int scene_sweep(OutputDir& out, const std::string& out_dir, const std::string& name, const SceneDesc& desc,
                double t, int W, int H, const std::vector<double>& scales, const std::vector<double>& edges) {
  auto t0 = Clock::now();
  Frame ref;
  uint64_t ref_tris = 0;
  {
    const ClipStream s = scene_stream(desc, true, 2.0, t, W, H);
    ref_tris = s.tris.size();
    const fmt::cfg_t cfg = make_cfg(s);
    ModelCore m(cfg);
    if (const host::TexPacking tex = texture_packing(s); !tex.writes.empty()) m.load_textures(tex);
    m.clear();
    for (const auto& b : to_hardware(s, cfg)) {
      throw_if_interrupted();
      m.draw(b);
    }
    ref = m.frame();
  }
  const double ref_seconds = since(t0);
  write_color_png(out.path("reference.png"), ref);
  std::cerr << "rastersim report: reference " << W << "x" << H << ", " << ref_tris << " triangles (2-pixel edges), "
            << fmt_num(ref_seconds, 3) << " s\n";

  std::vector<ScenePoint> points;
  for (double k : scales) points.push_back({{}, "fixed", k});
  for (double e : edges) points.push_back({{}, "auto", e});
  nlohmann::json files = nlohmann::json::array();
  Progress progress("error-vs-runtime " + name, points.size(), "runs");
  for (size_t i = 0; i < points.size(); ++i) {
    throw_if_interrupted();
    ScenePoint& p = points[i];
    const DualRun b = run_both(scene_stream(desc, p.way == "auto", p.knob, t, W, H));
    take(p, b);
    double se = 0.0;
    size_t wrong = 0;
    for (size_t k = 0; k < ref.color.size(); ++k) {
      double worst = 0.0;
      for (int ch = 0; ch < 3; ++ch) {
        const double e = double((b.rtl_frame.color[k] >> (8 * ch)) & 0xFFu) - double((ref.color[k] >> (8 * ch)) & 0xFFu);
        se += e * e;
        worst = std::max(worst, std::fabs(e));
      }
      p.max = std::max(p.max, worst);
      wrong += worst > 8.0;
    }
    p.rmse = std::sqrt(se / double(3 * ref.color.size()));
    p.wrong_share = double(wrong) / double(ref.color.size());
    const std::string png = "color_" + p.way + "_" + fmt_num(p.knob, 3) + ".png";
    write_color_png(out.path(png), b.rtl_frame);
    files.push_back(png);
    progress.note("rastersim report: " + name + " " + p.way + " " + fmt_num(p.knob, 3) + ": " +
                  std::to_string(p.triangles) + " triangles, " + std::to_string(p.cycles) + " cycles, RMSE " +
                  fmt_num(p.rmse) + " LSB" + (p.bit_exact ? "" : "  RTL AND MODEL DIFFER"));
    progress.update(i + 1);
  }
  progress.finish();

  // The fixed curve's error at a number of cycles: log-log between its neighbours (NaN outside it).
  std::vector<const ScenePoint*> fixed, autos;
  for (const ScenePoint& p : points) (p.way == "fixed" ? fixed : autos).push_back(&p);
  std::sort(fixed.begin(), fixed.end(), [](auto* a, auto* b) { return a->cycles < b->cycles; });
  auto fixed_at = [&](double cyc) {
    for (size_t i = 0; i + 1 < fixed.size(); ++i) {
      const double c0 = double(fixed[i]->cycles), c1 = double(fixed[i + 1]->cycles);
      if (cyc < c0 || cyc > c1 || fixed[i]->rmse <= 0 || fixed[i + 1]->rmse <= 0) continue;
      const double a = c1 > c0 ? std::log(cyc / c0) / std::log(c1 / c0) : 0.0;
      return std::exp(std::log(fixed[i]->rmse) + a * (std::log(fixed[i + 1]->rmse) - std::log(fixed[i]->rmse)));
    }
    return std::numeric_limits<double>::quiet_NaN();
  };

  std::ofstream csv(out.path("points.csv"));
  csv << "way,knob,triangles,drawn,fragments,cycles,bound,rtl_seconds,model_seconds,bit_exact,color_rmse,color_max,"
         "share_off_by_more_than_8\n";
  for (const ScenePoint& p : points)
    csv << p.way << "," << p.knob << "," << p.triangles << "," << p.drawn << "," << p.fragments << "," << p.cycles
        << "," << p.bound << "," << p.rtl_seconds << "," << p.model_seconds << "," << (p.bit_exact ? 1 : 0) << ","
        << p.rmse << "," << p.max << "," << p.wrong_share << "\n";
  csv.close();
  if (!csv) throw std::runtime_error("cannot write " + out.path("points.csv"));

  // Against cycles, RTL seconds and triangles sent (the front end's work).
  struct Axis {
    const char* file;
    const char* against;
    const char* label;
    double (*x)(const ScenePoint&);
  };
  const Axis axes[] = {
      {"rmse_vs_cycles.png", "cycles", "RTL cycles", [](const ScenePoint& p) { return double(p.cycles); }},
      {"rmse_vs_seconds.png", "RTL seconds", "RTL simulation seconds", [](const ScenePoint& p) { return p.rtl_seconds; }},
      {"rmse_vs_triangles.png", "triangles", "triangles sent", [](const ScenePoint& p) { return double(p.triangles); }},
  };
  for (const Axis& ax : axes) {
    auto series = [&](const std::vector<const ScenePoint*>& ps, std::string label, int color) {
      Series se;
      se.label = std::move(label);
      se.color = color;
      std::vector<const ScenePoint*> v = ps;
      std::sort(v.begin(), v.end(), [&](auto* a, auto* b) { return ax.x(*a) < ax.x(*b); });
      for (const ScenePoint* p : v) {
        se.x.push_back(ax.x(*p));
        se.y.push_back(p->rmse);
      }
      return se;
    };
    Plot pl;
    pl.title = std::string("Colour error against ") + ax.against + ": " + name;
    pl.xlabel = ax.label;
    pl.ylabel = "colour RMSE against the reference (UNORM8 LSB)";
    pl.notes = {"reference: 2-pixel edges, " + std::to_string(ref_tris) + " triangles"};
    pl.series.push_back(series(fixed, "fixed: every object's N x M scaled", 2));
    pl.series.push_back(series(autos, "auto: from the projected size, edge length swept", 3));
    write_loglog_png(out.path(ax.file), pl);
  }

  bool all_exact = true;
  for (const ScenePoint& p : points) all_exact = all_exact && p.bit_exact;
  std::ofstream md(out.path("report.md"));
  md << "# Error against run time: " << name << ", " << W << "x" << H << ", t = " << fmt_num(t, 4) << " s\n\n";
  md << "The scene's tessellation chosen two ways and swept: **fixed**, every object's N x M (the scene file's, "
        "or its class's default) times a scale; **auto**, every surface cut from its projected size "
        "(`\"tessellation\": \"auto\"`: N and M the longest projected grid line over the target edge length), the "
        "edge length swept. Each frame is drawn by the RTL and the model and compared with a reference: the same "
        "scene cut with 2-pixel edges (" << ref_tris << " triangles), drawn by the model (`reference.png`, "
     << fmt_num(ref_seconds, 3) << " s). The reference is the frame the tessellation converges to, so the error is "
        "what a coarser cut adds (not the distance from the exact surfaces, which no ideal renderer of these "
        "surfaces measures here). Colour RMSE and maximum over R, G, B of every pixel in UNORM8 LSBs; "
        "\"off > 8\": the share of pixels with a channel more than 8 LSB away.\n\n";
  md << rtl_model_line(all_exact, "at", "point");
  md << md_table_head({"way", "scale / edge px", "triangles", "drawn", "fragments", RunFigures::kHead, "RMSE", "max",
                       "off > 8"});
  for (const ScenePoint& p : points)
    md << "| " << p.way << " | " << fmt_num(p.knob, 3) << " | " << p.triangles << " | " << p.drawn << " | "
       << p.fragments << " | " << p.cells() << " | " << fmt_num(p.rmse, 3) << " | " << fmt_num(p.max, 3) << " | "
       << fmt_num(100.0 * p.wrong_share, 3) << " % |\n";
  md << "\n**Auto against fixed at the same cycles** (the fixed curve interpolated log-log between its points):\n\n";
  md << md_table_head({"edge px", "cycles", "auto RMSE", "fixed RMSE at these cycles", "auto / fixed"});
  nlohmann::json jcmp = nlohmann::json::array();
  for (const ScenePoint* a : autos) {
    const double f = fixed_at(double(a->cycles));
    md << "| " << fmt_num(a->knob, 3) << " | " << a->cycles << " | " << fmt_num(a->rmse, 3) << " | "
       << (std::isnan(f) ? std::string("outside the fixed sweep") : fmt_num(f, 3)) << " | "
       << (std::isnan(f) || f <= 0 ? std::string("") : fmt_num(a->rmse / f, 3)) << " |\n";
    jcmp.push_back({{"edge_pixels", a->knob}, {"cycles", a->cycles}, {"auto_rmse", a->rmse},
                    {"fixed_rmse_at_cycles", std::isnan(f) ? nlohmann::json(nullptr) : nlohmann::json(f)}});
  }
  md << "\n![](rmse_vs_cycles.png)\n![](rmse_vs_seconds.png)\n![](rmse_vs_triangles.png)\n";
  md.close();
  if (!md) throw std::runtime_error("cannot write " + out.path("report.md"));

  nlohmann::json j;
  j["report"] = "error-vs-runtime";
  j["scene"] = name;
  j["sweep"] = "tessellation: fixed scale and auto edge length";
  j["time"] = t;
  j["width"] = W;
  j["height"] = H;
  j["reference_triangles"] = ref_tris;
  j["bit_exact"] = all_exact;
  nlohmann::json pts = nlohmann::json::array();
  for (const ScenePoint& p : points)
    pts.push_back({{"way", p.way}, {"knob", p.knob}, {"triangles", p.triangles}, {"fragments", p.fragments},
                   {"cycles", p.cycles}, {"bound", p.bound}, {"rtl_seconds", p.rtl_seconds},
                   {"model_seconds", p.model_seconds}, {"color_rmse", p.rmse}, {"color_max", p.max},
                   {"share_off_by_more_than_8", p.wrong_share}, {"bit_exact", p.bit_exact}});
  j["points"] = pts;
  j["auto_against_fixed"] = jcmp;
  return finish_report(out, out_dir, j, files,
                       {"report.md", "report.json", "points.csv", "reference.png", "rmse_vs_cycles.png",
                        "rmse_vs_seconds.png", "rmse_vs_triangles.png"},
                       all_exact);
}

}  // namespace

int error_vs_runtime(int argc, char** argv) {
  CLI::App app{"rastersim report error-vs-runtime: error against the ideal renderer as the tessellation varies"};
  std::string scene = "sphere", out_dir, size = "640x480";
  std::vector<std::string> level_words = {"4x2", "8x4", "16x8", "32x16", "64x32", "128x64", "256x128"};
  int samples = 4;
  bool overwrite = false;
  app.add_option("--scene", scene,
                 "sphere (its tessellation levels against the ideal renderer), mipmap-plane (a sweep of the filters), "
                 "or another scene with a file (snakes, ...) or a scene file: fixed tessellations scaled against "
                 "auto ones, against a finer reference");
  app.add_option("--out", out_dir, "output folder, replaced as a whole when the report is done")->required();
  app.add_option("--size", size, "viewport WxH");
  app.add_option("--levels", level_words, "tessellation levels NxM to sweep, comma-separated")->delimiter(',');
  std::vector<std::string> shadings = {"gouraud", "phong"};
  app.add_option("--shading", shadings, "the sphere's shading at each level: gouraud (per vertex), phong (per pixel)")
      ->delimiter(',')
      ->check(CLI::IsMember({"gouraud", "phong"}));
  app.add_option("--samples", samples, "ideal renderer: S x S coverage samples per pixel")->check(CLI::Range(1, 16));
  std::vector<double> scales = {0.25, 0.5, 1, 2, 4}, edges = {48, 24, 12, 6, 3};
  double time = 0.0;
  app.add_option("--scales", scales, "a scene file: the fixed tessellations' scales, comma-separated")
      ->delimiter(',')
      ->check(cli::finite_in(1.0 / 64, 64.0));
  app.add_option("--edges", edges, "a scene file: the auto tessellation's edge lengths in pixels, comma-separated")
      ->delimiter(',')
      ->check(cli::finite_in(1.0, 1024.0));
  app.add_option("--time", time, "a scene file: the time of the frame, seconds (0..1e6)")
      ->check(cli::finite_in(0.0, kSceneTimeMax));
  app.add_flag("--overwrite", overwrite, "replace --out even if it holds files rastersim did not write");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int W = 0, H = 0;
  if (!parse_viewport(size, W, H)) return 2;
  // A scene file, or a built-in scene of several objects (its embedded file): the tessellation sweep of the scene.
  const std::vector<std::string> files = builtin_scene_file_names();
  const bool builtin_file = scene != "sphere" && scene.find(':') == std::string::npos &&
                            std::find(files.begin(), files.end(), scene) != files.end() && scene != "mipmap-plane";
  if (is_scene_file_name(scene) || builtin_file) {
    SceneDesc desc;
    try {
      desc = builtin_file ? builtin_scene_desc(scene) : load_scene_file(scene);
    } catch (const SceneFileError& e) {
      std::cerr << "rastersim: error: " << e.what() << "\n";
      return 2;
    }
    std::optional<OutputDir> out;
    if (!open_report_dir(out, out_dir, kReportFiles, overwrite, builtin_file ? InputFiles{} : scene_file_inputs(scene, desc)))
      return 1;
    try {
      return scene_sweep(*out, out_dir, scene, desc, time, W, H, scales, edges);
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "rastersim: error: " << e.what() << "\n";
      return 1;
    }
  }
  if (scene == "mipmap-plane") {
    std::optional<OutputDir> out;
    if (!open_report_dir(out, out_dir, kReportFiles, overwrite)) return 1;
    try {
      return filter_sweep(*out, out_dir, W, H, samples);
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "rastersim: error: " << e.what() << "\n";
      return 1;
    }
  }
  std::vector<Level> levels;
  try {
    levels = parse_levels(level_words);
    for (const Level& l : levels) (void)scene_description(scene + ":" + l.name());  // the scene takes levels
    if (scene != "sphere")
      throw std::invalid_argument("--scene " + scene + ": the ideal renderer draws the untextured sphere "
                                  "(sphere) and textured planes (mipmap-plane) only");
  } catch (const std::invalid_argument& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 2;
  }

  std::optional<OutputDir> out;
  if (!open_report_dir(out, out_dir, kReportFiles, overwrite)) return 1;

  try {
    // The ideal frame: the same camera, light and material, the analytic surface.
    const Scene base = sphere_scene(W, H);
    IdealOptions iopt;
    iopt.samples_per_axis = samples;
    auto t0 = Clock::now();
    const IdealFrame ideal = render_ideal(base, W, H, iopt);
    const double ideal_seconds = since(t0);
    write_color_png(out->path("ideal.png"), ideal_as_frame(ideal));
    std::cerr << "rastersim report: ideal " << W << "x" << H << ", " << samples * samples
              << " samples per pixel: " << fmt_num(ideal_seconds, 3) << " s\n";

    std::vector<Point> points;
    nlohmann::json files = nlohmann::json::array();
    // Progress in triangles (model and RTL each), over the whole sweep.
    // Each level Gouraud and Phong (the same sphere lit per vertex, or per pixel by the shading unit).
    struct Job {
      Level level;
      bool phong;
      ClipStream stream;
    };
    std::vector<Job> jobs;
    uint64_t total = 0, done = 0;
    for (const Level& l : levels)
      for (const bool phong : {false, true}) {
        if (std::find(shadings.begin(), shadings.end(), phong ? "phong" : "gouraud") == shadings.end()) continue;
        Scene sc = sphere_scene(W, H, l.N, l.M);
        if (phong) sc.objects.front().shading = fmt::shade_mode_e::ShadePhong;
        jobs.push_back({l, phong, sc.Render(W, H)});
        total += 2 * jobs.back().stream.tris.size();
      }
    Progress progress("error-vs-runtime", total, "triangles");
    for (size_t li = 0; li < jobs.size(); ++li) {
      throw_if_interrupted();
      const Level& l = jobs[li].level;
      Point p;
      p.level = l;
      p.phong = jobs[li].phong;
      const std::string name = scene + ":" + l.name() + " " + p.shading();
      progress.set_label("error-vs-runtime " + name + " (" + std::to_string(li + 1) + "/" +
                         std::to_string(jobs.size()) + ")");
      const ClipStream& s = jobs[li].stream;
      const size_t n = s.tris.size();
      const DualRun b = run_both(
          s, [&](size_t i) { progress.update(done + std::min(i, n)); },
          [&](uint64_t t) { progress.update(done + n + t); });
      done += 2 * n;
      take(p, b);
      const Frame& rf = b.rtl_frame;
      p.error = compare_with_ideal(rf, ideal);
      const std::string png = "color_" + l.name() + (p.phong ? "_phong" : "") + ".png";
      write_color_png(out->path(png), rf);
      files.push_back(png);
      progress.note("rastersim report: " + name + ": " + std::to_string(p.triangles) + " triangles, " +
                    std::to_string(p.cycles) + " cycles, RMSE " + fmt_num(p.error.color_rmse) +
                    " LSB, coverage wrong " + std::to_string(p.error.coverage_wrong) +
                    (p.bit_exact ? "" : "  RTL AND MODEL DIFFER"));
      progress.update(done);
      points.push_back(p);
    }
    progress.finish();

    // ---- Tables
    std::ofstream csv(out->path("points.csv"));
    csv << "level,shading,N,M,triangles,drawn,fragments,cycles,bound,rtl_seconds,model_seconds,bit_exact,"
           "coverage_wrong,coverage_missing,coverage_extra,color_rmse,inside_rmse,color_max,psnr_db,depth_pixels,depth_mean,"
           "depth_max\n";
    for (const Point& p : points)
      csv << p.level.name() << "," << p.shading() << "," << p.level.N << "," << p.level.M << "," << p.triangles << "," << p.drawn << ","
          << p.fragments << "," << p.cycles << "," << p.bound << "," << p.rtl_seconds << "," << p.model_seconds << ","
          << (p.bit_exact ? 1 : 0) << "," << p.error.coverage_wrong << "," << p.error.coverage_missing << ","
          << p.error.coverage_extra << "," << p.error.color_rmse << "," << p.error.interior_rmse << ","
          << p.error.color_max << ","
          << fmt_num(p.error.psnr_db, 6) << "," << p.error.depth_pixels << "," << p.error.depth_mean << ","
          << p.error.depth_max << "\n";
    csv.close();
    if (!csv) throw std::runtime_error("cannot write " + out->path("points.csv"));

    // ---- Plots and fits (the Gouraud levels; the Phong ones beside them)
    std::vector<double> cyc, sec, rmse, cov, dmax, nn;
    std::vector<double> p_cyc, p_sec, p_rmse, p_cov, p_nn;
    std::vector<const Point*> gp, pp;
    for (const Point& p : points) {
      if (p.phong) {
        pp.push_back(&p);
        p_cyc.push_back(double(p.cycles));
        p_sec.push_back(p.rtl_seconds);
        p_rmse.push_back(p.error.color_rmse);
        p_cov.push_back(double(p.error.coverage_wrong));
        p_nn.push_back(double(p.level.N));
        continue;
      }
      gp.push_back(&p);
      cyc.push_back(double(p.cycles));
      sec.push_back(p.rtl_seconds);
      rmse.push_back(p.error.color_rmse);
      cov.push_back(double(p.error.coverage_wrong));
      dmax.push_back(p.error.depth_max);
      nn.push_back(double(p.level.N));
    }
    const double slope_n = nn.size() > 1 ? loglog_slope(nn, rmse) : 0.0;
    const double slope_cov_n = nn.size() > 1 ? loglog_slope(nn, cov) : 0.0;
    const double slope_cyc = cyc.size() > 1 ? loglog_slope(cyc, rmse) : 0.0;
    // Where per-pixel shading gets to: for each Phong level, the coarsest
    // Gouraud level at or below its error (and its triangles); and the first
    // level at which Gouraud is no worse than Phong (the curves cross).
    struct Match {
      const Point* phong;
      const Point* gouraud;  // nullptr: no Gouraud level of the sweep gets as low
    };
    std::vector<Match> matches;
    for (const Point* q : pp) {
      const Point* g = nullptr;
      for (const Point* c : gp)
        if (c->error.interior_rmse <= q->error.interior_rmse) {
          g = c;
          break;
        }
      matches.push_back({q, g});
    }
    const Point* cross = nullptr;
    for (const Point* g : gp)
      for (const Point* q : pp)
        if (!cross && q->level.N == g->level.N && q->level.M == g->level.M &&
            g->error.interior_rmse <= q->error.interior_rmse)
          cross = g;
    std::vector<Series> phong_rmse_cyc, phong_rmse_sec, phong_cov_cyc, phong_rmse_n;
    if (!pp.empty()) {
      const std::string pl = "Phong (per pixel), the same levels";
      phong_rmse_cyc.push_back(Series{pl, p_cyc, p_rmse, 6});
      phong_rmse_sec.push_back(Series{pl, p_sec, p_rmse, 6});
      phong_cov_cyc.push_back(Series{pl, p_cyc, p_cov, 6});
      phong_rmse_n.push_back(Series{"Phong colour RMSE", p_nn, p_rmse, 6});
      phong_rmse_n.push_back(Series{"silhouette pixels wrong", nn, cov, 4});
    } else {
      phong_rmse_n.push_back(Series{"silhouette pixels wrong", nn, cov, 4});
    }
    auto front_series = [&](const std::vector<double>& x, const std::vector<double>& y) {
      Series f;
      f.label = "Pareto front";
      f.color = 3;
      f.dashed = true;
      for (size_t i : pareto_front(x, y)) f.x.push_back(x[i]), f.y.push_back(y[i]);
      return f;
    };
    // The lecture's ray-casting cost, pixels x objects x (lights + 1), for scale.
    const double raycast = double(W) * double(H) * double(base.objects.size()) * 2.0;
    auto plot_vs = [&](const std::string& file, const std::string& title, const std::string& xl,
                       const std::string& yl, const std::vector<double>& x, const std::vector<double>& y,
                       std::vector<std::string> notes, bool raycast_line, bool front = true,
                       std::vector<Series> extra = {}) {
      Plot pl;
      pl.title = title;
      pl.xlabel = xl;
      pl.ylabel = yl;
      Series s;
      s.label = (front ? "" : "colour RMSE, ") + std::string("Gouraud (per vertex), levels ") +
                levels.front().name() + " .. " + levels.back().name();
      s.x = x;
      s.y = y;
      s.color = 2;
      pl.series.push_back(s);
      if (front && !x.empty()) pl.series.push_back(front_series(x, y));
      for (Series& e : extra) pl.series.push_back(std::move(e));
      if (raycast_line) {
        Series r;
        r.label = "ray casting: pixels x objects x (lights + 1) = " + fmt_num(raycast, 3) + " steps";
        double lo = INFINITY, hi = 0.0;
        for (double v : y)
          if (v > 0.0) lo = std::min(lo, v), hi = std::max(hi, v);
        if (hi > 0.0) {
          r.x = {raycast, raycast};
          r.y = {lo, hi};
          r.color = 7;
          r.points = false;
          pl.series.push_back(r);
        }
      }
      pl.notes = std::move(notes);
      write_loglog_png(out->path(file), pl);
    };
    plot_vs("rmse_vs_cycles.png", "Colour error against cycles (" + scene + ")", "RTL cycles",
            "colour RMSE (UNORM8 LSB)", cyc, rmse, {"Gouraud fitted slope " + fmt_num(slope_cyc, 3)}, true, true,
            phong_rmse_cyc);
    plot_vs("rmse_vs_seconds.png", "Colour error against simulation time (" + scene + ")", "RTL simulation seconds",
            "colour RMSE (UNORM8 LSB)", sec, rmse, {}, false, true, phong_rmse_sec);
    plot_vs("coverage_vs_cycles.png", "Silhouette pixels wrong against cycles (" + scene + ")", "RTL cycles",
            "pixels whose centre coverage is wrong", cyc, cov, {}, true, true, phong_cov_cyc);
    plot_vs("depth_vs_cycles.png", "Depth error against cycles (" + scene + ")", "RTL cycles",
            "largest depth error (UNORM24 LSB)", cyc, dmax, {}, false);
    plot_vs("rmse_vs_level.png", "Error against the tessellation level N (" + scene + ")", "N (N x N/2 grid)",
            "colour RMSE (LSB); silhouette pixels wrong", nn, rmse,
            {"RMSE slope " + fmt_num(slope_n, 3) + ", coverage slope " + fmt_num(slope_cov_n, 3),
             "(a tessellation error falls as N^-2)"},
            false, false, phong_rmse_n);

    {
      // The shading's own error (inside the silhouette) against the triangles: Gouraud and Phong.
      Plot pl;
      pl.title = "Shading error inside the silhouette against triangles (" + scene + ")";
      pl.xlabel = "triangles";
      pl.ylabel = "colour RMSE where both cover the pixel (LSB)";
      for (const bool phong : {false, true}) {
        Series s;
        s.label = phong ? "Phong (per pixel)" : "Gouraud (per vertex)";
        s.color = phong ? 6 : 2;
        for (const Point* q : phong ? pp : gp) {
          s.x.push_back(double(q->triangles));
          s.y.push_back(q->error.interior_rmse);
        }
        if (!s.x.empty()) pl.series.push_back(s);
      }
      if (cross) pl.notes.push_back("the curves cross at " + cross->level.name());
      write_loglog_png(out->path("shading_vs_triangles.png"), pl);
    }

    // ---- report.md
    bool all_exact = true;
    for (const Point& p : points) all_exact = all_exact && p.bit_exact;
    std::ofstream md(out->path("report.md"));
    md << "# Error against run time: " << scene << ", " << W << "x" << H << "\n\n";
    md << "Each tessellation level of the scene's surface rendered by the RTL and the model, its frame "
          "compared at the pixel centres with the ideal frame: the analytic surface ray-cast in double "
          "precision, with the same camera, light and material, shaded per pixel (Blinn-Phong), "
       << samples * samples << " coverage samples per pixel (`ideal.png`, " << fmt_num(ideal_seconds, 3)
       << " s). Colour is the RMSE and maximum over R, G, B of every pixel in UNORM8 LSBs; depth in "
          "UNORM24 LSBs where both frames cover the centre.\n\n";
    md << rtl_model_line(all_exact, "at", "level");
    md << "Each level is drawn twice: Gouraud (the lecture's GouraudShader lights the vertices, the colour "
          "is interpolated) and Phong (the PhongShader hands the normal, light and view directions on, the "
          "shading unit lights every fragment). The ideal is shaded per pixel, so Phong's error is what the "
          "tessellation leaves of the silhouette and the normals, Gouraud's adds the interpolated light.\n\n";
    md << md_table_head({"level", "shading", "triangles", "drawn", "fragments", RunFigures::kHead, "coverage wrong",
                         "RMSE", "inside RMSE", "max", "PSNR dB", "depth mean", "depth max"});
    for (const Point& p : points)
      md << "| " << p.level.name() << " | " << p.shading() << " | " << p.triangles << " | " << p.drawn << " | " << p.fragments << " | "
         << p.cells() << " | "
         << p.error.coverage_wrong << " | " << fmt_num(p.error.color_rmse, 3) << " | "
         << fmt_num(p.error.interior_rmse, 3) << " | " << fmt_num(p.error.color_max, 3) << " | " << fmt_num(p.error.psnr_db, 3) << " | "
         << fmt_num(p.error.depth_mean, 3) << " | " << fmt_num(p.error.depth_max, 3) << " |\n";
    md << "\nFitted log-log slopes against N: colour RMSE " << fmt_num(slope_n, 3) << ", silhouette pixels "
       << fmt_num(slope_cov_n, 3) << " (a tessellation error falls as N^-2 until the pipeline's own "
       << "rounding and the per-vertex shading dominate); colour RMSE against cycles " << fmt_num(slope_cyc, 3)
       << ".\n\n";
    if (!matches.empty()) {
      md << "**Per-pixel shading reaches a given error with fewer triangles.** The shading's error is the "
            "colour RMSE inside the silhouette (pixels both frames cover: the silhouette's own error is the "
            "same for both shadings). For each Phong level, the coarsest Gouraud level of the sweep whose "
            "error there is at or below it:\n\n";
      md << md_table_head({"Phong level", "triangles", "inside RMSE", "Gouraud level needed", "its triangles",
                           "its inside RMSE"});
      for (const Match& m : matches) {
        md << "| " << m.phong->level.name() << " | " << m.phong->triangles << " | "
           << fmt_num(m.phong->error.interior_rmse, 3) << " | ";
        if (m.gouraud)
          md << m.gouraud->level.name() << " | " << m.gouraud->triangles << " | "
             << fmt_num(m.gouraud->error.interior_rmse, 3) << " |\n";
        else
          md << "none of the sweep | | |\n";
      }
      md << "\n"
         << (cross ? "The curves cross at " + cross->level.name() +
                         ": from there on Gouraud is no worse than Phong. Phong's floor is the quantization of "
                         "the interpolated directions (UNORM" + std::to_string(fmt::NORMAL_BITS) +
                         " components: a 2^-" + std::to_string(fmt::NORMAL_BITS - 1) +
                         " tilt of N moves a highlight of shine s by up to s 2^-" +
                         std::to_string(fmt::NORMAL_BITS - 1) + " of its height), which more triangles "
                         "do not reduce."
                   : std::string("The curves do not cross within the sweep: at every level Phong is below Gouraud."))
         << "\n\n";
    }
    md << "For scale, the lecture's ray-casting cost: pixels x objects x (lights + 1) = " << fmt_num(raycast, 4)
       << " intersection steps per frame.\n\n";
    md << "![](rmse_vs_cycles.png)\n![](rmse_vs_seconds.png)\n![](coverage_vs_cycles.png)\n"
          "![](depth_vs_cycles.png)\n![](rmse_vs_level.png)\n![](shading_vs_triangles.png)\n";
    md.close();
    if (!md) throw std::runtime_error("cannot write " + out->path("report.md"));

    nlohmann::json j;
    j["report"] = "error-vs-runtime";
    j["scene"] = scene;
    j["width"] = W;
    j["height"] = H;
    j["ideal_samples_per_pixel"] = samples * samples;
    j["bit_exact"] = all_exact;
    j["slope_rmse_vs_n"] = slope_n;
    j["slope_coverage_vs_n"] = slope_cov_n;
    nlohmann::json jp = nlohmann::json::array();
    for (const Match& m : matches)
      jp.push_back({{"level", m.phong->level.name()},
                    {"triangles", m.phong->triangles},
                    {"inside_rmse", m.phong->error.interior_rmse},
                    {"cycles", m.phong->cycles},
                    {"gouraud_level_at_or_below", m.gouraud ? nlohmann::json(m.gouraud->level.name()) : nullptr},
                    {"gouraud_triangles", m.gouraud ? nlohmann::json(m.gouraud->triangles) : nullptr}});
    j["phong"] = jp;
    j["curves_cross_at"] = cross ? nlohmann::json(cross->level.name()) : nullptr;
    nlohmann::json jpts = nlohmann::json::array();
    for (const Point& p : points)
      jpts.push_back({{"level", p.level.name()}, {"shading", p.shading()}, {"triangles", p.triangles},
                      {"cycles", p.cycles}, {"rmse", p.error.color_rmse}, {"inside_rmse", p.error.interior_rmse},
                      {"coverage_wrong", p.error.coverage_wrong}});
    j["points"] = jpts;
    return finish_report(*out, out_dir, j, files,
                         {"report.md", "report.json", "points.csv", "ideal.png", "rmse_vs_cycles.png",
                          "rmse_vs_seconds.png", "coverage_vs_cycles.png", "depth_vs_cycles.png", "rmse_vs_level.png",
                          "shading_vs_triangles.png"},
                         all_exact);
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }
}

int report_main(int argc, char** argv) {
  // argv[1] is "report", argv[2] the report's name.
  const std::string usage =
      "usage: rastersim report error-vs-runtime --out DIR [options]\n"
      "       rastersim report stability --out DIR [options]\n"
      "       rastersim report cycles --scene NAME --out DIR [options]  (--help for each)\n";
  if (argc < 3) {
    std::cerr << usage;
    return 2;
  }
  const std::string which = argv[2];
  if (which == "error-vs-runtime") return error_vs_runtime(argc - 2, argv + 2);
  if (which == "stability") return stability(argc - 2, argv + 2);
  if (which == "cycles") return cycles(argc - 2, argv + 2);
  if (which == "--help" || which == "-h") {
    std::cout << usage;
    return 0;
  }
  std::cerr << "rastersim: error: unknown report '" << which << "' (reports: error-vs-runtime, stability, cycles)\n" << usage;
  return 2;
}

}  // namespace rs::report
