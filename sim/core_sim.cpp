// CoreSim: drives the verilated rs_core; a draw's clocks go through its ClockHooks.
#include "core_sim.hpp"
#include "wave_view.hpp"

#include <algorithm>
#include <cstdio>

#include <verilated.h>
#if VM_COVERAGE
#include <verilated_cov.h>
#endif

#include "Vrs_core.h"
#include "Vrs_core__Dpi.h"
#include "Vrs_core___024root.h"
#include "coverage/coverage.hpp"
#include "harness/fault_injection.hpp"
#include "harness/tap_stall.hpp"
#include "harness/ports.hpp"
#include "harness/progress_hook.hpp"
#include "harness/stall_dice.hpp"
#include "harness/stimulus.hpp"
#include "harness/watchdog.hpp"
#include "harness/wave_recorder.hpp"
#include "harness/write_stall.hpp"
#include "interrupt.hpp"

namespace rs {

namespace {

// The model whose rising edge is being evaluated: rs_core_taps' DPI calls are its.
thread_local CoreSim* t_tapping = nullptr;

}  // namespace

}  // namespace rs

// rs_core_taps' DPI imports, one per tap line: each queues its beat with the model being evaluated.
#define RS_TAP_DPI(name, type, from, to)                                              \
  void rs_tap_##name(const svBitVecVal* beat) {                                       \
    rs::t_tapping->queue_tap(rs::fmt::Tap::name, beat, rs::fmt::type::WORDS);          \
  }
RS_TAPS(RS_TAP_DPI)
#undef RS_TAP_DPI

// Whether the taps hand every beat whole; else a primitive's top 64 bits (rs_tap_head).
svBit rs_tap_full() { return rs::t_tapping->full_taps(); }
void rs_tap_head(int tap, const svBitVecVal* head) { rs::t_tapping->queue_head(rs::fmt::Tap(tap), head); }

namespace rs {

using port::get;
using port::packed_kind;
using port::put;

CoreSim::CoreSim(const fmt::cfg_t& cfg, WaveWindow wave) : cfg_(cfg), mon_(int(cfg.fb_w), int(cfg.fb_h)) {
  ctx_ = std::make_unique<VerilatedContext>();
  ctx_->traceEverOn(!wave.path.empty());
  // A firing assertion sets gotError and rise() throws AssertionError, so
  // that a run ends through the caller (outputs cleaned up or kept as
  // evidence) rather than by abort().
  ctx_->fatalOnError(false);
  top_ = std::make_unique<Vrs_core>(ctx_.get(), "rs_core");
  if (!wave.path.empty()) {
    try {
      wave_ = std::make_unique<WaveRecorder>(*top_, wave);
    } catch (...) {
      top_.reset();
      throw;
    }
  }
  reset_core();
  trace_paused_ = false;
}

// The inputs at rest, four clocks of reset, the cycle count from 0.
void CoreSim::reset_core() {
  put(top_->cfg_i, cfg_);
  top_->tri_valid_i = 0;
  top_->tri_i = {};
  top_->clear_valid_i = 0;
  top_->rb_en_i = 0;
  top_->tex_desc_wr_en_i = 0;
  top_->tex_mem_wr_en_i = 0;
  top_->wr_stall_i = 0;
  top_->fault_i = 0;
  top_->tap_stall_i = 0;
  top_->clk_i = 0;
  top_->rst_ni = 0;
  top_->eval();
  for (int i = 0; i < 4; ++i) tick();
  top_->rst_ni = 1;
  top_->eval();
  cycle_ = 0;
}

void CoreSim::restart(const fmt::cfg_t& cfg) {
  if (wave_) throw std::logic_error("CoreSim::restart: not with a waveform (its window is one run's)");
  if (loop_) throw std::logic_error("CoreSim::restart: a draw is running");
  cfg_ = cfg;
  ctx_->gotError(false);  // an assertion that ended the last run is that run's
  reset_core();
  counts_ = {};
  tracker_ = {};
  clip_ = {};
  clip_current_ = 0;
  mon_ = FrameMonitor(int(cfg_.fb_w), int(cfg_.fb_h));
  last_beat_ = 0;
  force_stall_ = upset_pass_ = false;
  fault_at_.reset();
  npending_ = 0;
}

CoreSim::~CoreSim() {
  // Verilator 5.006 unregisters a model's scopes from the thread's current
  // context, which is the one made last: make it this model's own first, or
  // a model outliving a later CoreSim would touch a context already gone.
  Verilated::threadContextp(ctx_.get());
  if (wave_) wave_->close();
  top_->final();
#if VM_COVERAGE
  coverage::harvest(*ctx_, "rs_core");
#endif
  wave_.reset();
  top_.reset();
}

bool CoreSim::wave_written() const { return wave_ && wave_->written(); }

std::optional<uint64_t> CoreSim::wave_span_first_fragment() const {
  return wave_ ? wave_->first_fragment() : std::nullopt;
}

std::optional<uint64_t> CoreSim::wave_span_last_fragment() const {
  return wave_ ? wave_->last_fragment() : std::nullopt;
}

void CoreSim::add_hook(ClockHook& hook) { hooks_.push_back(&hook); }

void CoreSim::remove_hook(ClockHook& hook) { std::erase(hooks_, &hook); }

// One clock: inputs are already driven; settle, rising edge.
void CoreSim::tick() {
  top_->clk_i = 0;
  top_->eval();
  rise();
}

// The rising edge, with the clock low and the inputs settled (evaluated) already.
void CoreSim::rise() {
  throw_if_interrupted();  // SIGINT / SIGTERM: unwind, so that no output is left half made
  // 10 ns a clock (100 MHz) in the trace: rising edges at multiples of 10.
  const uint64_t t = wave_time_of_cycle(cycle_);
  const bool dump = wave_ && !trace_paused_ && wave_->in_window(cycle_);
  if (dump) wave_->dump(t);
  top_->clk_i = 1;
  t_tapping = this;
  top_->eval();
  t_tapping = nullptr;
  if (dump) wave_->dump(t + 5);
  if (npending_) drain_taps();  // the beats of this clock, at this clock's cycle number
  ++cycle_;
  if (ctx_->gotError()) {
    if (wave_) wave_->flush();
    throw AssertionError("an assertion in the RTL fired at cycle " + std::to_string(cycle_ - 1) +
                             " (its message is above)",
                         cycle_ - 1);
  }
}

// Records the beats of this clock (before its rising edge).
// The draw of each event is the draw its unit's input stream is in; the
// events of a clock are counted before that clock's tokens move on (a token
// is taken only once the unit is empty, or with the beat ahead of it
// leaving: what an event counts is always ahead of the token).
void CoreSim::queue_tap(fmt::Tap tap, const uint32_t* words, int n) {
  if (npending_ == pending_.size()) pending_.emplace_back();
  PendingBeat& p = pending_[npending_++];
  p.tap = tap;
  p.head = false;
  std::copy(words, words + n, p.words.begin());
}

void CoreSim::queue_head(fmt::Tap tap, const uint32_t* head) {
  if (npending_ == pending_.size()) pending_.emplace_back();
  PendingBeat& p = pending_[npending_++];
  p.tap = tap;
  p.head = true;
  p.words[0] = head[0];
  p.words[1] = head[1];
}

namespace {

// The taps whose counts read nothing of a primitive but that it is one.
constexpr bool counts_kind_only(fmt::Tap t) {
  return t != fmt::Tap::input && t != fmt::Tap::frag && t != fmt::Tap::pass;
}
// The taps whose counts read only a fragment's triangle and pixel (the frame
// monitor, the waveform window): a fragment beat, the frag_t in its body's low bits.
constexpr bool counts_pixel_only(fmt::Tap t) { return t == fmt::Tap::frag || t == fmt::Tap::pass; }
// Both hand on one beat per type, kept from call to call: only its kind
// (BeatPrim) and its fragment's tri_id, x and y are ever set, so a beat a
// clock costs three field reads, not a whole beat cleared and filled.
template <typename B>
const B& pixel_at(const uint32_t* w, int off) {
  thread_local B b = [] {
    B z{};
    z.kind = fmt::beat_kind_e::BeatPrim;
    return z;
  }();
  b.prim.tri_id = fmt::frag_t::unpack_tri_id(w, off);
  b.prim.x = fmt::frag_t::unpack_x(w, off);
  b.prim.y = fmt::frag_t::unpack_y(w, off);
  return b;
}
template <typename B>
const B& pixel_only(const uint32_t* w) {
  return pixel_at<B>(w, 0);
}
// A fragment beat's pixel from its top 64 bits alone (rs_tap_head): the kind,
// then the frag_t that fills the body, its tri_id, x and y first. Bit p of
// the beat is bit p - (WIDTH - 64) of the head.
template <typename B>
const B& pixel_of_head(const uint32_t* head) {
  static_assert(B::WIDTH > 64 && fmt::frag_t::WIDTH == B::WIDTH - 1 && 32 + 2 * fmt::FB_DIM_BITS < 64,
                "tri_id, x and y lie in a fragment beat's top 64 bits");
  return pixel_at<B>(head, 64 - B::WIDTH);
}

}  // namespace

void CoreSim::drain_taps() {
  for (size_t i = 0; i < npending_; ++i) {
    const PendingBeat& p = pending_[i];
    switch (p.tap) {
      // Without a sink a primitive on a tap that only counts is not unpacked
      // (a fragment beat with its texture planes is 20 words, every clock).
#define RS_TAP_CASE(name, type, from, to)                                                         \
  case fmt::Tap::name: {                                                                           \
    if (p.head) { /* a primitive, no sink: its top 64 bits */                                     \
      if constexpr (counts_pixel_only(fmt::Tap::name)) {                                          \
        on_tap<fmt::Tap::name>(pixel_of_head<fmt::type>(p.words.data()));                         \
      } else {                                                                                    \
        static const fmt::type a_prim{}; /* kind BeatPrim, the rest unread */                     \
        on_tap<fmt::Tap::name>(a_prim);                                                           \
      }                                                                                           \
      break;                                                                                      \
    }                                                                                             \
    if (!sink_ && counts_kind_only(fmt::Tap::name) &&                                             \
        packed_kind<fmt::type>(p.words.data()) == fmt::beat_kind_e::BeatPrim) {                   \
      static const fmt::type a_prim{}; /* kind BeatPrim, the rest unread */                       \
      on_tap<fmt::Tap::name>(a_prim);                                                             \
      break;                                                                                      \
    }                                                                                             \
    if constexpr (counts_pixel_only(fmt::Tap::name)) {                                            \
      if (!sink_ && packed_kind<fmt::type>(p.words.data()) == fmt::beat_kind_e::BeatPrim) {       \
        on_tap<fmt::Tap::name>(pixel_only<fmt::type>(p.words.data()));                            \
        break;                                                                                    \
      }                                                                                           \
    }                                                                                             \
    const auto b = fmt::type::unpack(p.words.data());                                             \
    on_tap<fmt::Tap::name>(b);                                                                    \
    if (sink_) sink_->name(b);                                                                    \
    break;                                                                                        \
  }
      RS_TAPS(RS_TAP_CASE)
#undef RS_TAP_CASE
    }
  }
  npending_ = 0;
}

// A beat that moved on tap T in this clock: the counts and the draws follow
// from it, and a fragment goes to the hooks that take fragments.
template <fmt::Tap T, typename B>
void CoreSim::on_tap(const B& b) {
  using fmt::Tap;
  last_beat_ = cycle_;
  const bool prim = b.kind == fmt::beat_kind_e::BeatPrim;
  if constexpr (T == Tap::input) {
    tracker_.input(counts_, !prim, b.state);
    if (prim) {
      ++counts_.triangles_in;
      ++tracker_.at(counts_, T).triangles_in;
    }
    return;
  } else {
    if (!prim) {
      tracker_.token(T);
      return;
    }
  }
  if constexpr (T == Tap::clip) {
    ++counts_.clip_emitted;
  } else if constexpr (T == Tap::setup) {
    ++counts_.triangles_drawn;
    ++tracker_.at(counts_, T).triangles_drawn;
  } else if constexpr (T == Tap::span) {
    ++counts_.spans;
  } else if constexpr (T == Tap::interp) {
    DrawCounts& d = tracker_.at(counts_, T);
    if (d.state.tex_combine != fmt::tex_combine_e::TexOff) {
      ++counts_.textured;
      ++d.textured;
    }
  } else if constexpr (T == Tap::tex) {
    DrawCounts& d = tracker_.at(counts_, T);
    if (shades_per_pixel(d.state)) {
      ++counts_.shaded;
      ++d.shaded;
    }
  } else if constexpr (T == Tap::frag) {
    ++counts_.fragments;
    ++tracker_.at(counts_, T).fragments;
    const fmt::frag_t& f = b.prim;
    mon_.frag(f);
    if (fragment_hooks_) [[unlikely]]
      pass_fragment(f);
  } else if constexpr (T == Tap::pass) {
    ++counts_.depth_pass;
    ++tracker_.at(counts_, T).depth_pass;
    mon_.pass(b.prim);
  } else if constexpr (T == Tap::color) {
    DrawCounts& d = tracker_.at(counts_, T);
    if (d.state.blend.en) {
      ++counts_.blended;
      ++d.blended;
    }
  }
}

// Apart from on_tap, which a draw without fragment hooks runs for every fragment.
void CoreSim::pass_fragment(const fmt::frag_t& f) {
  for (ClockHook* h : *fragment_hooks_) h->fragment(*loop_, f);
}

CoreSim::TapCounts CoreSim::TapCounts::operator-(const TapCounts& o) const {
  TapCounts d;
  for (int i = 0; i < fmt::NUM_TAPS; ++i) {
    d.moved[i] = moved[i] - o.moved[i];
    d.waited[i] = waited[i] - o.waited[i];
    d.empty[i] = empty[i] - o.empty[i];
  }
  for (int i = 0; i < fmt::NUM_TAP_UNITS; ++i) {
    d.busy[i] = busy[i] - o.busy[i];
    d.stalled[i] = stalled[i] - o.stalled[i];
  }
  return d;
}

CoreSim::TapCounts CoreSim::tap_counts() const {
  // rs_core_taps' counters, inside the model (its instance u_taps), through
  // its DPI export rs_tap_count, in this model's scope.
  Verilated::threadContextp(ctx_.get());
  const svScope scope = svGetScopeFromName("rs_core.rs_core.u_taps");
  if (!scope) throw std::logic_error("CoreSim::tap_counts: no scope rs_core.rs_core.u_taps");
  const svScope before = svSetScope(scope);
  TapCounts c;
  using fmt::TapCount;
  const auto count = [](TapCount what, int index) { return uint64_t(rs_tap_count(int(what), index)); };
  for (int i = 0; i < fmt::NUM_TAPS; ++i) {
    c.moved[i] = count(TapCount::Moved, i);
    c.waited[i] = count(TapCount::Waited, i);
    c.empty[i] = count(TapCount::Empty, i);
  }
  for (int i = 0; i < fmt::NUM_TAP_UNITS; ++i) {
    c.busy[i] = count(TapCount::Busy, i);
    c.stalled[i] = count(TapCount::Stalled, i);
  }
  svSetScope(before);
  return c;
}

// The events of this clock (before its rising edge). The draw of each
// event is the draw its unit's input stream is in; the events of a clock are
// counted before that clock's tokens move on (a token is taken only once the
// unit is empty, or with the beat ahead of it leaving: what an event counts
// is always ahead of the token).
void CoreSim::count_events() {
  using fmt::Tap;
  Vrs_core& c = *top_;
  if (c.ev_cull_zero_o || c.ev_cull_back_o) ++tracker_.at(counts_, Tap::screen).culled;
  if (c.ev_depth_fail_o) ++tracker_.at(counts_, Tap::frag).depth_fail;
  counts_.clip_accepted += c.ev_clip_accept_o;
  counts_.clip_rejected += c.ev_clip_reject_o;
  counts_.clip_clipped += c.ev_clip_clip_o;
  // The engine clips one triangle at a time: its clocks from one clip_o to
  // the next belong to one triangle.
  if (c.ev_clip_clip_o) clip_current_ = 0;
  if (c.ev_clip_busy_o) {
    ++clip_.engine_cycles;
    clip_.engine_max = std::max(clip_.engine_max, ++clip_current_);
  }
  if (c.tri_valid_i && !c.tri_ready_o) {
    ++clip_.input_waits;
    clip_.input_waits_engine += c.ev_clip_busy_o;
  }
  counts_.dropped_range += c.ev_vp_drop_o;
  counts_.culled_zero += c.ev_cull_zero_o;
  counts_.culled_back += c.ev_cull_back_o;
  counts_.dropped_box += c.ev_setup_drop_o;
  counts_.rows += c.ev_span_row_o;
  counts_.depth_fail += c.ev_depth_fail_o;
  if (c.ev_clip_busy_o || c.ev_clip_reject_o || c.ev_vp_drop_o || c.ev_cull_zero_o || c.ev_cull_back_o ||
      c.ev_setup_drop_o || c.ev_depth_fail_o)
    last_beat_ = cycle_;
}

void CoreSim::set_cfg(const fmt::cfg_t& cfg) {
  if (cfg.fb_w != cfg_.fb_w || cfg.fb_h != cfg_.fb_h)
    throw std::invalid_argument("CoreSim::set_cfg: the viewport cannot change");
  cfg_ = cfg;
  put(top_->cfg_i, cfg_);
  tick();  // into the core's render-state register
  top_->clk_i = 0;
  top_->eval();
}

uint64_t CoreSim::clear() {
  mon_ = FrameMonitor(int(cfg_.fb_w), int(cfg_.fb_h));  // the ID and overdraw images belong to the frame
  const uint64_t start = cycle_;
  top_->clear_valid_i = 1;
  for (;;) {
    top_->clk_i = 0;
    top_->eval();
    const bool done = top_->clear_ready_o;
    tick();
    if (done) break;
  }
  top_->clear_valid_i = 0;
  top_->eval();
  return cycle_ - start;
}

// The draw's own hooks, in their order (clock_hook.hpp), then add_hook's.
uint64_t CoreSim::draw(const std::vector<fmt::clip_beat_t>& beats, StageSink* sink, const StallPlan& stalls,
                       const std::function<void(uint64_t)>& progress) {
  DrawLoop loop{*top_, *this, beats, cycle_};
  StallDice dice(stalls.seed);
  Stimulus stimulus(dice, stalls.input_gap);
  WriteStall write_stall(dice, stalls.output_stall, stalls.freeze_after, force_stall_);
  TapStall tap_stall(stalls.seed, stalls.tap_stall);
  FaultInjection fault(stalls, upset_pass_, fault_at_);
  Watchdog watchdog;
  ProgressHook report(progress);
  HookList hooks;
  hooks.add(stimulus);
  hooks.add(write_stall);
  if (stalls.tap_stall > 0) hooks.add(tap_stall);
  if (fault.armed()) hooks.add(fault);
  if (wave_) hooks.add(*wave_);
  hooks.add(watchdog);
  if (progress) hooks.add(report);
  for (ClockHook* h : hooks_) hooks.add(*h);
  return run(loop, hooks, sink);
}

// Each clock: the hooks drive the inputs, the core settles, the draw ends if
// it is done, the events are counted, the hooks see the settled core, the
// rising edge, the hooks see the core after it.
uint64_t CoreSim::run(DrawLoop& loop, const HookList& hooks, StageSink* sink) {
  const uint64_t texels0 = top_->tex_texels_o;
  last_beat_ = cycle_;
  sink_ = sink;
  loop_ = &loop;
  fragment_hooks_ = hooks.fragment.empty() ? nullptr : &hooks.fragment;
  struct EndDraw {  // the draw's sink and hooks only while it runs, whichever way it ends
    CoreSim& s;
    ~EndDraw() {
      s.sink_ = nullptr;
      s.loop_ = nullptr;
      s.fragment_hooks_ = nullptr;
    }
  } end_draw{*this};
  for (ClockHook* h : hooks.begin) h->begin(loop);
  for (;;) {
    for (ClockHook* h : hooks.drive) h->drive(loop);
    top_->clk_i = 0;
    top_->eval();
    if (loop.taken == loop.beats.size() && top_->idle_o) break;
    count_events();
    for (ClockHook* h : hooks.settled) h->settled(loop);
    rise();  // settled by the eval above; the taps of this clock go to the sink
    for (ClockHook* h : hooks.clocked) h->clocked(loop);
  }
  for (ClockHook* h : hooks.end) h->end(loop);
  top_->eval();
  counts_.texels += uint32_t(top_->tex_texels_o - uint32_t(texels0));  // modulo the counter's 32 bits
  return cycle_ - loop.start;
}

uint64_t CoreSim::load_textures(const host::TexPacking& p) {
  if (!top_->idle_o) throw std::logic_error("CoreSim::load_textures: the core is not idle");
  const uint64_t start = cycle_;
  trace_paused_ = true;  // a load is not part of a draw's trace
  for (size_t i = 0; i < p.desc.size(); ++i) {
    top_->tex_desc_wr_en_i = 1;
    top_->tex_desc_wr_idx_i = uint32_t(i);
    put(top_->tex_desc_wr_i, p.desc[i]);
    tick();
  }
  top_->tex_desc_wr_en_i = 0;
  top_->tex_mem_wr_en_i = 1;
  for (const host::TexWrite& w : p.writes) {
    top_->tex_mem_wr_addr_i = uint32_t(w.addr);
    top_->tex_mem_wr_data_i = w.texel;
    tick();
  }
  top_->tex_mem_wr_en_i = 0;
  top_->clk_i = 0;
  top_->eval();
  trace_paused_ = false;
  return cycle_ - start;
}

uint64_t CoreSim::tex_stalls() const { return top_->tex_stalls_o; }

uint64_t CoreSim::rop_interlocks() const { return top_->rop_interlocks_o; }

CoreSim::UnitClocks CoreSim::UnitClocks::operator-(const UnitClocks& o) const {
  UnitClocks d;
  for (int i = 0; i < N; ++i) d.edges[size_t(i)] = edges[size_t(i)] - o.edges[size_t(i)];
  return d;
}

CoreSim::UnitClocks CoreSim::unit_clocks() const {
  const auto& r = *top_->rootp;  // the gates' counters, public by name (rs_clock_gate)
  return {{r.rs_core__DOT__u_clip_cg__DOT__edges_q, r.rs_core__DOT__u_vp_cg__DOT__edges_q,
           r.rs_core__DOT__u_cull_cg__DOT__edges_q, r.rs_core__DOT__u_setup_cg__DOT__edges_q,
           r.rs_core__DOT__u_texture__DOT__u_pipe_cg__DOT__edges_q,
           r.rs_core__DOT__u_shading__DOT__u_shade_cg__DOT__edges_q,
           r.rs_core__DOT__u_rop__DOT__u_blend_cg__DOT__edges_q}};
}

void CoreSim::readback(std::vector<uint32_t>& color, std::vector<uint32_t>& depth) {
  const int w = int(cfg_.fb_w), h = int(cfg_.fb_h);
  color.assign(size_t(h) << fmt::FB_DIM_BITS, 0);
  depth.assign(size_t(h) << fmt::FB_DIM_BITS, 0);
  trace_paused_ = true;  // read-back cycles are not part of the trace (nor of any window)
  top_->rb_en_i = 1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint32_t a = uint32_t(FrameBuffer::addr(uint64_t(x), uint64_t(y)));
      top_->rb_addr_i = a;
      tick();
      top_->clk_i = 0;
      top_->eval();
      color[a] = top_->rb_color_o;
      depth[a] = top_->rb_depth_o;
    }
  top_->rb_en_i = 0;
  top_->eval();
  trace_paused_ = false;
}

Frame CoreSim::frame() {
  std::vector<uint32_t> color, depth;
  readback(color, depth);
  return make_frame(cfg_, color, depth, mon_);
}

}  // namespace rs
