// rastersim animate: an animated scene frame by frame, each frame through the
// RTL and the model with the stage-by-stage check, as numbered PNGs and an
// animated GIF.
//
//   rastersim animate --scene snakes|flag|FILE.json --frames N [--dt S] [--size WxH]
//                     [--engine both|rtl|model] --out DIR [--overwrite]
//
// The --out folder keeps render's promise: it is staged as a whole
// (OutputDir) and swapped in when the run ends, so it holds exactly this
// run's files (stats.json lists them), never an earlier, longer run's frames
// beside them; a folder holding other files is refused unless --overwrite.
// Frames are written into the staging folder as they finish. A run stopped by
// a signal publishes the frames finished so far with a stats.json that says
// "complete": false (a long animation is not lost to a Ctrl-C); one that
// fails publishes nothing. Exit 0, 1 on bad input, 2 on bad usage, 3 when RTL
// and model differ in a frame.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "core_sim.hpp"
#include "host/scene_file.hpp"
#include "host/scenes.hpp"
#include "interrupt.hpp"
#include "output/images.hpp"
#include "output/output_dir.hpp"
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

// A frame's file name: frame_0000.png, frame_0001.png, ...
std::string frame_name(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", k);
  return name;
}

// Whether a file in an existing --out folder is one an animate run writes: a
// frame, the GIF, stats.json, or one the folder's stats.json lists.
std::function<bool(const std::string&)> animate_files(const fs::path& dir) {
  const auto listed = files_of_earlier_run(dir, "stats.json", {"animation.gif", "stats.json"});
  return [listed](const std::string& n) {
    const bool frame = n.size() >= 14 && n.rfind("frame_", 0) == 0 && n.compare(n.size() - 4, 4, ".png") == 0 &&
                       n.find_first_not_of("0123456789", 6) == n.size() - 4;
    return frame || listed(n);
  };
}

// The period after which every animated value of a scene file repeats: the
// least common multiple of its periods (spins, flag waves, control-point
// paths), each taken as a fraction p / q with q up to 1000 (so 1/3 s and
// 0.25 s count, as exactly as a file can write them). 0 when the file
// animates nothing, -1 when its periods have no common multiple of at most
// 10^6 s (2 s and pi s).
double scene_file_period(const SceneDesc& desc) {
  std::vector<double> periods;
  for (const ObjectDesc& o : desc.objects) {
    if (o.animation.spin_period > 0.0) periods.push_back(o.animation.spin_period);
    if (o.animation.wave_period > 0.0) periods.push_back(o.animation.wave_period);
    for (const ControlMotion& m : o.animation.control_motion) periods.push_back(m.period);
  }
  if (periods.empty()) return 0.0;
  // p = n / q in lowest terms; the LCM of n_i / q_i is lcm(n_i) / gcd(q_i).
  uint64_t num = 0, den = 0;
  for (const double p : periods) {
    uint64_t n = 0, q = 1;
    for (; q <= 1000; ++q) {
      const double x = p * double(q);
      if (x > 1e9) return -1.0;
      if (std::fabs(x - std::round(x)) <= 1e-9 * x) break;
    }
    if (q > 1000) return -1.0;
    n = uint64_t(std::llround(p * double(q)));
    const uint64_t g = std::gcd(n, q);
    n /= g, q /= g;
    if (num == 0) {
      num = n, den = q;
    } else {
      num = num / std::gcd(num, n) * n;
      den = std::gcd(den, q);
    }
    if (double(num) / double(den) > 1e6) return -1.0;
  }
  return double(num) / double(den);
}

// The animated built-in scenes, for messages: "snakes, flag".
std::string animated_builtins() {
  std::string names;
  for (const std::string& n : scene_names())
    if (scene_period(n) > 0.0) names += (names.empty() ? "" : ", ") + n;
  return names;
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
  CLI::App app{"rastersim animate: an animated scene, frame by frame through the RTL and the model",
               "rastersim animate"};
  std::string scene = "snakes", out_dir, size = "640x480", engine = "both";
  int frames = 8;
  double dt = -1.0;
  bool overwrite = false;
  app.add_option("--scene", scene, "an animated built-in scene (" + animated_builtins() +
                                       ") or a scene file (.json) with an animation");
  app.add_option("--frames", frames, "frames to render")->check(CLI::Range(1, 100000));
  app.add_option("--dt", dt,
                 "seconds between frames, 0..1e6 (default: the scene's period over the frames, so it loops); the "
                 "last frame's time at most 1e6 s")
      ->check(cli::finite_in(0.0, kSceneTimeMax));
  app.add_option("--size", size, "viewport WxH");
  app.add_option("--engine", engine, "rtl, model or both (both checks every stream boundary)")
      ->check(CLI::IsMember({"rtl", "model", "both"}));
  app.add_option("--out", out_dir,
                 "output folder: frame_NNNN.png, animation.gif, stats.json; replaced as a whole by the run's "
                 "files when the run ends (a folder holding other files is refused)")
      ->required();
  app.add_flag("--overwrite", overwrite,
               "replace the --out folder even if it holds files rastersim did not write (they are deleted)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int W = 0, H = 0;
  if (!report::parse_viewport(size, W, H)) return 2;
  // The scene: an animated built-in one, or a scene file that animates
  // something (its objects' spin_period, wave_period or control_motion).
  const bool from_file = is_scene_file_name(scene);
  SceneDesc desc;
  InputFiles inputs;
  double period = 0.0;
  try {
    if (from_file) {
      desc = load_scene_file(scene);
      inputs = scene_file_inputs(scene, desc);
      period = scene_file_period(desc);
    } else {
      period = scene_period(scene);
    }
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return from_file ? 1 : 2;
  }
  if (period == 0.0) {
    std::cerr << "rastersim: error: --scene " << scene << " is not animated (animated scenes: "
              << animated_builtins() << ", or a scene file whose objects have an animation)\n";
    return 2;
  }
  if (period < 0.0 && dt < 0.0) {
    std::cerr << "rastersim: error: --scene " << scene
              << ": its animations' periods have no common period (of at most 10^6 s), so no default --dt "
                 "makes the animation loop; give --dt\n";
    return 2;
  }
  if (dt < 0.0) dt = period / frames;
  if (double(frames - 1) * dt > kSceneTimeMax) {
    std::cerr << "rastersim: error: --dt " << dt << " with --frames " << frames << ": the last frame's time "
              << double(frames - 1) * dt << " s is past the " << kSceneTimeMax << " s a scene may be asked for\n";
    return 2;
  }

  // Checked, and the staging folder made, before any frame is drawn.
  std::optional<OutputDir> out;
  try {
    out.emplace(out_dir, animate_files(fs::absolute(out_dir).lexically_normal()), overwrite, inputs);
  } catch (const OutputPathError& e) {
    std::cerr << "rastersim: error: --out " << out_dir << ": " << e.what() << "\n";
    return 1;
  }
  const fs::path dir = out->final_dir();

  const bool use_model = engine != "rtl", use_rtl = engine != "model";
  std::vector<FrameResult> results;
  std::vector<Frame> pictures;
  int rc = 0;
  Progress progress("animate " + scene, uint64_t(frames), "frames");
  uint64_t total_cycles = 0;
  const auto start = Clock::now();
  // stats.json, last: the run's figures and every file of the folder.
  const auto write_stats = [&](bool complete) {
    nlohmann::json j;
    j["scene"] = scene;
    j["width"] = W;
    j["height"] = H;
    j["engine"] = engine;
    j["frames"] = frames;
    j["complete"] = complete;  // false: stopped by a signal after results.size() frames
    j["frames_done"] = results.size();
    j["dt"] = dt;
    if (period > 0.0) j["period"] = period;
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
    std::vector<std::string> files = out->staged_names();
    files.push_back("stats.json");
    std::sort(files.begin(), files.end());
    j["files"] = files;
    write_json(out->path("stats.json"), j);
    return exact;
  };
  try {
    for (int k = 0; k < frames; ++k) {
      throw_if_interrupted();
      FrameResult r;
      r.t = k * dt;
      const ClipStream stream =
          from_file ? instantiate(desc, r.t, W, H, scene).Render(W, H) : build_scene_at(scene, W, H, r.t);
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
      write_color_png(out->path(frame_name(k)), pic);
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
    write_animation_gif(out->path("animation.gif"), pictures,
                        std::max(1, int(std::lround(1.0 / std::max(dt, 1e-3)))));
    const bool exact = write_stats(true);
    out->commit();
    std::cout << "rastersim: " << scene << " " << W << "x" << H << ", " << frames << " frames, dt " << dt << " s";
    if (use_model && use_rtl) std::cout << ", bit exact: " << (exact ? "yes" : "NO");
    std::cout << "\n  output: " << dir.string() << "/ (frame_0000.png .., animation.gif, stats.json)\n";
    return rc;
  } catch (const Interrupted&) {
    // The frames finished so far are published, with a stats.json that says
    // the run is not complete; a run stopped before its first frame leaves
    // nothing. A failure here leaves nothing either (the staging goes).
    progress.finish();
    if (!results.empty()) {
      try {
        write_stats(false);
        out->commit();
        std::cerr << "\nrastersim: the " << results.size() << " of " << frames << " frames finished are in "
                  << dir.string() << "/ (stats.json: \"complete\": false)\n";
      } catch (const std::exception& e) {
        std::cerr << "\nrastersim: error: " << e.what() << "\n";
      }
    }
    throw;
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rs
