// CoreSim: the verilated raster core (rtl/rs_core.sv) and its driver.
//
// Clocks the core, counts cycles and events, reads the buffers back, and
// reports every beat of every stream between two units to a StageSink (the
// checker that compares them with the model). A draw is a loop of clocks
// over ClockHooks (clock_hook.hpp), each one part of the harness in a small
// class of its own (sim/harness/): the stimulus that streams the beats in,
// the colour write's stalls, fault injection, the FST waveform window, the
// watchdog that ends a stuck simulation, progress; and any hook added with
// add_hook.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "clock_hook.hpp"
#include "host/texture.hpp"
#include "rs_core.hpp"

class Vrs_core;
class VerilatedContext;

namespace rs {

class WaveRecorder;

// Which cycles go to the FST file.
struct WaveWindow {
  std::string path;                 // empty: no waveform
  std::optional<uint64_t> first, last;  // --wave-cycles A:B (inclusive)
  std::optional<uint64_t> span_tri;     // --wave-span TRI:Y
  std::optional<uint64_t> span_y;
  uint64_t margin = 4;              // cycles kept after the span's last fragment
};

// Random back-pressure and input gaps, for checking that results do not depend on timing.
struct StallPlan {
  double input_gap = 0.0;     // chance per cycle of a gap before the next triangle is offered
  double output_stall = 0.0;  // chance per cycle of holding off the colour write
  // Chance per cycle, for each stream of the tap list on its own, of holding
  // its beat back for the cycle (rs_core's tap_stall_i: a gap for the
  // consumer, back-pressure for the producer): every unit's handshake inside
  // the whole pipeline. Drawn from a generator of its own (seed ^ a constant).
  double tap_stall = 0.0;
  uint32_t seed = 1;
  // Fault injection for the watchdog: from this many cycles into a draw on,
  // the colour write is held off for good.
  uint64_t freeze_after = UINT64_MAX;
  // Fault injection for the comparison with the model: when the first
  // fragment of triangle fault_tri on row fault_y that has another after it
  // in its span leaves rs_interp, one bit of its red register is flipped
  // (rs_core's fault_i.interp_red: an upset in one flop, 64 UNORM8 steps of red),
  // so the rest of that span comes out wrong.
  std::optional<uint64_t> fault_tri{};
  uint64_t fault_y = 0;
};

// What the clipper cost, measured on its ports.
struct ClipTiming {
  uint64_t engine_cycles = 0;      // clocks the clipping engine worked
  uint64_t engine_max = 0;         // the most any one clipped triangle took
  uint64_t input_waits = 0;        // clocks a triangle waited at the core's input
  uint64_t input_waits_engine = 0; // ... while the clipping engine worked
};

struct WatchdogError : std::runtime_error {
  uint64_t cycle;
  WatchdogError(const std::string& m, uint64_t c) : std::runtime_error(m), cycle(c) {}
};

// An assertion in the RTL fired (Verilator has printed its %Error line on
// stdout). The simulation stops at the clock edge where it fired, and the
// caller unwinds like after any failure instead of the process aborting.
struct AssertionError : std::runtime_error {
  uint64_t cycle;
  AssertionError(const std::string& m, uint64_t c) : std::runtime_error(m), cycle(c) {}
};

class CoreSim {
 public:
  static constexpr uint64_t WATCHDOG_CYCLES = 20000;  // no beat anywhere for this long: stuck

  explicit CoreSim(const fmt::cfg_t& cfg, WaveWindow wave = {});
  ~CoreSim();

  // New clear values for the next clear; the viewport stays (the draw
  // state travels in the stream, as tokens). Takes one idle clock (the core
  // registers its frame state).
  void set_cfg(const fmt::cfg_t& cfg);
  // Starts over as a new CoreSim(cfg) would, without building the verilated
  // model again (its memories, a Gbit, cost more to build than a short run
  // takes: the fuzzer's many small streams): the core held in reset, any
  // viewport, the counts, cycle count and frame monitor new, added hooks kept;
  // also after a draw that ended in a mismatch, an assertion or the watchdog.
  // The memories keep what they held, which no correct read sees after the
  // clear and the texture load of the next run. Not with a waveform.
  void restart(const fmt::cfg_t& cfg);
  const fmt::cfg_t& cfg() const { return cfg_; }
  // Clears colour and depth (the fast clear: the "written" flags of every
  // tile the viewport touches, one tile of CLEAR_TILE_DIM x CLEAR_TILE_DIM
  // pixels per clock); returns the cycles it took, ceil(W / DIM) x ceil(H / DIM).
  uint64_t clear();
  // Draws the stream (triangles and the draws' state tokens); returns the
  // cycles from the first beat entering to the last fragment written.
  // progress(done) is called now and then, with the fragments drawn so far.
  uint64_t draw(const std::vector<fmt::clip_beat_t>& beats, StageSink* sink = nullptr,
                const StallPlan& stalls = {}, const std::function<void(uint64_t)>& progress = {});
  // Triangles alone, in the draw state of the last token (or the reset state).
  uint64_t draw(const std::vector<fmt::clip_tri_t>& tris, StageSink* sink = nullptr,
                const StallPlan& stalls = {}, const std::function<void(uint64_t)>& progress = {}) {
    return draw(as_beats(tris), sink, stalls, progress);
  }
  // Runs `hook` in every later draw, after the draw's own hooks, in the
  // order added (clock_hook.hpp). It must outlive those draws or be removed.
  void add_hook(ClockHook& hook);
  void remove_hook(ClockHook& hook);
  // Writes the descriptor table and the texel memory through the core's ports,
  // one entry or texel a clock, while idle; returns the clocks it took (not a
  // draw's). The model's ModelCore::load_textures() takes the same packing.
  uint64_t load_textures(const host::TexPacking& p);
  // Clocks the sampler's result waited since reset (rs_tex_sample's counter).
  uint64_t tex_stalls() const;
  // Clocks a fragment of a blending draw waited on a fragment of its pixel
  // between read and write, since reset (rs_rop's interlock counter).
  uint64_t rop_interlocks() const;
  // The rising edges of each gated unit clock since reset (rs_clock_gate's
  // edges_q): a unit is clocked only in the clocks it holds or is offered
  // work, so a draw that does not texture, shade per pixel or blend leaves
  // those units' counts as they were. Subtract two readings for a draw's own.
  struct UnitClocks {
    static constexpr int N = 7;
    static constexpr std::array<const char*, N> NAMES = {"clipper", "viewport", "cull",  "setup",
                                                         "texture", "shade",    "blend"};
    std::array<uint64_t, N> edges{};  // in NAMES' order
    UnitClocks operator-(const UnitClocks& o) const;
  };
  UnitClocks unit_clocks() const;
  // Reads the viewport's colour and depth back (cycles not counted).
  void readback(std::vector<uint32_t>& color, std::vector<uint32_t>& depth);
  Frame frame();

  const CoreCounts& counts() const { return counts_; }
  const ClipTiming& clip_timing() const { return clip_; }
  // The clocks rs_core_taps counted since reset, per tap and per tap_unit
  // (rs_formats.def): subtract two readings for a draw's own.
  struct TapCounts {
    std::array<uint64_t, fmt::NUM_TAPS> moved{}, waited{}, empty{};  // a beat moved, waited, none offered
    std::array<uint64_t, fmt::NUM_TAP_UNITS> busy{}, stalled{};       // busy, and busy with its output waiting
    TapCounts operator-(const TapCounts& o) const;
  };
  TapCounts tap_counts() const;
  // The pixel (x on the fault's row) from which the StallPlan's fault upset
  // the span, or nothing if it never came.
  std::optional<uint64_t> fault_upset_x() const { return fault_at_; }
  uint64_t cycle() const { return cycle_; }
  // The last cycle in which a beat moved on a stream or a unit reported an event.
  uint64_t last_activity() const { return last_beat_; }
  bool wave_written() const;
  // The cycles of the first and last fragment of the --wave-span span, once traced.
  std::optional<uint64_t> wave_span_first_fragment() const;
  std::optional<uint64_t> wave_span_last_fragment() const;
  // For tests of the watchdog: hold the colour write off for good, from the next draw on.
  void force_stall(bool on) { force_stall_ = on; }
  // For tests of the stream assertions: in the next draw, after the first
  // clock in which the depth unit's beat waits on the colour write, flip one
  // bit of it (red's LSB, in the unit's output register), once: a beat that
  // changes while it waits, which rs_core's check of that stream must catch.
  void upset_waiting_pass_beat() { upset_pass_ = true; }

 private:
  void tick();
  void rise();
  void reset_core();
  // The draw loop: the clocks of one draw, through its hooks.
  uint64_t run(DrawLoop& loop, const HookList& hooks, StageSink* sink);
  // The events of this clock, settled before its edge, into the counts.
  void count_events();
  // The beats rs_core_taps reported in the last rising edge, handed on in order.
  void drain_taps();
  template <fmt::Tap T, typename B>
  void on_tap(const B& beat);
  // A fragment to the draw's fragment hooks.
  [[gnu::noinline]] void pass_fragment(const fmt::frag_t& f);

 public:
  // rs_core_taps' DPI functions queue a beat here (the model whose edge is evaluated),
  // in words enough for the widest beat of the tap list.
#define RS_TAP_WORDS(name, type, from, to) fmt::type::WORDS,
  static constexpr int TAP_WORDS = std::max({RS_TAPS(RS_TAP_WORDS) 0});
#undef RS_TAP_WORDS
  struct PendingBeat {
    fmt::Tap tap;
    bool head;  // words[0..1]: only the beat's top 64 bits (a primitive, no sink)
    std::array<uint32_t, TAP_WORDS> words;
  };
  void queue_tap(fmt::Tap tap, const uint32_t* words, int n);
  void queue_head(fmt::Tap tap, const uint32_t* head);
  // Whether rs_core_taps hands every beat whole: only a sink reads more of a
  // primitive than its top 64 bits (its kind and a fragment's pixel).
  bool full_taps() const { return sink_ != nullptr; }

 private:
  std::vector<PendingBeat> pending_;
  size_t npending_ = 0;
  StageSink* sink_ = nullptr;  // the draw's, while it runs

  fmt::cfg_t cfg_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Vrs_core> top_;
  std::unique_ptr<WaveRecorder> wave_;  // with a waveform file only
  uint64_t cycle_ = 0;
  uint64_t last_beat_ = 0;
  bool trace_paused_ = true;    // reset and read-back cycles are never traced
  std::vector<ClockHook*> hooks_;  // add_hook's
  // While a draw runs: the loop and the hooks that take its fragments (none: null).
  DrawLoop* loop_ = nullptr;
  const std::vector<ClockHook*>* fragment_hooks_ = nullptr;
  bool force_stall_ = false;
  bool upset_pass_ = false;
  std::optional<uint64_t> fault_at_;  // where the StallPlan's fault struck (FaultInjection)
  CoreCounts counts_;
  DrawTracker tracker_;
  ClipTiming clip_;
  uint64_t clip_current_ = 0;  // engine clocks of the triangle being clipped
  FrameMonitor mon_;
};

}  // namespace rs
