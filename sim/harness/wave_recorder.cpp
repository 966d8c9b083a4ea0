// WaveRecorder (wave_recorder.hpp): the trace file and the --wave-span window.
#include "harness/wave_recorder.hpp"

#include <cstdio>
#include <stdexcept>

#include <verilated_fst_c.h>

#include "Vrs_core.h"
#include "Vrs_core___024root.h"
#include "harness/ports.hpp"

namespace rs {

WaveRecorder::WaveRecorder(Vrs_core& core, const WaveWindow& w) : w_(w), tfp_(std::make_unique<VerilatedFstC>()) {
  core.trace(tfp_.get(), 99);
  tfp_->open(w_.path.c_str());
  if (!tfp_->isOpen()) throw std::runtime_error("cannot write waveform '" + w_.path + "'");
}

WaveRecorder::~WaveRecorder() = default;

void WaveRecorder::dump(uint64_t time) {
  tfp_->dump(time);
  dumped_ = true;
}

void WaveRecorder::flush() { tfp_->flush(); }

void WaveRecorder::close() {
  tfp_->close();
  if (!dumped_) std::remove(w_.path.c_str());
}

// The window opens with the clock in which its span leaves rs_span, and
// closes `margin` clocks after the span's last fragment.
void WaveRecorder::settled(DrawLoop& d) {
  const auto& r = *d.core.rootp;
  if (!open_ && !first_frag_ && r.rs_core__DOT__span_valid && r.rs_core__DOT__span_ready) {
    const auto b = port::get<fmt::span_beat_t>(r.rs_core__DOT__span_beat);
    if (b.kind == fmt::beat_kind_e::BeatPrim && b.prim.tri_id == *w_.span_tri && b.prim.y == *w_.span_y)
      open_ = true;
  }
  if (open_ && close_at_ && d.sim.cycle() > close_at_) open_ = false;
}

void WaveRecorder::fragment(DrawLoop& d, const fmt::frag_t& f) {
  if (!open_ || f.tri_id != *w_.span_tri || f.y != *w_.span_y) return;
  const uint64_t cycle = d.sim.cycle();
  close_at_ = cycle + w_.margin;
  if (!first_frag_) first_frag_ = cycle;
  last_frag_ = cycle;
}

}  // namespace rs
