// rastersim bench: performance figures, printed (never asserted in tests).
//
// For each scene: cycles per frame from the RTL next to the structural bound
// max(fragments, rows, triangles) — a fragment, a scanline of a bounding box
// or a triangle each take at least a clock somewhere — and to the same bound
// summed over runs of kWindow input triangles, the simulation speed
// of the verilated core (the draw alone, timed apart from the clear before
// it, and clear and draw together), and the model's speed. Then what the clipper costs:
// on every scene and on four streams of one kind of triangle each (all
// trivially accepted, all trivially rejected, all crossing the near plane,
// all with a vertex beyond the corner of three planes), cycles per triangle
// in the clipping engine and the clocks the input waited on it. Last, a draw
// that uses only depth against one that uses every row of the attribute
// table (the sphere and fill): the same cycles, simulated faster (disabled
// rows are neither loaded nor stepped, in the RTL and the model). And the
// peak memory of a render of one full-screen triangle per engine
// (bench_memory.hpp).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <random>
#include <cstdio>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "bench_fuzz.hpp"
#include "bench_memory.hpp"
#include "core_sim.hpp"
#include "host/scenes.hpp"
#include "host/to_hardware.hpp"
#include "output/output_dir.hpp"
#include "output/stats.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A stream of one kind of triangle for the clipper's figures: small
// triangles scattered over the view, then moved where the kind wants them.
rs::ClipStream clipper_stream(const std::string& kind, int width, int height) {
  rs::ClipStream s;
  s.width = width;
  s.height = height;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.8f, 0.8f);
  for (int k = 0; k < 512; ++k) {
    const float x = u(rng), y = u(rng), z = 0.5f * u(rng);
    rs::ClipTriangle t;
    t.v[0].pos = {x, y, z, 1.0f};
    t.v[1].pos = {x + 0.01f, y, z, 1.0f};
    t.v[2].pos = {x, y + 0.01f, z, 1.0f};
    if (kind == "reject") {  // beyond the right plane of the view volume, inside the guard band
      for (auto& v : t.v) v.pos.x += 1.9f;
    } else if (kind == "near") {  // one vertex behind the near plane: two crossings
      t.v[2].pos.z = -1.5f;
    } else if (kind == "corner") {  // one vertex beyond the left guard band, bottom guard band and near plane
      t.v[2].pos = {-3.0f, -3.0f, -1.5f, 1.0f};
    }
    s.tris.push_back(t);
  }
  return s;
}

nlohmann::json clip_json(const rs::CoreCounts& c, const rs::ClipTiming& t) {
  return {{"trivially_accepted", c.clip_accepted},
          {"trivially_rejected", c.clip_rejected},
          {"clipped", c.clip_clipped},
          {"emitted", c.clip_emitted},
          {"engine_cycles", t.engine_cycles},
          {"engine_cycles_per_clipped", c.clip_clipped ? double(t.engine_cycles) / double(c.clip_clipped) : 0.0},
          {"engine_max_cycles", t.engine_max},
          {"input_wait_cycles", t.input_waits},
          {"input_wait_cycles_on_clipper", t.input_waits_engine}};
}

// The run of input triangles of the bound per window ("win bound"): the
// sphere's ring at 256 x 128, and far more than the pipeline buffers.
constexpr uint64_t kWindow = 512;

}  // namespace

int bench_main(int argc, char** argv) {
  CLI::App app{"rastersim bench: cycles per frame, simulation speed", "rastersim bench"};
  std::string json_path;
  std::vector<std::string> scenes = {"sphere",   "sphere:64x32", "sphere:256x128", "subpixel", "fill",
                                     "fan",      "mesh",         "clip-stress",    "zfight",   "textured",
                                     "phong-vs-gouraud", "transparency", "snakes"};
  int width = 640, height = 480;
  app.add_option("--json", json_path,
                 "also write the figures as JSON to this file (checked before the benchmark runs, written when it "
                 "is done)");
  app.add_option("--scenes", scenes, "built-in scenes to measure, comma- or space-separated (default: all)")
      ->delimiter(',');
  app.add_option("--width", width, "viewport width")->check(CLI::Range(1, 4096));
  app.add_option("--height", height, "viewport height")->check(CLI::Range(1, 4096));
  int fuzz_streams = 20;
  app.add_option("--fuzz-streams", fuzz_streams,
                 "the fuzzer's figures: this many mixed streams of campaign 1 and a quarter as many front-end "
                 "ones (0: none)")
      ->check(CLI::Range(0, 100000));
  int memory_size = 4096;
  app.add_option("--memory-size", memory_size,
                 "the memory figures' viewport: one triangle over SIZE x SIZE per engine (0: none)")
      ->check(CLI::Range(0, 4096));
  // argv[1] is "bench".
  try {
    app.parse(argc - 1, argv + 1);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  // The JSON file is checked and staged now: a path that cannot be written
  // fails before minutes of benchmark, not after.
  std::optional<rs::OutputFile> json_file;
  if (!json_path.empty()) {
    try {
      json_file.emplace(json_path);
    } catch (const rs::OutputPathError& e) {
      std::cerr << "rastersim bench: error: --json " << json_path << ": " << e.what() << "\n";
      return 1;
    }
  }

  nlohmann::json out = nlohmann::json::array();
  struct ClipRow {
    std::string name;
    rs::CoreCounts c;
    rs::ClipTiming t;
    uint64_t cycles;
  };
  std::vector<ClipRow> clip_rows;
  struct UnitRow {
    std::string name;
    uint64_t cycles;
    rs::CoreSim::TapCounts taps;     // the draw's own
    rs::CoreSim::UnitClocks clocks;  // the draw's own rising edges of each gated unit clock
  };
  std::vector<UnitRow> unit_rows;
  std::printf("rastersim bench, %dx%d (RTL without the checker; model alone)\n\n", width, height);
  std::printf("%-14s %6s %9s %7s %9s %9s %9s %8s %8s %8s %10s %10s %10s %12s\n", "scene", "tris", "fragments",
              "rows", "bound", "win bound", "cycles", "cyc/frag", "cyc/bnd", "cyc/win", "clear cyc", "draw Mc/s",
              "sim Mc/s", "model Mfrag/s");
  for (const std::string& name : scenes) {
    rs::ClipStream s;
    try {
      s = rs::build_scene(name, width, height);
    } catch (const std::exception& e) {
      std::cerr << "rastersim bench: error: " << e.what() << "\n";
      return 1;
    }
    const rs::fmt::cfg_t cfg = rs::make_cfg(s);
    const auto tris = rs::to_hardware(s, cfg);
    const rs::host::TexPacking tex = rs::texture_packing(s);

    rs::ModelCore model(cfg);
    if (!tex.writes.empty()) model.load_textures(tex);
    model.clear();
    // The bound per window: the input cut into runs of kWindow triangles, each
    // run's max(triangles, rows, fragments) summed (the model draws a beat
    // whole, so its counts after each beat give that triangle's rows and
    // fragments, its clipped pieces' included).
    uint64_t window_bound = 0, w_tris = 0, w_rows = 0, w_frags = 0;
    const auto close_window = [&] {
      window_bound += std::max({w_tris, model.counts().rows - w_rows, model.counts().fragments - w_frags});
      w_tris = 0, w_rows = model.counts().rows, w_frags = model.counts().fragments;
    };
    auto t0 = Clock::now();
    for (const auto& t : tris) {
      model.draw(t);
      if (t.kind == rs::fmt::beat_kind_e::BeatPrim && ++w_tris == kWindow) close_window();
    }
    const double model_s = since(t0);
    close_window();
    const rs::CoreCounts& mc = model.counts();

    rs::CoreSim sim(cfg);
    if (!tex.writes.empty()) sim.load_textures(tex);  // before the clock starts: not a draw's time
    t0 = Clock::now();
    const uint64_t clear = sim.clear();
    const double clear_s = since(t0);
    t0 = Clock::now();
    const rs::CoreSim::TapCounts taps_before = sim.tap_counts();
    const rs::CoreSim::UnitClocks clocks_before = sim.unit_clocks();
    const uint64_t cycles = sim.draw(tris);
    unit_rows.push_back({name, cycles, sim.tap_counts() - taps_before, sim.unit_clocks() - clocks_before});
    const double draw_s = since(t0);
    const double sim_s = clear_s + draw_s;

    const uint64_t bound = std::max({mc.fragments, mc.rows, mc.triangles_in});
    const double cpf = mc.fragments ? double(cycles) / double(mc.fragments) : 0.0;
    const double cpb = bound ? double(cycles) / double(bound) : 0.0;
    const double cpw = window_bound ? double(cycles) / double(window_bound) : 0.0;
    const double dcs = double(cycles) / draw_s / 1e6;        // the draw alone
    const double mcs = double(cycles + clear) / sim_s / 1e6;  // clear and draw
    const double mfs = double(mc.fragments) / model_s / 1e6;
    clip_rows.push_back({name, sim.counts(), sim.clip_timing(), cycles});
    std::printf("%-14s %6llu %9llu %7llu %9llu %9llu %9llu %8.4f %8.4f %8.4f %10llu %10.2f %10.2f %12.2f\n",
                name.c_str(), (unsigned long long)mc.triangles_in, (unsigned long long)mc.fragments,
                (unsigned long long)mc.rows, (unsigned long long)bound, (unsigned long long)window_bound,
                (unsigned long long)cycles, cpf, cpb, cpw, (unsigned long long)clear, dcs, mcs, mfs);
    out.push_back({{"scene", name},
                   {"width", width},
                   {"height", height},
                   {"triangles", mc.triangles_in},
                   {"triangles_drawn", mc.triangles_drawn},
                   {"fragments", mc.fragments},
                   {"rows", mc.rows},
                   {"spans", mc.spans},
                   {"structural_bound_cycles", bound},
                   {"window_bound_cycles", window_bound},
                   {"window_triangles", kWindow},
                   {"cycles", cycles},
                   {"clear_cycles", clear},
                   {"cycles_per_fragment", cpf},
                   {"cycles_per_bound", cpb},
                   {"clear_seconds", clear_s},
                   {"draw_seconds", draw_s},
                   {"draw_cycles_per_second", dcs * 1e6},
                   {"sim_cycles_per_second", mcs * 1e6},
                   {"model_fragments_per_second", mfs * 1e6},
                   {"model_seconds", model_s},
                   {"clipper", clip_json(clip_rows.back().c, clip_rows.back().t)}});
  }
  for (const auto& e : out)
    if (e.contains("scene") && e["scene"] == "snakes")
      std::printf("\nsnakes (the lecture's homework, one frame at t = 0): RTL %.3f s a frame (clear and draw; goal at most "
                  "1 s), %.4f cycles per bound (goal at most 1.10), the model %.3f s\n",
                  e["clear_seconds"].get<double>() + e["draw_seconds"].get<double>(), e["cycles_per_bound"].get<double>(),
                  e["model_seconds"].get<double>());
  std::printf(
      "\ncycles: the draw's; draw Mc/s: its cycles over its time; sim Mc/s: clear and draw cycles over their time.\n"
      "bound = max(fragments, rows, triangles). Goal: at most 1.02 cycles per fragment on large triangles (fill);\n"
      "the geometry front end (viewport, cull, setup) takes one triangle a clock: subpixel is bound by its input;\n"
      "sphere:256x128 by the rows and fragments of each ring's front faces (the span generator's row a clock,\n"
      "the fragment units' fragment a clock), which no whole-stream bound sees. win bound: the input cut into\n"
      "runs of %llu triangles (the sphere's ring at 256x128), max(triangles, rows, fragments) of each run summed:\n"
      "work moves between runs only as far as the pipeline buffers it, a few triangles and spans.\n",
      (unsigned long long)kWindow);

  // n as a share of a row's draw cycles.
  const auto share = [](uint64_t n, const UnitRow& r) {
    return 100.0 * double(n) / double(std::max<uint64_t>(r.cycles, 1));
  };
  // A table of one line per scene: cells(r, obj) prints the line's cells and
  // fills obj with their figures, which the scene's --json entry gets as key.
  const auto scene_lines = [&out, &unit_rows](const char* key, const auto& cells) {
    for (const UnitRow& r : unit_rows) {
      std::printf("%-14s", r.name.c_str());
      nlohmann::json obj = nlohmann::json::object();
      cells(r, obj);
      std::printf("\n");
      for (auto& e : out)
        if (e.contains("scene") && e["scene"] == r.name) e[key] = obj;
    }
  };

  // Where the cycles go: each unit of the tap list (rs_formats.def), the
  // share of the draw's clocks it was busy, and stalled (busy while its
  // output waits), from rs_core_taps' counters.
  std::printf("\nunits (RTL): busy%% / stalled%% of the draw's cycles\n%-14s", "scene");
  for (const auto& u : rs::fmt::TAP_UNITS) std::printf(" %15s", u.name);
  std::printf("\n");
  scene_lines("units", [&](const UnitRow& r, nlohmann::json& units) {
    for (int i = 0; i < rs::fmt::NUM_TAP_UNITS; ++i) {
      std::printf("     %5.1f / %4.1f", share(r.taps.busy[i], r), share(r.taps.stalled[i], r));
      units[rs::fmt::TAP_UNITS[i].name] = {{"busy_cycles", r.taps.busy[i]}, {"stalled_cycles", r.taps.stalled[i]}};
    }
  });
  std::printf(
      "\nbusy: the unit holds work (for rs_viewport and rs_setup: a triangle inside, or a token waiting at\n"
      "their gate); stalled: busy while its output waits on the next unit. A unit busy near 100%% and not\n"
      "stalled is the bound; a stalled one waits on a later unit.\n");

  // The gated unit clocks (rs_clock_gate): the share of the draw's clocks in
  // which each gate clocked its units (docs/units.md, "Gated unit clocks").
  using Clocks = rs::CoreSim::UnitClocks;
  std::printf("\ngated clocks (RTL): %% of the draw's cycles each gate clocked its units\n%-14s", "scene");
  for (const char* n : Clocks::NAMES) std::printf(" %9s", n);
  std::printf("\n");
  scene_lines("clocked_cycles", [&](const UnitRow& r, nlohmann::json& clocked) {
    for (int i = 0; i < Clocks::N; ++i) {
      std::printf(" %9.1f", share(r.clocks.edges[size_t(i)], r));
      clocked[Clocks::NAMES[size_t(i)]] = r.clocks.edges[size_t(i)];
    }
  });
  std::printf(
      "\nA gate clocks its units only in the clocks they have work: the fragment units' (texture, shade,\n"
      "blend) while they hold or are offered a fragment of a draw that uses them, the geometry units' while\n"
      "a beat enters, moves or leaves them. A unit the scene does not use: 0.\n");

  for (const char* kind : {"accept", "reject", "near", "corner"}) {
    const rs::ClipStream s = clipper_stream(kind, width, height);
    const rs::fmt::cfg_t cfg = rs::make_cfg(s);
    rs::CoreSim sim(cfg);
    sim.clear();
    const uint64_t cycles = sim.draw(rs::to_hardware(s, cfg));
    clip_rows.push_back({std::string("[") + kind + "]", sim.counts(), sim.clip_timing(), cycles});
    out.push_back({{"clipper_stream", kind},
                   {"cycles", cycles},
                   {"clipper", clip_json(clip_rows.back().c, clip_rows.back().t)}});
  }
  std::printf("\nclipper (RTL)\n%-14s %6s %7s %7s %7s %7s %9s %9s %9s %9s %9s %9s\n", "stream", "tris", "accept",
              "reject", "clipped", "emitted", "cycles", "cyc/tri", "eng cyc", "eng/clip", "eng max", "in waits");
  for (const ClipRow& r : clip_rows) {
    const double per = r.c.triangles_in ? double(r.cycles) / double(r.c.triangles_in) : 0.0;
    const double eng = r.c.clip_clipped ? double(r.t.engine_cycles) / double(r.c.clip_clipped) : 0.0;
    std::printf("%-14s %6llu %7llu %7llu %7llu %7llu %9llu %9.2f %9llu %9.2f %9llu %9llu\n", r.name.c_str(),
                (unsigned long long)r.c.triangles_in, (unsigned long long)r.c.clip_accepted,
                (unsigned long long)r.c.clip_rejected, (unsigned long long)r.c.clip_clipped,
                (unsigned long long)r.c.clip_emitted, (unsigned long long)r.cycles, per,
                (unsigned long long)r.t.engine_cycles, eng, (unsigned long long)r.t.engine_max,
                (unsigned long long)r.t.input_waits_engine);
  }
  std::printf(
      "\nA triangle trivially accepted or rejected is taken in the clock it arrives and costs the engine\n"
      "nothing (eng cyc 0); a clipped one holds the input for its engine cycles (in waits: clocks the input\n"
      "waited on the clipping engine). [accept] is no longer bound by triangle setup (17 clocks a triangle\n"
      "before it was pipelined), [reject] by the input (one a clock); [near] crosses one plane and leaves two\n"
      "triangles, and the engine's clocks bound it.\n");
  // Every row of the attribute table enabled against depth alone, on the sphere and on fill: the
  // fastest of a few draws each. (The scenes' own draws enable depth and colour.)
  std::printf("\nattributes (the fastest of 3 draws each)\n%-8s %-12s %6s %9s %9s %10s %12s\n", "scene",
              "attributes", "rows", "fragments", "cycles", "draw Mc/s", "model Mfrag/s");
  for (const char* scene : {"sphere", "fill"}) {
    double all_mcs = 0.0, all_model = 0.0;
    for (const bool only_z : {false, true}) {
      rs::ClipStream s = rs::build_scene(scene, width, height);
      if (only_z) s.first_state().attrs = {"depth"};
      else        s.first_state().attrs.clear();  // every row
      const rs::fmt::cfg_t cfg = rs::make_cfg(s);
      const auto beats = rs::to_hardware(s, cfg);
      double best_draw = 1e30, best_model = 1e30;
      uint64_t cycles = 0, frags = 0;
      for (int k = 0; k < 3; ++k) {
        rs::CoreSim sim(cfg);
        sim.clear();
        auto t0 = Clock::now();
        cycles = sim.draw(beats);
        best_draw = std::min(best_draw, since(t0));
        rs::ModelCore model(cfg);
        model.clear();
        t0 = Clock::now();
        for (const auto& b : beats) model.draw(b);
        best_model = std::min(best_model, since(t0));
        frags = model.counts().fragments;
      }
      const double mcs = double(cycles) / best_draw / 1e6;
      const double mfs = double(frags) / best_model / 1e6;
      if (!only_z) all_mcs = mcs, all_model = mfs;
      const int rows = int(__builtin_popcountll(rs::attr_rows(s.first_state())));
      char ratio[64] = "";
      if (only_z) std::snprintf(ratio, sizeof ratio, "   (RTL %.2fx, model %.2fx)", mcs / all_mcs, mfs / all_model);
      std::printf("%-8s %-12s %6d %9llu %9llu %10.2f %12.2f%s\n", scene, only_z ? "depth only" : "all", rows,
                  (unsigned long long)frags, (unsigned long long)cycles, mcs, mfs, ratio);
      out.push_back({{"attributes_stream", only_z ? "depth only" : "all"},
                     {"attributes_scene", scene},
                     {"rows", rows},
                     {"fragments", frags},
                     {"cycles", cycles},
                     {"draw_cycles_per_second", mcs * 1e6},
                     {"model_fragments_per_second", mfs * 1e6}});
    }
  }
  if (fuzz_streams > 0 && rs::bench_fuzz(fuzz_streams, out) != 0) return 1;
  if (memory_size > 0 && rs::bench_memory(memory_size, out) != 0) return 1;
  if (json_file) {
    try {
      rs::write_json(json_file->path(), out);
      json_file->commit();
    } catch (const std::exception& e) {
      std::cerr << "rastersim bench: error: --json " << json_path << ": " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}
