// rastersim animate: an animated scene frame by frame, each frame through the
// RTL and the model with the stage-by-stage check, as numbered PNGs and an
// animated GIF.
//
//   rastersim animate --scene snakes --frames N [--dt S] [--size WxH] [--engine both|rtl|model] --out DIR
//
// Frames are published one at a time (each written under a hidden name and
// renamed), so an interrupted run leaves every frame finished so far
// complete, and nothing half written; animation.gif and stats.json come at
// the end. Exit 0, 1 on bad input, 3 when RTL and model differ in a frame.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "core_sim.hpp"
#include "host/scenes.hpp"
#include "interrupt.hpp"
#include "output/images.hpp"
#include "output/progress.hpp"
#include "output/stats.hpp"
#include "render.hpp"
#include "report/common.hpp"
#include "report/dual_run.hpp"

namespace rs {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Publishes a file written by `write` under a hidden name in the folder.
template <typename F>
void publish(const fs::path& dir, const std::string& name, F&& write) {
  const fs::path tmp = dir / ("." + name + ".part");
  const fs::path final_path = dir / name;
  try {
    write(tmp.string());
    fs::rename(tmp, final_path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

struct FrameResult {
  double t = 0.0;
  uint64_t triangles = 0, fragments = 0, cycles = 0, bound = 0;
  double rtl_seconds = 0.0, model_seconds = 0.0;
  nlohmann::json left_out;  // what the host left out of the frame's stream
  bool bit_exact = true;
  std::string mismatch;
};

}  // namespace

int animate_main(int argc, char** argv) {
  CLI::App app{"rastersim animate: an animated scene, frame by frame through the RTL and the model"};
  std::string scene = "snakes", out_dir, size = "640x480", engine = "both";
  int frames = 8;
  double dt = -1.0;
  app.add_option("--scene", scene, "an animated built-in scene (snakes)");
  app.add_option("--frames", frames, "frames to render")->check(CLI::Range(1, 100000));
  app.add_option("--dt", dt,
                 "seconds between frames, 0..1e6 (default: the scene's period over the frames, so it loops); the "
                 "last frame's time at most 1e6 s")
      ->check(cli::finite_in(0.0, kSceneTimeMax));
  app.add_option("--size", size, "viewport WxH");
  app.add_option("--engine", engine, "rtl, model or both (both checks every stream boundary)")
      ->check(CLI::IsMember({"rtl", "model", "both"}));
  app.add_option("--out", out_dir, "output folder: frame_NNNN.png, animation.gif, stats.json")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int W = 0, H = 0;
  if (!report::parse_viewport(size, W, H)) return 2;
  double period = 0.0;
  try {
    period = scene_period(scene);
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 2;
  }
  if (period <= 0.0) {
    std::cerr << "rastersim: error: --scene " << scene << " is not animated (animated scenes: snakes)\n";
    return 2;
  }
  if (dt < 0.0) dt = period / frames;
  if (double(frames - 1) * dt > kSceneTimeMax) {
    std::cerr << "rastersim: error: --dt " << dt << " with --frames " << frames << ": the last frame's time "
              << double(frames - 1) * dt << " s is past the " << kSceneTimeMax << " s a scene may be asked for\n";
    return 2;
  }
  const fs::path dir = fs::absolute(out_dir).lexically_normal();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    std::cerr << "rastersim: error: --out " << out_dir << ": cannot make the folder" << (ec ? ": " + ec.message() : "")
              << "\n";
    return 1;
  }

  const bool use_model = engine != "rtl", use_rtl = engine != "model";
  std::vector<FrameResult> results;
  std::vector<Frame> pictures;
  int rc = 0;
  Progress progress("animate " + scene, uint64_t(frames), "frames");
  uint64_t total_cycles = 0;
  const auto start = Clock::now();
  try {
    for (int k = 0; k < frames; ++k) {
      throw_if_interrupted();
      FrameResult r;
      r.t = k * dt;
      const ClipStream stream = build_scene_at(scene, W, H, r.t);
      r.left_out = left_out_json(stream);
      report::DualRunOptions o;
      o.model = use_model;
      o.rtl = use_rtl;
      const report::DualRun d = report::run_model_and_rtl(stream, o);
      r.model_seconds = d.model_seconds;
      r.rtl_seconds = d.rtl_seconds;
      r.cycles = d.cycles;
      r.fragments = d.counts().fragments;
      r.triangles = d.counts().triangles_in;
      r.bound = d.bound();
      if (use_model && use_rtl) {
        r.bit_exact = d.bit_exact;
        r.mismatch = d.mismatch;
        if (!r.bit_exact) rc = 3;
      }
      total_cycles += r.cycles;
      const Frame& pic = d.frame();
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", k);
      publish(dir, name, [&](const std::string& p) { write_color_png(p, pic); });
      pictures.push_back(pic);
      results.push_back(r);
      // Frames, cycles and the time left, from the mean time a frame took so far.
      const double per = since(start) / double(k + 1);
      char line[256];
      std::snprintf(line, sizeof line, "frame %d/%d  t %.3f s  %llu cycles (%.2f of the bound)  %s  %.1f s left", k + 1,
                    frames, r.t, (unsigned long long)r.cycles, r.bound ? double(r.cycles) / double(r.bound) : 0.0,
                    !use_model || !use_rtl ? "" : r.bit_exact ? "bit exact" : "RTL AND MODEL DIFFER",
                    per * double(frames - k - 1));
      progress.note(line);
      progress.update(uint64_t(k + 1), total_cycles);
    }
    progress.finish();
    publish(dir, "animation.gif", [&](const std::string& p) {
      write_animation_gif(p, pictures, std::max(1, int(std::lround(1.0 / std::max(dt, 1e-3)))));
    });
    nlohmann::json j;
    j["scene"] = scene;
    j["width"] = W;
    j["height"] = H;
    j["engine"] = engine;
    j["frames"] = frames;
    j["dt"] = dt;
    j["period"] = period;
    bool exact = true;
    nlohmann::json jf = nlohmann::json::array();
    for (const FrameResult& r : results) {
      exact = exact && r.bit_exact;
      nlohmann::json e = {{"t", r.t},
                          {"triangles_in", r.triangles},
                          {"fragments", r.fragments},
                          {"cycles", r.cycles},
                          {"structural_bound_cycles", r.bound},
                          {"rtl_seconds", r.rtl_seconds},
                          {"model_seconds", r.model_seconds},
                          {"left_out", r.left_out}};
      if (use_model && use_rtl) e["bit_exact"] = r.bit_exact;
      if (!r.mismatch.empty()) e["mismatch"] = r.mismatch;
      jf.push_back(e);
    }
    j["frame_stats"] = jf;
    if (use_model && use_rtl) j["bit_exact"] = exact;
    j["wall_seconds"] = since(start);
    publish(dir, "stats.json", [&](const std::string& p) { write_json(p, j); });
    std::cout << "rastersim: " << scene << " " << W << "x" << H << ", " << frames << " frames, dt " << dt << " s";
    if (use_model && use_rtl) std::cout << ", bit exact: " << (exact ? "yes" : "NO");
    std::cout << "\n  output: " << dir.string() << "/ (frame_0000.png .., animation.gif, stats.json)\n";
    return rc;
  } catch (const Interrupted&) {
    throw;  // the frames finished so far stay, complete
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rs
