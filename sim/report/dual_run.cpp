#include "report/dual_run.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "host/to_hardware.hpp"
#include "interrupt.hpp"
#include "report/common.hpp"
#include "stage_checker.hpp"

namespace rs::report {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

uint64_t DualRun::bound() const {
  const CoreCounts& c = counts();
  return std::max({c.fragments, c.rows, c.triangles_in});
}

DualRun run_model_and_rtl(const ClipStream& s, const DualRunOptions& o) {
  const fmt::cfg_t cfg = make_cfg(s);
  const auto beats = to_hardware(s, cfg);
  const host::TexPacking tex = texture_packing(s);
  DualRun r;
  if (o.model) {
    const auto t0 = Clock::now();
    ModelCore model(cfg);
    if (!tex.writes.empty()) model.load_textures(tex);
    model.clear();
    for (size_t i = 0; i < beats.size(); ++i) {
      throw_if_interrupted();
      model.draw(beats[i]);
      if (o.on_model_beat) o.on_model_beat(i);
    }
    r.model_frame = model.frame();
    r.model_counts = model.counts();
    r.model_seconds = since(t0);
  }
  if (o.rtl) {
    r.has_rtl = true;
    CoreSim sim(cfg);
    if (!tex.writes.empty()) r.texture_load_cycles = sim.load_textures(tex);
    const auto t0 = Clock::now();
    r.clear_cycles = sim.clear();
    std::optional<StageChecker> checker;
    if (o.model && o.check) {
      checker.emplace(cfg, [&sim] { return sim.cycle(); }, StageChecker::OnMismatch::KeepGoing);
      if (!tex.writes.empty()) checker->load_textures(tex);
    }
    r.cycles = sim.draw(beats, checker ? &*checker : nullptr, {}, [&](uint64_t) {
      throw_if_interrupted();
      if (o.on_rtl_progress) o.on_rtl_progress(sim.counts().triangles_in);
    });
    if (checker) checker->finish();
    r.rtl_seconds = since(t0);
    r.rtl_frame = sim.frame();
    r.rtl_counts = sim.counts();
    if (o.model) {
      if (checker)
        if (const auto& m = checker->first_mismatch()) r.mismatch = m->what();
      r.bit_exact = r.mismatch.empty() && r.rtl_frame.color == r.model_frame.color &&
                    r.rtl_frame.depth == r.model_frame.depth && r.rtl_frame.ids == r.model_frame.ids &&
                    r.rtl_counts == r.model_counts;
      if (!r.bit_exact && r.mismatch.empty()) r.mismatch = "the frames or the counts differ";
    }
  }
  return r;
}

}  // namespace rs::report
