// WaveRecorder: the FST waveform of a requested window (WaveWindow).
//
// --wave-cycles A:B traces cycles A to B; --wave-span TRI:Y traces from the
// clock in which that span leaves rs_span (decided before that clock's edge,
// so that the clock is traced) to `margin` clocks after its last fragment
// reaches rs_depth. As a ClockHook of the draws it follows the span (its
// settled and fragment steps); CoreSim's clock asks it, every clock, whether
// the clock is in the window and dumps through it. A clock is 10 time units
// in the trace, rising edges at multiples of 10 (wave_time_of_cycle).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "clock_hook.hpp"
#include "core_sim.hpp"

class VerilatedFstC;

namespace rs {

class WaveRecorder final : public ClockHook {
 public:
  // Opens w.path and traces `core` into it; throws std::runtime_error if it cannot.
  WaveRecorder(Vrs_core& core, const WaveWindow& w);
  ~WaveRecorder() override;

  // Whether the clock of `cycle` goes to the file.
  bool in_window(uint64_t cycle) const {
    if (w_.first && cycle >= *w_.first && cycle <= *w_.last) return true;
    return open_;
  }
  void dump(uint64_t time);
  void flush();
  // Closes the file; a window that never came leaves no file (only an FST header would be in it).
  void close();

  bool written() const { return dumped_; }
  // The cycles of the first and last fragment of the --wave-span span, once traced.
  std::optional<uint64_t> first_fragment() const { return first_frag_; }
  std::optional<uint64_t> last_fragment() const { return last_frag_; }

  // Only a --wave-span window follows the draw.
  unsigned phases() const override { return w_.span_tri ? Settled | Fragment : 0; }
  void settled(DrawLoop& d) override;
  void fragment(DrawLoop& d, const fmt::frag_t& f) override;

 private:
  WaveWindow w_;
  std::unique_ptr<VerilatedFstC> tfp_;
  bool open_ = false;  // inside a --wave-span window
  bool dumped_ = false;
  uint64_t close_at_ = 0;
  std::optional<uint64_t> first_frag_, last_frag_;
};

}  // namespace rs
