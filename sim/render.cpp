// rastersim render: host stage, engines, comparison, outputs.
#include "render.hpp"

#include "host/to_hardware.hpp"
#include "wave_view.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "host/scene_file.hpp"
#include "host/scenes.hpp"
#include "host/triangle_file.hpp"
#include "interrupt.hpp"
#include "output/images.hpp"
#include "output/output_dir.hpp"
#include "output/progress.hpp"
#include "output/stats.hpp"
#include "report/common.hpp"
#include "stage_checker.hpp"

namespace rs {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One draw: its state, the attributes and units it used, what it drew.
nlohmann::json draw_json(const DrawCounts& d) {
  const fmt::draw_state_t& s = d.state;
  nlohmann::json attrs = nlohmann::json::array();
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
    if (attr_enabled(s, k)) attrs.push_back(fmt::ATTR_NAME[k]);
  std::string cwrite;
  for (int c = 0; c < 4; ++c)
    if ((s.color_write >> c) & 1) cwrite += "rgba"[c];
  nlohmann::json units = nlohmann::json::array();
  if (s.depth_test) units.push_back("depth_test");
  if (s.depth_write) units.push_back("depth_write");
  if (s.color_write) units.push_back("color_write");
  const bool tex = s.tex_combine != fmt::tex_combine_e::TexOff;
  if (tex) units.push_back("texture");
  const bool shaded = shades_per_pixel(s);
  if (shaded) units.push_back("shading");
  if (s.blend.en) units.push_back("blend");
  auto rgb = [](const fmt::shade_rgb_t& c) { return nlohmann::json::array({c.r, c.g, c.b}); };
  nlohmann::json shading = {{"mode", fmt::to_string(s.shade.mode)}};
  if (shaded) {
    shading["kd"] = s.shade.kd_from_base ? nlohmann::json("base") : rgb(s.shade.kd);
    shading["ks"] = rgb(s.shade.ks);
    shading["ambient"] = rgb(s.shade.ambient);
    shading["le"] = rgb(s.shade.le);
    shading["shine"] = s.shade.shine;
  }
  nlohmann::json blend = nullptr;
  if (s.blend.en)
    blend = {{"src_rgb", fmt::to_string(s.blend.src_rgb)},
             {"dst_rgb", fmt::to_string(s.blend.dst_rgb)},
             {"src_a", fmt::to_string(s.blend.src_a)},
             {"dst_a", fmt::to_string(s.blend.dst_a)}};
  nlohmann::json texture = nullptr;
  if (tex)
    texture = {{"combine", fmt::to_string(s.tex_combine)},
               {"texture", s.sampler.tex},
               {"filter", fmt::to_string(s.sampler.filter)},
               {"wrap_u", fmt::to_string(s.sampler.wrap_u)},
               {"wrap_v", fmt::to_string(s.sampler.wrap_v)},
               {"size", std::to_string(1u << s.tex.log2_w) + "x" + std::to_string(1u << s.tex.log2_h)}};
  return {{"draw_id", s.draw_id},
          {"state",
           {{"cull", fmt::to_string(s.cull_mode)},
            {"depth_test", bool(s.depth_test)},
            {"depth_func", fmt::to_string(s.depth_func)},
            {"depth_write", bool(s.depth_write)},
            {"color_write", cwrite.empty() ? "none" : cwrite},
            {"projection", fmt::to_string(s.tex.proj)},
            {"texture", texture},
            {"blend", blend},
            {"shading", shading}}},
          {"attributes", attrs},
          {"units", units},
          {"triangles_in", d.triangles_in},
          {"triangles_culled", d.culled},
          {"triangles_drawn", d.triangles_drawn},
          {"fragments", d.fragments},
          {"fragments_textured", d.textured},
          {"depth_pass", d.depth_pass},
          {"depth_fail", d.depth_fail},
          {"fragments_blended", d.blended},
          {"fragments_shaded", d.shaded},
          // What the draw's units left out: a depth read per fragment without
          // the depth test, a destination read per passed fragment without blending.
          {"skipped", {{"shading", d.fragments - d.shaded},
                       {"depth_reads", s.depth_test ? 0 : d.fragments},
                       {"destination_reads", d.depth_pass - d.blended}}}};
}

nlohmann::json draws_json(const CoreCounts& c) {
  nlohmann::json a = nlohmann::json::array();
  for (const DrawCounts& d : c.draws) a.push_back(draw_json(d));
  return a;
}

nlohmann::json counts_json(const CoreCounts& c) {
  return {{"draws", draws_json(c)},
          {"triangles_in", c.triangles_in},
          {"triangles_trivially_accepted", c.clip_accepted},
          {"triangles_trivially_rejected", c.clip_rejected},
          {"triangles_clipped", c.clip_clipped},
          {"triangles_emitted_by_clipper", c.clip_emitted},
          {"triangles_dropped_range", c.dropped_range},
          {"triangles_culled_zero_area", c.culled_zero}, {"triangles_culled_back", c.culled_back},
          {"triangles_dropped_offscreen", c.dropped_box}, {"triangles_drawn", c.triangles_drawn},
          {"rows", c.rows},                      {"spans", c.spans},
          {"fragments", c.fragments},            {"depth_pass", c.depth_pass},
          {"fragments_textured", c.textured},     {"texels_fetched", c.texels},
          {"depth_fail", c.depth_fail},
          {"fragments_blended", c.blended},
          {"fragments_shaded", c.shaded}};
}

}  // namespace

nlohmann::json left_out_json(const ClipStream& s) {
  return {{"objects", s.objects_left_out},
          {"triangles", s.triangles_left_out},
          {"textures", s.textures_left_out},
          {"texels", s.texels_left_out},
          {"texture_load_cycles_saved", s.texels_left_out + s.textures_left_out}};
}

namespace {

// The process's peak resident memory so far (Linux's ru_maxrss, in KiB).
uint64_t peak_rss_bytes() {
  struct rusage ru {};
  ::getrusage(RUSAGE_SELF, &ru);
  return uint64_t(ru.ru_maxrss) * 1024;
}

void write_frame(OutputDir& out, const Frame& f) {
  write_color_png(out.path("color.png"), f);
  write_depth(out.path("depth.tif"), f);
  write_u32_image(out.path("ids.tif"), f.width, f.height, f.ids);
  write_u32_image(out.path("overdraw.tif"), f.width, f.height, f.overdraw);
  write_heatmap_png(out.path("overdraw.png"), f.width, f.height, f.overdraw);
}

// stats.json, last: it lists every file of the folder, itself included.
void write_stats(OutputDir& out, nlohmann::json& stats) {
  std::vector<std::string> files = out.staged_names();
  files.push_back("stats.json");
  std::sort(files.begin(), files.end());
  stats["files"] = files;
  write_json(out.path("stats.json"), stats);
}

// Runs the RTL again, without the checker, tracing cycles [first, last] to
// path: the simulation is deterministic, so the replay shows the same cycles.
void replay_with_wave(const fmt::cfg_t& cfg, const std::vector<fmt::clip_beat_t>& tris,
                      const host::TexPacking& tex, const StallPlan& stalls, const std::string& path, uint64_t first,
                      uint64_t last) {
  WaveWindow w;
  w.path = path;
  w.first = first;
  w.last = last;
  CoreSim sim(cfg, w);
  if (!tex.writes.empty()) sim.load_textures(tex);
  sim.clear();
  try {
    sim.draw(tris, nullptr, stalls);
  } catch (const WatchdogError&) {
    // the stuck run ends here again, with its last cycles traced
  } catch (const AssertionError&) {
    // and so does one in which an assertion fired
  }
}

namespace fs = std::filesystem;

// The names a run of `render` may leave in its --out folder.
const std::set<std::string> kFolderFiles = {"color.png",    "depth.tif",    "ids.tif",     "overdraw.tif",
                                            "overdraw.png", "diff.png",     "mismatch.fst", "watchdog.fst",
                                            "assertion.fst", "stats.json"};

// Whether a file in an existing --out folder is rastersim's: one of the
// names above, or one that the run which made the folder listed in its
// stats.json (a --wave or --dump-triangles file put into the folder).
std::function<bool(const std::string&)> rastersim_files(const fs::path& dir) {
  return files_of_earlier_run(dir, "stats.json", kFolderFiles);
}

// The files a render reads, as far as they are known before it reads them:
// the --triangles file, or the --scene file and what it names.
InputFiles render_inputs(const RenderOptions& opt) {
  if (!opt.triangles.empty()) {
    InputFiles in;
    in.add(opt.triangles, "the --triangles file this run reads");
    return in;
  }
  return is_scene_file_name(opt.scene) ? scene_file_inputs(opt.scene) : InputFiles{};
}

// Every file a run writes, staged until the run commits them together. No
// output may name a file the run reads (InputFiles).
class RunOutputs {
 public:
  explicit RunOutputs(const RenderOptions& opt) : inputs_(render_inputs(opt)) {
    try {
      dir_.emplace(opt.out_dir, rastersim_files(fs::absolute(opt.out_dir).lexically_normal()), opt.overwrite,
                   inputs_);
    } catch (const OutputPathError& e) {
      throw OutputPathError("--out " + opt.out_dir + ": " + e.what());
    }
    dump_ = place("--dump-triangles", opt.dump_triangles, dump_file_);
    wave_ = place("--wave", opt.wave.path, wave_file_);
    // The trace's GTKWave save file beside it: NAME.fst -> NAME.gtkw.
    if (!opt.wave.path.empty()) {
      const fs::path w(opt.wave.path);
      const fs::path g = fs::path(w).replace_extension(".gtkw");
      if (g == w) throw OutputPathError("--wave " + opt.wave.path + ": its save file would be the trace itself");
      gtkw_final_ = fs::absolute(g).lexically_normal().string();
      wave_final_ = fs::absolute(w).lexically_normal().string();
      gtkw_ = place("--wave", g.string(), gtkw_file_);
    }
  }
  const std::string& gtkw_path() const { return gtkw_; }     // staging path of the save file
  const std::string& wave_final() const { return wave_final_; }  // where the trace will be

  OutputDir& dir() { return *dir_; }
  const std::string& dump_path() const { return dump_; }  // where to write, empty if not asked for
  const std::string& wave_path() const { return wave_; }

  // The files the input named, read by the host stage (a triangle file's
  // texture images): refused as outputs too, before anything is written.
  void add_inputs(const ClipStream& stream, const RenderOptions& opt) {
    const InputFiles more = texture_file_inputs(
        stream, "a texture image that " + (opt.triangles.empty() ? "the scene " + opt.scene : opt.triangles) + " names");
    const auto named = [&](const char* flag, const std::string& path, std::optional<OutputFile>& f) {
      try {
        if (f) f->add_inputs(more);
      } catch (const OutputPathError& e) {
        throw OutputPathError(std::string(flag) + " " + path + ": " + e.what());
      }
    };
    try {
      dir_->add_inputs(more);
    } catch (const OutputPathError& e) {
      throw OutputPathError("--out " + opt.out_dir + ": " + e.what());
    }
    named("--dump-triangles", opt.dump_triangles, dump_file_);
    named("--wave", opt.wave.path, wave_file_);
    named("--wave", opt.wave.path, gtkw_file_);
  }

  // Publishes everything, with the stop signals held off so that a signal
  // cannot leave half of the set published.
  void commit() {
    const StopSignalsHeld held;
    dir_->commit();
    if (dump_file_) dump_file_->commit();
    if (wave_file_) wave_file_->commit();
    if (gtkw_file_) gtkw_file_->commit();
  }

 private:
  // A file named by its own flag: into the folder if it names a file
  // directly in it, else beside its final path.
  std::string place(const char* flag, const std::string& path, std::optional<OutputFile>& file) {
    if (path.empty()) return {};
    if (fs::path(path).filename().empty())
      throw OutputPathError(std::string(flag) + " " + path + ": names a folder, not a file");
    const fs::path p = fs::absolute(path).lexically_normal();
    const fs::path& d = dir_->final_dir();
    if (p == d) throw OutputPathError(std::string(flag) + " " + path + " is the --out folder itself");
    const auto inside = [](const fs::path& dir, const fs::path& f) {
      return std::mismatch(dir.begin(), dir.end(), f.begin(), f.end()).first == dir.end();
    };
    if (inside(d, p)) {  // inside the --out folder
      if (p.parent_path() != d)
        throw OutputPathError(std::string(flag) + " " + path + ": the --out folder is flat; name a file directly in " +
                              d.string() + " or outside it");
      const std::string name = p.filename().string();
      if (kFolderFiles.count(name))
        throw OutputPathError(std::string(flag) + " " + path + ": rastersim writes " + name + " itself");
      return dir_->path(name);
    }
    // Inside it by another name (through a link, or a linked folder on the
    // way): the file and its staging would be in the folder that is replaced.
    std::error_code ec;
    const fs::path rp = fs::weakly_canonical(p, ec), rd = fs::weakly_canonical(d, ec);
    if (!ec && inside(rd, rp))
      throw OutputPathError(std::string(flag) + " " + path + ": names " + rp.string() + ", in the --out folder " +
                            d.string() + " by another name; name it " + (d / rp.filename()).string() +
                            " or a file outside the folder");
    try {
      file.emplace(p, inputs_);
    } catch (const OutputPathError& e) {
      throw OutputPathError(std::string(flag) + " " + path + ": " + e.what());
    }
    return file->path();
  }

  InputFiles inputs_;
  std::optional<OutputDir> dir_;
  std::optional<OutputFile> dump_file_, wave_file_, gtkw_file_;
  std::string dump_, wave_, gtkw_, gtkw_final_, wave_final_;
};

}  // namespace

int run_render(const RenderOptions& opt) {
  // ---- Every output path is checked, and its staging made, before anything runs.
  std::optional<RunOutputs> outputs;
  try {
    outputs.emplace(opt);
  } catch (const OutputPathError& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }

  // ---- Host stage: the clip-space stream the hardware receives.
  ClipStream stream;
  try {
    if (!opt.triangles.empty()) {
      stream = read_triangle_file(opt.triangles);
      if (opt.size_given) {
        stream.width = opt.width;
        stream.height = opt.height;
      }
    } else if (is_scene_file_name(opt.scene)) {
      stream = instantiate(load_scene_file(opt.scene), opt.time, opt.width, opt.height, opt.scene)
                   .Render(opt.width, opt.height);
    } else {
      stream = build_scene(opt.scene, opt.width, opt.height, opt.time);
    }
  } catch (const Interrupted&) {
    throw;  // a stop while the textures were made or read: main() ends by the signal
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }
  fmt::cfg_t cfg;
  std::vector<fmt::clip_beat_t> tris;
  host::TexPacking tex;
  try {
    cfg = make_cfg(stream);
    tris = to_hardware(stream, cfg);
    tex = texture_packing(stream);
  } catch (const InputRangeError& e) {
    std::cerr << "rastersim: error: " << (opt.triangles.empty() ? "scene " + opt.scene : opt.triangles) << ": "
              << e.what() << "\n";
    return 1;
  }
  try {
    outputs->add_inputs(stream, opt);
  } catch (const OutputPathError& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }

  try {
    OutputDir& out = outputs->dir();
    if (!opt.dump_triangles.empty()) write_triangle_file(outputs->dump_path(), stream);

    nlohmann::json stats;
    stats["scene"] = opt.triangles.empty() ? opt.scene : opt.triangles;
    stats["engine"] = opt.engine;
    stats["width"] = stream.width;
    stats["height"] = stream.height;
    stats["left_out"] = left_out_json(stream);
    const bool use_model = opt.engine != "rtl";
    const bool use_rtl = opt.engine != "model";

    // ---- Model
    // Its own run, for its speed, its counts (the RTL's progress counts up to
    // its fragments) and the triangle at the screen's centre. With the RTL
    // beside it, only those are kept (its frame buffer is freed before the
    // RTL starts): the frame compared with the RTL's is the checker's model's,
    // the same model on the same stream.
    Frame model_frame;
    CoreCounts model_counts;
    uint32_t centre_id = 0;  // k + 1 where triangle k of the stream is visible at the centre pixel
    if (use_model) {
      const auto t0 = Clock::now();
      ModelCore model(cfg);
      if (!tex.writes.empty()) model.load_textures(tex);
      model.clear();
      for (const auto& t : tris) {
        throw_if_interrupted();
        model.draw(t);
      }
      model_counts = model.counts();
      const double wall = seconds_since(t0);
      const Frame f = model.frame();
      centre_id = f.ids[f.index(stream.width / 2, stream.height / 2)];
      if (!use_rtl) model_frame = f;
      stats["model"] = counts_json(model_counts);
      stats["model"]["wall_seconds"] = wall;
      stats["model"]["fragments_per_second"] = wall > 0 ? double(model_counts.fragments) / wall : 0.0;
    }

    // ---- RTL (checked stage by stage against the model when both run)
    Frame rtl_frame;
    bool wave_written = false;
    WaveView wave_view;  // the save file's view of the trace
    if (use_rtl) {
      WaveWindow wave = opt.wave;
      wave.path = outputs->wave_path();
      if (opt.wave_span_auto) {
        // The triangle the model shows at the centre pixel, on the centre scanline.
        const int cy = stream.height / 2;
        const uint32_t id = use_model ? centre_id : 0;
        if (id == 0) {
          std::cerr << "rastersim: error: --wave-span auto: no triangle covers the centre of the screen"
                    << (use_model ? "" : " (or the model did not run: use --engine both)") << "\n";
          return 1;
        }
        wave.span_tri = id - 1;
        wave.span_y = uint64_t(cy);
        stats["wave_span"] = {{"triangle", id - 1}, {"y", cy}};
      }
      // The run's phases, each timed on its own (stats.json's "phases"):
      // start-up (the verilated core made and reset, the checker's model
      // made), the texture load, the clear and the draw.
      const auto t_startup = Clock::now();
      CoreSim sim(cfg, wave);
      // The first difference is kept and the run goes on, so that the frames
      // can be compared and the difference shown as a picture too.
      std::optional<StageChecker> checker;
      if (use_model) checker.emplace(cfg, [&sim] { return sim.cycle(); }, StageChecker::OnMismatch::KeepGoing);
      const double startup_seconds = seconds_since(t_startup);
      const auto t_tex = Clock::now();
      const uint64_t tex_load_cycles = tex.writes.empty() ? 0 : sim.load_textures(tex);
      if (checker && !tex.writes.empty()) checker->load_textures(tex);
      const double tex_seconds = seconds_since(t_tex);
      const CoreSim::TapCounts taps_before = sim.tap_counts();
      const CoreSim::UnitClocks clocks_before = sim.unit_clocks();
      const auto t_clear = Clock::now();
      const uint64_t clear_cycles = sim.clear();
      const double clear_seconds = seconds_since(t_clear);
      const auto t_draw = Clock::now();
      Progress progress("rtl", use_model ? model_counts.fragments : 0);
      uint64_t cycles = 0;
      // The first difference, with a waveform of the cycles around it.
      auto report_mismatch = [&] {
        if (!checker) return;
        const auto& m = checker->first_mismatch();
        if (!m) return;
        const uint64_t first = m->cycle > 200 ? m->cycle - 200 : 0;
        replay_with_wave(cfg, tris, tex, opt.stalls, out.path("mismatch.fst"), first, m->cycle + 20);
        std::cerr << "rastersim: RTL and model differ at " << m->what() << "\n"
                  << "  waveform of cycles " << first << ".." << m->cycle + 20 << ": "
                  << out.final_dir().string() << "/mismatch.fst\n";
        stats["mismatch"] = {{"stage", m->stage}, {"beat", m->beat}, {"triangle", m->tri_id}, {"cycle", m->cycle}};
      };
      // Whether --fault-span found something to upset.
      auto report_fault = [&] {
        if (!opt.stalls.fault_tri) return;
        const auto x = sim.fault_upset_x();
        stats["fault"] = {{"triangle", *opt.stalls.fault_tri}, {"y", opt.stalls.fault_y}, {"applied", x.has_value()}};
        if (x) {
          stats["fault"]["x"] = *x;
        } else {
          std::cerr << "rastersim: warning: --fault-span " << *opt.stalls.fault_tri << ":" << opt.stalls.fault_y
                    << ": no fragment of that triangle on that row had another after it in its span; nothing "
                       "was upset\n";
        }
      };
      // A run the watchdog or an assertion ended: the evidence, no frames.
      // `what` names the waveform (what.fst) and the entry in stats.json.
      auto end_with_evidence = [&](const std::string& what, uint64_t cycle, const std::string& message, int code) {
        progress.finish();
        report_mismatch();  // a difference before the run ended is evidence too
        const uint64_t first = cycle > 2000 ? cycle - 2000 : 0;
        replay_with_wave(cfg, tris, tex, opt.stalls, out.path(what + ".fst"), first, cycle);
        std::cerr << "rastersim: error: " << message << "\n"
                  << "  waveform of the last cycles " << first << ".." << cycle << ": "
                  << out.final_dir().string() << "/" << what << ".fst\n";
        stats[what] = {{"cycle", cycle}, {"message", message}};
        write_stats(out, stats);
        outputs->commit();
        return code;
      };
      try {
        cycles = sim.draw(tris, checker ? &*checker : nullptr, opt.stalls, [&](uint64_t done) {
          if (!opt.quiet) progress.update(done, sim.cycle());
        });
        if (checker) checker->finish();
      } catch (const WatchdogError& e) {
        return end_with_evidence("watchdog", e.cycle, e.what(), 4);
      } catch (const AssertionError& e) {
        return end_with_evidence("assertion", e.cycle, e.what(), 5);
      }
      progress.finish();
      const double draw_seconds = seconds_since(t_draw);  // with the checker when both run
      report_mismatch();
      report_fault();
      CoreCounts rc = sim.counts();
      if (checker) {
        stats["beats_checked"] = checker->beats_checked();
        stats["checker_peak_queued_beats"] = checker->peak_queued_beats();
        // The model's frame, and its memory freed before the RTL's frame is read back.
        model_frame = checker->model().frame();
        checker.reset();
      }
      rtl_frame = sim.frame();
      wave_written = sim.wave_written();
      if (sim.wave_span_first_fragment()) wave_view.first_fragment = wave_time_of_cycle(*sim.wave_span_first_fragment());
      if (sim.wave_span_last_fragment()) wave_view.last_fragment = wave_time_of_cycle(*sim.wave_span_last_fragment());
      if (!wave.path.empty() && !wave_written)
        std::cerr << "rastersim: warning: the " << (wave.first ? "--wave-cycles" : "--wave-span")
                  << " window never came in this run; no waveform written to " << opt.wave.path << "\n";
      stats["cycles"] = cycles;
      stats["clear_cycles"] = clear_cycles;
      stats["texture_load_cycles"] = tex_load_cycles;  // the host's writes into texel memory, before the clear
      stats["texture_stall_cycles"] = sim.tex_stalls();   // clocks the sampler's result waited on rs_depth
      stats["blend_interlock_cycles"] = sim.rop_interlocks();  // clocks a blended fragment waited on its pixel
      {
        // Per unit of the tap list, over the clear and the draw: busy, and stalled (busy, its output waiting).
        const CoreSim::TapCounts t = sim.tap_counts() - taps_before;
        nlohmann::json units = nlohmann::json::object();
        for (int u = 0; u < fmt::NUM_TAP_UNITS; ++u)
          units[fmt::TAP_UNITS[size_t(u)].name] = {{"busy_cycles", t.busy[size_t(u)]},
                                                   {"stalled_cycles", t.stalled[size_t(u)]}};
        stats["units"] = units;
        // The rising edges of each gated unit clock over the clear and the draw (rs_clock_gate).
        const CoreSim::UnitClocks k = sim.unit_clocks() - clocks_before;
        nlohmann::json clocked = nlohmann::json::object();
        for (int i = 0; i < CoreSim::UnitClocks::N; ++i)
          clocked[CoreSim::UnitClocks::NAMES[size_t(i)]] = k.edges[size_t(i)];
        stats["clocked_cycles"] = clocked;
      }
      stats["clipper_busy_cycles"] = sim.clip_timing().engine_cycles;
      stats["clipper_max_cycles_per_clipped_triangle"] = sim.clip_timing().engine_max;
      stats["input_wait_cycles"] = sim.clip_timing().input_waits;
      stats["input_wait_cycles_on_clipper"] = sim.clip_timing().input_waits_engine;
      stats["rtl"] = counts_json(rc);
      auto phase = [](uint64_t phase_cycles, double seconds) {
        return nlohmann::json{{"cycles", phase_cycles},
                              {"seconds", seconds},
                              {"cycles_per_second", seconds > 0 ? double(phase_cycles) / seconds : 0.0}};
      };
      stats["phases"] = {{"startup", {{"seconds", startup_seconds}}},
                         {"texture_load", phase(tex_load_cycles, tex_seconds)},
                         {"clear", phase(clear_cycles, clear_seconds)},
                         {"draw", phase(cycles, draw_seconds)}};
      stats["wall_seconds"] = clear_seconds + draw_seconds;
      // The draw's simulated clocks a second: the figure `rastersim bench`
      // gives (the other phases' rates are in "phases").
      stats["sim_cycles_per_second"] = draw_seconds > 0 ? double(cycles) / draw_seconds : 0.0;
      stats["fragments"] = rc.fragments;
      stats["triangles_in"] = rc.triangles_in;
      stats["triangles_drawn"] = rc.triangles_drawn;
      stats["draws"] = draws_json(rc);
      stats["spans"] = rc.spans;
      stats["cycles_per_fragment"] = rc.fragments ? double(cycles) / double(rc.fragments) : 0.0;
      if (use_model) {
        const uint64_t bound = std::max({model_counts.fragments, model_counts.rows, model_counts.triangles_in});
        stats["structural_bound_cycles"] = bound;
      }
    } else {
      stats["fragments"] = model_counts.fragments;
      stats["triangles_in"] = model_counts.triangles_in;
      stats["triangles_drawn"] = model_counts.triangles_drawn;
      stats["draws"] = draws_json(model_counts);
      stats["wall_seconds"] = stats["model"]["wall_seconds"];
    }

    // ---- The trace's save file (the CoreSim is gone: the trace is complete)
    if (!outputs->gtkw_path().empty()) {
      if (wave_written) {
        const std::string staged = outputs->wave_path();
        const auto [t0, t1] = fst_time_range(staged);
        wave_view.dump_file = outputs->wave_final();
        wave_view.t_start = t0;
        wave_view.t_end = t1;
        std::ofstream g(outputs->gtkw_path(), std::ios::trunc);
        g << span_save_file(fst_signal_names(staged), wave_view);
        g.close();
        if (!g) throw std::runtime_error("cannot write " + outputs->gtkw_path());
      } else {
        std::remove(outputs->gtkw_path().c_str());  // no trace, no save file
      }
    }

    // ---- Compare frames
    int rc = 0;
    if (use_model && use_rtl) {
      const DiffSummary d = diff_frames(model_frame, rtl_frame);
      stats["bit_exact"] = d.identical() && !stats.contains("mismatch");
      if (stats.contains("mismatch")) rc = 3;
      stats["diff"] = d;
      if (!d.identical()) {
        write_diff_heatmap_png(out.path("diff.png"), model_frame, rtl_frame);
        std::cerr << "rastersim: frames differ in " << d.differing_pixels << " pixels; first at (" << d.first_x << ", "
                  << d.first_y << "): model triangle " << int64_t(d.first_id_a) - 1 << ", rtl triangle "
                  << int64_t(d.first_id_b) - 1 << "\n";
        rc = 3;
      }
      model_frame = Frame();  // compared: only the RTL's is written

    }
    write_frame(out, use_rtl ? rtl_frame : model_frame);
    stats["peak_rss_bytes"] = peak_rss_bytes();
    write_stats(out, stats);
    outputs->commit();

    if (!opt.quiet) {
      std::cout << "rastersim: " << stats["scene"].get<std::string>() << " " << stream.width << "x" << stream.height
                << ", engine " << opt.engine << "\n";
      std::cout << "  triangles in " << stats["triangles_in"] << ", drawn " << stats["triangles_drawn"]
                << ", fragments " << stats["fragments"] << "\n";
      if (use_rtl)
        std::cout << "  cycles " << stats["cycles"] << " (clear " << stats["clear_cycles"] << "), "
                  << stats["cycles_per_fragment"].get<double>() << " cycles/fragment, "
                  << stats["sim_cycles_per_second"].get<double>() / 1e6 << " M cycles/s simulated\n";
      if (use_rtl) {
        const nlohmann::json& p = stats["phases"];
        auto line = [&](const char* name, const char* label) {
          const nlohmann::json& q = p[name];
          char buf[128];
          std::snprintf(buf, sizeof buf, "%s %llu cycles %.2f s (%.2f M/s)", label,
                        (unsigned long long)q["cycles"].get<uint64_t>(), q["seconds"].get<double>(),
                        q["cycles_per_second"].get<double>() / 1e6);
          return std::string(buf);
        };
        char start[64];
        std::snprintf(start, sizeof start, "start-up %.2f s", p["startup"]["seconds"].get<double>());
        std::cout << "  phases: " << start << ", " << line("texture_load", "texture load") << ", "
                  << line("clear", "clear") << ", " << line("draw", "draw") << "\n";
      }
      if (use_model && use_rtl)
        std::cout << "  bit exact: " << (stats["bit_exact"].get<bool>() ? "yes" : "NO") << " ("
                  << stats["beats_checked"] << " stream beats checked at " << fmt::NUM_TAPS - 1
                  << " stream boundaries)\n";
      if (wave_written)
        std::cout << "  waveform: " << opt.wave.path << " (open with: gtkwave "
                  << fs::path(opt.wave.path).replace_extension(".gtkw").string() << ")\n";
      std::cout << "  output: " << out.final_dir().string() << "/\n";
    }
    return rc;
  } catch (const Interrupted&) {
    throw;  // main() ends the program by the signal, after the outputs are gone
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rs
