// One stream through the model and the RTL, as `animate` and the reports
// run it: the model alone (its frame, counts and seconds), then the RTL
// from a cleared frame, with the stage checker comparing every stream
// boundary beat by beat when both run and `check` is set, and whether the
// two made the same frame and counts. (`render` runs its own: waveforms,
// stall plans, faults and the watchdog's end.)
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core_sim.hpp"
#include "host/clip_stream.hpp"

namespace rs::report {

struct DualRunOptions {
  bool model = true, rtl = true;
  bool check = true;  // with both: the stage checker at every stream boundary (else frames and counts only)
  std::function<void(size_t)> on_model_beat;    // after the model's beat i
  std::function<void(uint64_t)> on_rtl_progress;  // now and then, with the RTL's triangles in so far
};

struct DualRun {
  Frame model_frame, rtl_frame;
  CoreCounts model_counts, rtl_counts;
  uint64_t cycles = 0;        // the RTL's draw
  uint64_t clear_cycles = 0, texture_load_cycles = 0;
  double model_seconds = 0.0;  // load, clear and draw
  double rtl_seconds = 0.0;    // clear and draw
  bool bit_exact = false;      // both ran and agree (at every boundary with the checker)
  std::string mismatch;        // the first difference, if any
  // The frame and counts of the engine that ran (the RTL's when both did).
  const Frame& frame() const { return has_rtl ? rtl_frame : model_frame; }
  const CoreCounts& counts() const { return has_rtl ? rtl_counts : model_counts; }
  // max(fragments, rows, triangles in).
  uint64_t bound() const;
  bool has_rtl = false;
};

// Throws InputRangeError for a stream the hardware cannot take, and
// Interrupted (interrupt.hpp) on a stop signal between beats.
DualRun run_model_and_rtl(const ClipStream& s, const DualRunOptions& o = {});

}  // namespace rs::report
