// Watchdog: ends a stuck draw. When no stream has moved and no unit has
// reported an event (CoreSim::last_activity) for CoreSim::WATCHDOG_CYCLES
// clocks, it throws WatchdogError with the cycle and how much of the stream
// the core took; the caller keeps the evidence (rastersim replays the run
// for a waveform of its last cycles, watchdog.fst).
#pragma once

#include "clock_hook.hpp"

namespace rs {

class Watchdog final : public ClockHook {
 public:
  unsigned phases() const override { return Clocked; }
  void clocked(DrawLoop& d) override;

 private:
  [[noreturn, gnu::noinline, gnu::cold]] static void fire(const DrawLoop& d);
};

}  // namespace rs
