// rastersim report cycles: where the cycles of a scene go, and what each
// leave-out saves.
//
// For the scene: cycles per frame against the structural bound
// max(triangles, rows, fragments); each unit's busy, stalled and idle
// clocks (rs_core_taps' counters, a stacked bar chart); the simulation speed
// of the RTL alone, with the stage checker, with a waveform of the whole
// draw, and the model's; and every saving a scene can take, each measured
// against a run with it switched off: trivial accept and reject in the
// clipper (cfg_t.no_trivial), back-face culling, the depth test rejecting
// fragments before the colour write, the attributes a draw does not use,
// and objects outside the view never sent (Scene::leave_out_unseen), their
// textures never loaded.
// Writes report.md, units.csv, savings.csv, report.json, units.png and
// savings.png into --out, all or nothing.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core_sim.hpp"
#include "host/object.hpp"
#include "host/scenes.hpp"
#include "host/texture.hpp"
#include "host/to_hardware.hpp"
#include "interrupt.hpp"
#include "output/output_dir.hpp"
#include "output/progress.hpp"
#include "output/stats.hpp"
#include "report/common.hpp"
#include "report/plot.hpp"
#include "report/report.hpp"
#include "stage_checker.hpp"

namespace rs::report {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

const std::set<std::string> kFiles = {"report.md", "report.json", "units.csv", "savings.csv", "units.png",
                                      "savings.png"};


// One RTL run of a stream from a cleared frame.
struct Run {
  uint64_t cycles = 0, clear = 0, texture_load = 0;
  double seconds = 0.0;  // the draw's
  CoreCounts counts;
  CoreSim::TapCounts taps;
  Frame frame;
  bool checked = false, bit_exact = false;  // with the stage checker
  std::string mismatch;
};

Run run_rtl(const ClipStream& s, const fmt::cfg_t& cfg, bool check = false, const WaveWindow& wave = {}) {
  const auto beats = to_hardware(s, cfg);
  const host::TexPacking tex = texture_packing(s);
  Run r;
  CoreSim sim(cfg, wave);
  if (!tex.writes.empty()) r.texture_load = sim.load_textures(tex);
  r.clear = sim.clear();
  std::optional<StageChecker> checker;
  if (check) checker.emplace(cfg, [&sim] { return sim.cycle(); }, StageChecker::OnMismatch::KeepGoing);
  if (checker && !tex.writes.empty()) checker->load_textures(tex);
  const CoreSim::TapCounts before = sim.tap_counts();
  const auto t0 = Clock::now();
  r.cycles = sim.draw(beats, checker ? &*checker : nullptr);
  r.seconds = since(t0);
  r.taps = sim.tap_counts() - before;
  r.counts = sim.counts();
  r.frame = sim.frame();
  if (checker) {
    checker->finish();
    r.checked = true;
    const Frame mf = checker->model().frame();
    if (const auto& m = checker->first_mismatch()) r.mismatch = m->what();
    r.bit_exact = r.mismatch.empty() && mf.color == r.frame.color && mf.depth == r.frame.depth &&
                  checker->model().counts() == r.counts;
    if (r.mismatch.empty() && !r.bit_exact) r.mismatch = "the frames or the counts differ";
  }
  return r;
}

double model_seconds(const ClipStream& s, const fmt::cfg_t& cfg, CoreCounts* counts = nullptr) {
  const auto beats = to_hardware(s, cfg);
  ModelCore m(cfg);
  if (const host::TexPacking tex = texture_packing(s); !tex.writes.empty()) m.load_textures(tex);
  m.clear();
  const auto t0 = Clock::now();
  for (const auto& b : beats) m.draw(b);
  const double sec = since(t0);
  if (counts) *counts = m.counts();
  return sec;
}

// The stream with every draw's state changed by f.
ClipStream with_states(ClipStream s, const std::function<void(DrawState&)>& f) {
  s.first_state();  // at least one draw
  for (Draw& d : s.draws) f(d.state);
  return s;
}

bool same_image(const Frame& a, const Frame& b) { return a.color == b.color && a.depth == b.depth; }

struct Saving {
  std::string name, label, how, off_how;  // label: its bar's name
  uint64_t cycles_on = 0, cycles_off = 0;
  double rtl_on = 0, rtl_off = 0, model_on = 0, model_off = 0;
  std::string what_on, what_off;  // the work the saving removes, counted both ways
  bool same_frame = true;         // the saving leaves the frame as it is
  bool frame_matters = true;      // false where the frame may differ (the depth test)
  int64_t saved_cycles() const { return int64_t(cycles_off) - int64_t(cycles_on); }
};

// A saving from its two runs: with it (on) and switched off.
Saving compare(std::string name, std::string label, std::string how, std::string off_how, const Run& on,
               const Run& off) {
  Saving v;
  v.name = std::move(name);
  v.label = std::move(label);
  v.how = std::move(how);
  v.off_how = std::move(off_how);
  v.cycles_on = on.cycles;
  v.cycles_off = off.cycles;
  v.rtl_on = on.seconds;
  v.rtl_off = off.seconds;
  v.same_frame = same_image(on.frame, off.frame);
  return v;
}

}  // namespace

int cycles(int argc, char** argv) {
  CLI::App app{"rastersim report cycles: where the cycles go, and what each leave-out saves"};
  std::string scene = "sphere", out_dir, size = "640x480";
  bool overwrite = false, no_wave = false;
  app.add_option("--scene", scene, "the scene (see rastersim render --help)");
  app.add_option("--out", out_dir, "output folder, replaced as a whole when the report is done")->required();
  app.add_option("--size", size, "viewport WxH");
  app.add_flag("--no-wave", no_wave, "leave out the run with a waveform of the whole draw");
  app.add_flag("--overwrite", overwrite, "replace --out even if it holds files rastersim did not write");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  int W = 0, H = 0;
  if (!parse_viewport(size, W, H)) return 2;
  ClipStream s;
  try {
    s = build_scene(scene, W, H);
  } catch (const std::invalid_argument& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 2;
  }
  std::optional<OutputDir> out;
  if (!open_report_dir(out, out_dir, kFiles, overwrite)) return 1;

  try {
    const fmt::cfg_t cfg = make_cfg(s);
    Progress progress("cycles " + scene, 12, "runs");
    int step = 0;
    auto next = [&](const std::string& what) {
      throw_if_interrupted();
      progress.set_label("cycles " + scene + ": " + what);
      progress.update(uint64_t(step++));
    };

    // ---- The scene as it is: RTL alone, with the checker, with a waveform; the model
    next("RTL");
    const Run base = run_rtl(s, cfg);
    next("RTL with the stage checker");
    const Run checked = run_rtl(s, cfg, true);
    double wave_seconds = -1.0;
    uint64_t wave_bytes = 0;
    if (!no_wave) {
      next("RTL with a waveform");
      WaveWindow w;
      w.path = out->path("whole_draw.fst");
      w.first = 0;
      w.last = UINT64_MAX;
      const Run traced = run_rtl(s, cfg, false, w);
      wave_seconds = traced.seconds;
      std::error_code ec;
      wave_bytes = fs::file_size(w.path, ec);
      fs::remove(w.path, ec);  // measured, not kept
    }
    next("model");
    CoreCounts mc;
    const double model_s = model_seconds(s, cfg, &mc);
    const uint64_t bound = std::max({base.counts.fragments, base.counts.rows, base.counts.triangles_in});

    // ---- The savings, each against a run with it switched off
    std::vector<Saving> savings;
    {
      next("trivial accept and reject off");
      fmt::cfg_t all = cfg;
      all.no_trivial = 1;
      const Run off = run_rtl(s, all);
      Saving v = compare("trivial accept and reject", "trivial accept/reject",
                         "outcodes in the clipper's first clock",
                         "every triangle through the clipping engine (cfg_t.no_trivial)", base, off);
      v.what_on = std::to_string(base.counts.clip_clipped) + " clipped";
      v.what_off = std::to_string(off.counts.clip_clipped) + " clipped";
      savings.push_back(v);
    }
    {
      next("back-face culling on and off");
      const ClipStream on_s = with_states(s, [](DrawState& d) { d.cull = fmt::cull_mode_e::CullBack; });
      const ClipStream off_s = with_states(s, [](DrawState& d) { d.cull = fmt::cull_mode_e::CullNone; });
      const Run on = run_rtl(on_s, cfg), off = run_rtl(off_s, cfg);
      Saving v = compare("back-face culling", "back-face culling",
                         "cull mode back: rs_cull drops back faces",
                         "cull mode none", on, off);
      v.model_on = model_seconds(on_s, cfg);
      v.model_off = model_seconds(off_s, cfg);
      v.what_on = std::to_string(on.counts.triangles_drawn) + " triangles set up, " +
                  std::to_string(on.counts.fragments) + " fragments";
      v.what_off = std::to_string(off.counts.triangles_drawn) + " triangles set up, " +
                   std::to_string(off.counts.fragments) + " fragments";
      savings.push_back(v);
    }
    {
      next("depth test on and off");
      const ClipStream off_s = with_states(s, [](DrawState& d) {
        d.depth_test = true;
        d.depth_func = fmt::depth_func_e::DepthAlways;
      });
      const Run off = run_rtl(off_s, cfg);
      Saving v = compare("the depth test rejecting fragments", "depth test",
                         "the scene's depth test, before the colour write",
                         "depth function ALWAYS: every fragment written", base, off);
      v.what_on = std::to_string(base.counts.depth_pass) + " colour writes";
      v.what_off = std::to_string(off.counts.depth_pass) + " colour writes";
      v.frame_matters = false;
      savings.push_back(v);
    }
    {
      next("unused attributes off and on");
      // What a Gouraud-shaded draw reads: depth and colour; everything else is the saving.
      const ClipStream on_s = with_states(s, [](DrawState& d) { d.attrs = {"depth", "color"}; });
      const ClipStream off_s = with_states(s, [](DrawState& d) { d.attrs.clear(); });
      const Run on = run_rtl(on_s, cfg), off = run_rtl(off_s, cfg);
      Saving v = compare("attributes a draw does not use", "unused attributes",
                         "only depth and colour enabled",
                         "every row of the attribute table enabled", on, off);
      v.model_on = model_seconds(on_s, cfg);
      v.model_off = model_seconds(off_s, cfg);
      uint64_t en = 0;
      for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) en += (attr_rows(on_s.first_state()) >> k) & 1;
      v.what_on = std::to_string(en) + " of " + std::to_string(fmt::NUM_ATTRS) + " rows interpolated";
      v.what_off = std::to_string(fmt::NUM_ATTRS) + " of " + std::to_string(fmt::NUM_ATTRS) + " rows interpolated";
      savings.push_back(v);
    }
    {
      next("objects outside the view");
      // The sphere scene with three copies of its sphere outside the view
      // (behind the camera, beside the view, beyond the back plane), each
      // with a texture of its own: left out, a copy is not sent and its
      // texture not loaded (leave_out_unused_textures). The cycles here are
      // the texture load's and the draw's.
      Scene sc = sphere_scene(W, H);
      const Object base_obj = sc.objects.front();
      int k = 0;
      for (const glm::vec3 off : {glm::vec3(0.0f, 0.0f, 10.0f) + sc.camera.wEye, glm::vec3(200.0f, 0.0f, 0.0f),
                                  glm::vec3(0.0f, 0.0f, -500.0f)}) {
        Object o = base_obj;
        o.transform.pos = off;
        o.texture.combine = fmt::tex_combine_e::TexModulate;
        o.texture.texture = size_t(k);
        sc.textures.push_back(std::make_shared<const host::Texture>(
            host::checker_texture(8, 8, 16, 0xFF000000u | (0x40u << (8 * k)), 0xFFFFFFFFu)));
        sc.objects.push_back(o);
        ++k;
      }
      sc.leave_out_unseen = true;
      const ClipStream on_s = sc.Render(W, H);
      sc.leave_out_unseen = false;
      const ClipStream off_s = sc.Render(W, H);
      Run on = run_rtl(on_s, make_cfg(on_s)), off = run_rtl(off_s, make_cfg(off_s));
      on.cycles += on.texture_load;
      off.cycles += off.texture_load;
      Saving v = compare("objects outside the view never sent, their textures never loaded", "objects out of view",
                         "the host's bounding-sphere test (Scene::leave_out_unseen), on the sphere with three "
                         "textured copies out of view; cycles: texture load and draw",
                         "every object sent (the clipper rejects them triangle by triangle) and every texture loaded",
                         on, off);
      v.model_on = model_seconds(on_s, make_cfg(on_s));
      v.model_off = model_seconds(off_s, make_cfg(off_s));
      v.what_on = std::to_string(on.counts.triangles_in) + " triangles sent, " +
                  std::to_string(on_s.objects_left_out) + " objects and " + std::to_string(on_s.textures_left_out) +
                  " textures left out, " + std::to_string(on.texture_load) + " load cycles";
      v.what_off = std::to_string(off.counts.triangles_in) + " triangles sent, " +
                   std::to_string(off.texture_load) + " load cycles";
      savings.push_back(v);
    }
    progress.update(uint64_t(step));
    progress.finish();

    // ---- Units: busy (not stalled), stalled, idle
    BarChart units;
    units.title = "Where the cycles go: " + scene + ", " + std::to_string(base.cycles) + " cycles";
    units.xlabel = "cycles of the draw";
    units.segments = {"busy", "stalled (output waits)", "idle"};
    units.colors = {2, 3, 7};
    std::ofstream ucsv(out->path("units.csv"));
    ucsv << "unit,busy_cycles,stalled_cycles,idle_cycles,cycles\n";
    nlohmann::json junits = nlohmann::json::array();
    for (int i = 0; i < fmt::NUM_TAP_UNITS; ++i) {
      const uint64_t busy = base.taps.busy[i], stall = base.taps.stalled[i];
      const uint64_t idle = base.cycles > busy ? base.cycles - busy : 0;
      units.categories.push_back(fmt::TAP_UNITS[i].name);
      units.values.push_back({double(busy - stall), double(stall), double(idle)});
      ucsv << fmt::TAP_UNITS[i].name << "," << busy - stall << "," << stall << "," << idle << "," << base.cycles << "\n";
      junits.push_back({{"unit", fmt::TAP_UNITS[i].name}, {"busy", busy - stall}, {"stalled", stall}, {"idle", idle}});
    }
    ucsv.close();
    write_stacked_bars_png(out->path("units.png"), units);

    BarChart sav;
    sav.title = "What each leave-out saves (" + scene + ")";
    sav.xlabel = "cycles of the draw";
    sav.segments = {"with the saving", "extra without it"};
    sav.colors = {4, 5};
    std::ofstream scsv(out->path("savings.csv"));
    scsv << "saving,cycles_on,cycles_off,saved_cycles,rtl_seconds_on,rtl_seconds_off,model_seconds_on,"
            "model_seconds_off,same_frame\n";
    nlohmann::json jsav = nlohmann::json::array();
    bool all_nonneg = true;
    for (const Saving& v : savings) {
      sav.categories.push_back(v.label);
      sav.values.push_back({double(v.cycles_on), double(std::max<int64_t>(v.saved_cycles(), 0))});
      all_nonneg = all_nonneg && v.saved_cycles() >= 0;
      scsv << '"' << v.name << "\"," << v.cycles_on << "," << v.cycles_off << "," << v.saved_cycles() << "," << v.rtl_on
           << "," << v.rtl_off << "," << v.model_on << "," << v.model_off << "," << (v.same_frame ? 1 : 0) << "\n";
      jsav.push_back({{"saving", v.name},          {"cycles_on", v.cycles_on},   {"cycles_off", v.cycles_off},
                      {"saved_cycles", v.saved_cycles()}, {"rtl_seconds_on", v.rtl_on}, {"rtl_seconds_off", v.rtl_off},
                      {"model_seconds_on", v.model_on},   {"model_seconds_off", v.model_off},
                      {"same_frame", v.same_frame},       {"frame_must_match", v.frame_matters}});
    }
    scsv.close();
    if (!ucsv || !scsv) throw std::runtime_error("cannot write the CSV files in " + out_dir);
    write_stacked_bars_png(out->path("savings.png"), sav);

    // ---- report.md
    const double mcs = double(base.cycles) / base.seconds / 1e6;
    std::ofstream md(out->path("report.md"));
    md << "# Where the cycles go: " << scene << ", " << W << "x" << H << "\n\n";
    md << "| | cycles |\n| --- | --- |\n";
    md << "| clear (the fast clear: a tile of " << fmt::CLEAR_TILE_DIM << "x" << fmt::CLEAR_TILE_DIM << " a clock) | "
       << base.clear << " |\n";
    md << "| draw | " << base.cycles << " |\n";
    md << "| structural bound max(triangles " << base.counts.triangles_in << ", rows " << base.counts.rows
       << ", fragments " << base.counts.fragments << ") | " << bound << " |\n";
    md << "| draw / bound | " << fmt_num(double(base.cycles) / double(std::max<uint64_t>(bound, 1)), 4) << " |\n\n";
    md << "## Units\n\nEach unit of the tap list: *busy* it holds work, *stalled* busy while its output waits on the "
          "next unit, *idle* nothing to do (rs_core_taps' counters). A unit busy nearly all the draw and not stalled "
          "is what bounds it.\n\n";
    md << "| unit | busy | stalled | idle |\n| --- | --- | --- | --- |\n";
    for (int i = 0; i < fmt::NUM_TAP_UNITS; ++i) {
      const uint64_t busy = base.taps.busy[i], stall = base.taps.stalled[i];
      auto pct = [&](uint64_t v) { return fmt_num(100.0 * double(v) / double(std::max<uint64_t>(base.cycles, 1)), 3) + " %"; };
      md << "| " << fmt::TAP_UNITS[i].name << " | " << pct(busy - stall) << " | " << pct(stall) << " | "
         << pct(base.cycles - std::min(busy, base.cycles)) << " |\n";
    }
    md << "\n![](units.png)\n\n## Simulation speed\n\n| run | seconds | Mcycles/s | against the RTL alone |\n"
          "| --- | --- | --- | --- |\n";
    md << "| RTL alone | " << fmt_num(base.seconds) << " | " << fmt_num(mcs) << " | 1 |\n";
    md << "| RTL with the stage checker (RTL = model: " << (checked.bit_exact ? "yes" : "**no**") << ") | "
       << fmt_num(checked.seconds) << " | " << fmt_num(double(checked.cycles) / checked.seconds / 1e6) << " | "
       << fmt_num(base.seconds / checked.seconds, 3) << " |\n";
    if (wave_seconds >= 0.0)
      md << "| RTL with a waveform of the whole draw (" << fmt_num(double(wave_bytes) / 1e6, 3) << " MB FST) | "
         << fmt_num(wave_seconds) << " | " << fmt_num(double(base.cycles) / wave_seconds / 1e6) << " | "
         << fmt_num(base.seconds / wave_seconds, 3) << " |\n";
    md << "| model alone (" << fmt_num(double(mc.fragments) / model_s / 1e6, 3) << " M fragments/s) | " << fmt_num(model_s)
       << " | - | " << fmt_num(base.seconds / model_s, 3) << " |\n\n";
    md << "Absolute speeds differ between machines; the ratios in the last column hold on one.\n\n";
    md << "## What each leave-out saves\n\nEach saving against a run with it switched off (the same scene, the same "
          "frame unless said).\n\n";
    md << "| saving | how | switched off | cycles | cycles off | saved | RTL s | RTL s off | model s | model s off "
          "| work | work off | same frame |\n";
    md << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const Saving& v : savings)
      md << "| " << v.name << " | " << v.how << " | " << v.off_how << " | " << v.cycles_on << " | " << v.cycles_off
         << " | " << v.saved_cycles() << " | " << fmt_num(v.rtl_on, 3) << " | " << fmt_num(v.rtl_off, 3) << " | "
         << (v.model_on > 0 ? fmt_num(v.model_on, 3) : "-") << " | " << (v.model_off > 0 ? fmt_num(v.model_off, 3) : "-")
         << " | " << v.what_on << " | " << v.what_off << " | "
         << (v.same_frame ? "yes" : v.frame_matters ? "**no**" : "no (expected: every fragment written)") << " |\n";
    md << "\nNothing after the depth test costs a clock yet (the colour write takes a fragment a clock), so the "
          "depth test saves colour-memory writes, not cycles; the texture, shading and blending units will sit "
          "after it. Disabled attributes save simulation time, not cycles (every unit moves a primitive a clock "
          "whatever it carries).\n\n![](savings.png)\n";
    md.close();
    if (!md) throw std::runtime_error("cannot write " + out->path("report.md"));

    bool frames_ok = true;
    for (const Saving& v : savings) frames_ok = frames_ok && (v.same_frame || !v.frame_matters);
    nlohmann::json j;
    j["report"] = "cycles";
    j["scene"] = scene;
    j["width"] = W;
    j["height"] = H;
    j["cycles"] = base.cycles;
    j["clear_cycles"] = base.clear;
    j["bound"] = bound;
    j["bit_exact"] = checked.bit_exact;
    j["units"] = junits;
    j["speed"] = {{"rtl_seconds", base.seconds},
                  {"rtl_checker_seconds", checked.seconds},
                  {"rtl_wave_seconds", wave_seconds >= 0.0 ? nlohmann::json(wave_seconds) : nlohmann::json()},
                  {"model_seconds", model_s}};
    j["savings"] = jsav;
    j["files"] = {"report.md", "report.json", "units.csv", "savings.csv", "units.png", "savings.png"};
    write_json(out->path("report.json"), j);
    out->commit();
    std::cout << "rastersim report: " << fs::path(out_dir).string() << "/report.md\n";
    if (!checked.bit_exact) {
      std::cerr << "rastersim: RTL and model differ: " << checked.mismatch << "\n";
      return 3;
    }
    if (!all_nonneg || !frames_ok) {
      std::cerr << "rastersim: a saving costs cycles or changes the frame (see report.md)\n";
      return 6;
    }
    return 0;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rs::report
