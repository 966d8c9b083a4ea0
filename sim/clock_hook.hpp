// ClockHook: one part of the harness that acts on the clocks of a draw.
//
// CoreSim::draw runs a draw as a loop of clocks, each in the same steps:
//
//   drive     the hooks set this clock's inputs (the beat offered, the stalls)
//   (settle)  the core evaluates with the clock low; the draw ends here once every
//             input beat is taken and the core is idle
//   settled   the hooks read the settled core before the rising edge, and may set
//             what the edge loads (fault injection)
//   (edge)    the rising edge: the beats that moved go to the sink and the counts,
//             the cycle is counted
//   clocked   the hooks look at the core after the edge (the watchdog, progress)
//
// begin comes once before the first clock, end once after the last (not when a
// hook or the core throws). fragment comes for each fragment that enters rs_depth,
// in the edge that moves it (the frag tap; cycle() is still that clock's).
//
// A hook names the steps it takes part in (phases()), read once as the draw
// starts, and only those are called: a clock costs one virtual call per hook
// and step it uses. The draw's own hooks (sim/harness/) come first, in this
// order: the stimulus, the colour write's stalls, fault injection, the
// waveform window, the watchdog, progress. Hooks given to CoreSim::add_hook
// follow in the order added. A new per-clock check is a ClockHook added to the
// CoreSim; the loop does not change.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rs_formats.hpp"

class Vrs_core;

namespace rs {

class CoreSim;

// The draw that the hooks see.
struct DrawLoop {
  Vrs_core& core;  // the verilated rs_core: its ports, and the signals it makes readable by name
  const CoreSim& sim;                          // cycle(), counts(), last_activity()
  const std::vector<fmt::clip_beat_t>& beats;  // the draw's input stream
  uint64_t start;                              // the cycle the draw began in
  size_t taken = 0;                            // beats the core has taken (the stimulus counts them)
};

class ClockHook {
 public:
  enum Phase : unsigned { Begin = 1, Drive = 2, Settled = 4, Clocked = 8, Fragment = 16, End = 32 };

  virtual ~ClockHook() = default;
  // The steps this hook takes part in: Phase bits.
  virtual unsigned phases() const = 0;
  virtual void begin(DrawLoop&) {}
  virtual void drive(DrawLoop&) {}
  virtual void settled(DrawLoop&) {}
  virtual void clocked(DrawLoop&) {}
  // Only the fragment's tri_id, x and y are read from the tap without a sink.
  virtual void fragment(DrawLoop&, const fmt::frag_t&) {}
  virtual void end(DrawLoop&) {}
};

// A draw's hooks, one list per step, each in the order added.
struct HookList {
  std::vector<ClockHook*> begin, drive, settled, clocked, fragment, end;

  void add(ClockHook& h) {
    const unsigned p = h.phases();
    if (p & ClockHook::Begin) begin.push_back(&h);
    if (p & ClockHook::Drive) drive.push_back(&h);
    if (p & ClockHook::Settled) settled.push_back(&h);
    if (p & ClockHook::Clocked) clocked.push_back(&h);
    if (p & ClockHook::Fragment) fragment.push_back(&h);
    if (p & ClockHook::End) end.push_back(&h);
  }
};

}  // namespace rs
