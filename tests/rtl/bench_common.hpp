// Shared machinery of the unit benches (tests/rtl/*_test.cpp).
//
// * Units: the verilated rs_units_top (every RTL unit side by side, a port
//   prefix per unit), reset, one clock at a time.
// * run_stream(): drives one unit's input stream from a vector of beats and
//   takes its output stream, with seeded random gaps on the input (valid low
//   between beats; a beat once offered is held until taken) and random
//   back-pressure on the output (ready low). Every clock it checks the
//   handshake rule on the output: once valid_o is high it stays high with
//   the same data until the beat is taken. Drop pulses are attributed to the
//   input they belong to.
// * expect_same_stream(): the RTL's beats against the model's, bit for bit,
//   in order, naming the first difference field by field.
// * Vector generators: screen-space triangles of many shapes, turned into
//   clip-space (rs_viewport input) or snapped screen-space (rs_cull input) beats.
#pragma once

#include <gtest/gtest.h>
#include <verilated.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "../../sim/harness/ports.hpp"
#include "Vrs_units.h"
#include "rs_model.hpp"

namespace rs::bench {

// Packed structs in and out of Verilator ports: the harness's (sim/harness/ports.hpp).
using port::get;
using port::put;

// ---------------------------------------------------------------------------
// Stall plans: every bench runs under each; the results must not change.
struct StallPlan {
  std::string name;
  double in_gap = 0.0;     // chance per clock that the source starts a gap (no beat offered)
  double out_stall = 0.0;  // chance per clock that the sink starts holding ready low
  int burst = 1;           // a gap or a stall lasts 1..burst clocks
  uint32_t seed = 1;
  bool none() const { return in_gap == 0.0 && out_stall == 0.0; }
};
inline void PrintTo(const StallPlan& p, std::ostream* os) { *os << p.name; }
// none, gaps30_stall30, gaps50_stall50, bursts (long gaps and stalls), stall70 (output only)
const std::vector<StallPlan>& stall_plans();
std::string plan_name(const ::testing::TestParamInfo<StallPlan>& info);

// ---------------------------------------------------------------------------
// The verilated model of every unit.
class Units {
 public:
  Units();  // every input low, four clocks of reset
  ~Units();
  Units(const Units&) = delete;
  Units& operator=(const Units&) = delete;

  Vrs_units& top() { return *top_; }
  Vrs_units* operator->() { return top_.get(); }
  // Clock low and evaluate: this clock's inputs are settled, outputs can be sampled.
  void settle();
  // The rising edge that ends this clock.
  void edge();
  // settle() then edge().
  void tick() {
    settle();
    edge();
  }
  uint64_t cycle() const { return cycle_; }

 private:
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Vrs_units> top_;
  uint64_t cycle_ = 0;
};

// ---------------------------------------------------------------------------
// One unit's streams, as seen by run_stream().
template <typename In, typename Out>
struct StreamIo {
  std::function<void(Units&, bool valid, const In* beat)> drive_in;  // valid_i and the beat
  std::function<bool(Units&)> in_ready;                              // ready_o
  std::function<void(Units&, bool ready)> drive_out_ready;           // ready_i
  std::function<bool(Units&)> out_valid;                             // valid_o
  std::function<Out(Units&)> out_beat;                               // the beat on the output
  std::function<bool(Units&)> busy;       // the unit still holds something (end of run)
  std::function<unsigned(Units&)> events; // drop pulses this clock, a bit per kind (may be empty)
  // Optional extra checks every clock, after settling: (offered, ready_i). A
  // non-empty message is a failure; the run stops there.
  std::function<std::string(Units&, bool offered, bool ready)> on_clock;
};

// Which input a drop pulse belongs to.
enum class DropOwner {
  Newest,  // the input taken most recently, this clock included (a unit that holds one, or drops on entry)
  Oldest,  // the oldest input not yet resolved by an output beat or a drop (an in-order pipeline)
};

struct Drop {
  uint64_t index;  // position of the input in the input vector
  unsigned kind;   // the unit's event bits
  bool operator==(const Drop&) const = default;
};

template <typename Out>
struct RunLog {
  std::vector<Out> out;
  std::vector<uint64_t> out_cycle;  // clock of each output beat
  std::vector<uint64_t> in_cycle;   // clock each input was taken
  std::vector<Drop> drops;
  uint64_t cycles = 0;              // clocks from the start to the unit being empty
  uint64_t held_beats = 0;          // clocks an output beat waited on ready_i (the stalls met one)
  uint64_t input_gaps = 0;          // clocks the source withheld a beat it had
  bool ok = true;                   // false: a handshake violation or the watchdog (already reported)
};

inline constexpr uint64_t kWatchdogCycles = 200000;

// max_out: more output beats than this is a failure (a unit that repeats a beat
// forever must not take the bench down with it); give the model's count.
template <typename In, typename Out>
RunLog<Out> run_stream(Units& u, const StreamIo<In, Out>& io, const std::vector<In>& in, const StallPlan& plan,
                       DropOwner owner, size_t max_out) {
  RunLog<Out> log;
  std::mt19937 rng(plan.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> burst(1, std::max(1, plan.burst));
  size_t next = 0;
  bool holding = false;  // a beat offered and not yet taken: it must stay offered
  int gap_left = 0, stall_left = 0;
  bool prev_wait = false;  // valid_o high and not taken in the last clock
  Out prev{};
  uint64_t resolved = 0;
  int64_t last_taken = -1;
  const uint64_t start = u.cycle();
  uint64_t last_activity = start;
  int idle_clocks = 0;
  for (;;) {
    // Source: gaps only between beats.
    bool offer = false;
    if (holding) {
      offer = true;
    } else if (next < in.size()) {
      if (gap_left > 0) {
        --gap_left;
      } else if (plan.in_gap > 0 && u01(rng) < plan.in_gap) {
        gap_left = burst(rng) - 1;
        ++log.input_gaps;
      } else {
        offer = true;
      }
    }
    io.drive_in(u, offer, offer ? &in[next] : nullptr);
    // Sink: back-pressure at random.
    bool ready = true;
    if (stall_left > 0) {
      --stall_left;
      ready = false;
    } else if (plan.out_stall > 0 && u01(rng) < plan.out_stall) {
      stall_left = burst(rng) - 1;
      ready = false;
    }
    io.drive_out_ready(u, ready);
    u.settle();

    const bool v = io.out_valid(u);
    Out d{};
    if (v) d = io.out_beat(u);
    if (prev_wait) {
      if (!v) {
        ADD_FAILURE() << "handshake: valid_o fell at clock " << u.cycle() << " before its beat was taken:\n  "
                      << prev.describe();
        log.ok = false;
        return log;
      }
      if (!(d == prev)) {
        ADD_FAILURE() << "handshake: the beat changed at clock " << u.cycle() << " while waiting for ready_i:\n  was "
                      << prev.describe() << "\n  now " << d.describe();
        log.ok = false;
        return log;
      }
    }
    if (io.on_clock) {
      const std::string err = io.on_clock(u, offer, ready);
      if (!err.empty()) {
        ADD_FAILURE() << "clock " << u.cycle() << ": " << err;
        log.ok = false;
        return log;
      }
    }
    bool active = false;
    if (offer && io.in_ready(u)) {
      last_taken = int64_t(next);
      log.in_cycle.push_back(u.cycle() - start);
      ++next;
      holding = false;
      active = true;
    } else {
      holding = offer;
    }
    if (v && ready) {
      if (log.out.size() >= max_out) {
        ADD_FAILURE() << "more output beats than the " << max_out << " expected, at clock " << u.cycle() << " ("
                      << next << " of " << in.size() << " inputs taken); the extra beat:\n  " << d.describe();
        log.ok = false;
        return log;
      }
      log.out.push_back(d);
      log.out_cycle.push_back(u.cycle() - start);
      ++resolved;
      active = true;
    }
    const unsigned ev = io.events ? io.events(u) : 0u;
    if (ev) {
      if (log.drops.size() >= in.size()) {
        ADD_FAILURE() << "more drop pulses than inputs, at clock " << u.cycle();
        log.ok = false;
        return log;
      }
      if (owner == DropOwner::Newest) {
        if (last_taken < 0) {
          ADD_FAILURE() << "a drop pulse at clock " << u.cycle() << " before any input was taken";
          log.ok = false;
          return log;
        }
        log.drops.push_back({uint64_t(last_taken), ev});
      } else {
        log.drops.push_back({resolved++, ev});
      }
      active = true;
    }
    prev_wait = v && !ready;
    log.held_beats += prev_wait;
    prev = d;
    if (active) last_activity = u.cycle();
    const bool empty = next == in.size() && !offer && !v && !io.busy(u);
    if (empty) {
      if (idle_clocks == 0) log.cycles = u.cycle() - start;
      // A few quiet clocks at the end: nothing may come out of an empty unit.
      if (++idle_clocks > 8) break;
    } else if (idle_clocks > 0) {
      ADD_FAILURE() << "the unit reported empty, then became busy again at clock " << u.cycle();
      log.ok = false;
      return log;
    }
    u.edge();
    if (u.cycle() - last_activity > kWatchdogCycles) {
      ADD_FAILURE() << "watchdog: nothing moved for " << kWatchdogCycles << " clocks (" << next << " of "
                    << in.size() << " inputs taken, " << log.out.size() << " beats out)";
      log.ok = false;
      return log;
    }
  }
  io.drive_in(u, false, nullptr);
  io.drive_out_ready(u, false);
  u.settle();
  // The plan did what it says: with enough traffic, stalls met waiting beats
  // and gaps came between inputs.
  if (log.ok && plan.out_stall > 0 && log.out.size() >= 50) {
    EXPECT_GT(log.held_beats, 0u) << plan.name << ": no output beat ever waited on a stall";
  }
  if (log.ok && plan.in_gap > 0 && in.size() >= 50) {
    EXPECT_GT(log.input_gaps, 0u) << plan.name << ": no gap in the input";
  }
  return log;
}

// The RTL's beats against the model's: same beats, same order, bit for bit.
// complete = false (a run that stopped early): only the beats the RTL gave are checked.
template <typename T>
void expect_same_stream(const std::vector<T>& want, const std::vector<T>& got, const std::string& what,
                        bool complete = true) {
  const size_t n = std::min(want.size(), got.size());
  for (size_t i = 0; i < n; ++i) {
    if (!(want[i] == got[i])) {
      ADD_FAILURE() << what << ": beat " << i << " of " << want.size() << " differs:\n  model " << want[i].describe()
                    << "\n  rtl   " << got[i].describe();
      return;
    }
  }
  if (want.size() != got.size() && (complete || got.size() > want.size())) {
    ADD_FAILURE() << what << ": the model has " << want.size() << " beats, the RTL " << got.size()
                  << (want.size() > got.size() ? "; next model beat " + want[n].describe()
                                               : "; next RTL beat " + got[n].describe());
  }
}

void expect_same_drops(const std::vector<Drop>& want, const std::vector<Drop>& got, const std::string& what,
                       bool complete = true);

// ---------------------------------------------------------------------------
// Render states and vectors.
fmt::cfg_t make_cfg(int w, int h);

// A unit that latches draw state: the draw state token st sent into its input
// stream (valid_i and its beat from drive, ready_o from ready) and taken out
// of its output (ready_i from drive_out, valid_o and the beat from out) before
// a run: the token must come out unchanged, and the unit must then be empty.
template <typename InBeat, typename OutBeat>
void send_state(Units& u, const fmt::draw_state_t& st, const std::function<void(Units&, bool, const InBeat*)>& drive,
                const std::function<bool(Units&)>& ready, const std::function<void(Units&, bool)>& drive_out,
                const std::function<bool(Units&)>& out_valid, const std::function<OutBeat(Units&)>& out) {
  const InBeat tok = InBeat::from_state(st);
  bool taken = false, out_seen = false;
  for (int clock = 0; clock < 100 && !out_seen; ++clock) {
    drive(u, !taken, taken ? nullptr : &tok);
    drive_out(u, true);
    u.settle();
    if (out_valid(u)) {
      const OutBeat b = out(u);
      EXPECT_EQ(b.kind, fmt::beat_kind_e::BeatState) << "a primitive out of an empty unit";
      EXPECT_TRUE(b.state == st) << "the token changed on its way: " << b.describe();
      out_seen = true;
    }
    if (!taken && ready(u)) taken = true;
    u.edge();
  }
  drive(u, false, nullptr);
  drive_out(u, false);
  u.settle();
  ASSERT_TRUE(taken && out_seen) << "the state token did not pass through the unit";
}

// A triangle in continuous screen space, pixels (row 0 at the top), with
// vertex depth in [0, 1] and the values of the SrcVertex attributes in their
// vertex formats (colours 8.16); the other rows' slots are unused.
struct ScreenTri {
  std::array<double, 3> x{}, y{}, z{};
  std::array<std::array<uint64_t, fmt::NUM_ATTRS>, 3> attr{};
};

enum class Shape {
  Any,       // vertices anywhere over the viewport and a margin around it
  Small,     // a few pixels
  Tiny,      // below a pixel
  Sliver,    // long and thin
  Huge,      // vertices out to the guard band
  Axis,      // a horizontal and a vertical edge, vertices on pixel centres
  Outside,   // entirely outside the viewport (inside the guard band)
};
inline constexpr Shape kAllShapes[] = {Shape::Any,  Shape::Small, Shape::Tiny,   Shape::Sliver,
                                       Shape::Huge, Shape::Axis,  Shape::Outside};

using Rng = std::mt19937_64;
ScreenTri random_screen_tri(Rng& rng, const fmt::cfg_t& cfg, Shape shape);
Shape random_shape(Rng& rng);

// Snapped to 16.8 and clamped into the guard band: an rs_cull input. Its
// AttrRhw rows get rhw_rows() of w = 1 + 3 z.
fmt::screen_tri_t to_screen(const ScreenTri& t, uint64_t id);
// Back to clip space with a random w per vertex: an rs_viewport input. The
// slots of SrcViewport rows, don't-care there, hold a pattern of the vertex.
fmt::clip_tri_t to_clip(const ScreenTri& t, const fmt::cfg_t& cfg, uint64_t id, Rng& rng);

// The AttrRhw rows of a screen triangle whose vertices lie at depth w[i]:
// round(2^RHW_FRAC_BITS min(w) / w[i]), as rs_viewport computes them.
void rhw_rows(fmt::screen_tri_t& t, const std::array<double, 3>& w);
// A value of row k for random vertices: mostly in its range [0, 1.0] (0 and
// 1.0 often), sometimes any VTX_ATTR_BITS value.
uint64_t random_attr(Rng& rng, size_t k);
// A fragment's colour rows R, G, B, A; every row but depth and colour gets a
// pattern of the colour, within its out_bits (rs_depth passes them through).
void set_colour(fmt::frag_t& f, std::array<uint64_t, 4> rgba);
// Sets a vertex's Z, its colour rows R, G, B, A and every other row to `other`.
void set_attrs(fmt::screen_vtx_t& v, uint64_t z, std::array<uint64_t, 4> rgba, uint64_t other);

// A screen triangle from exact 16.8 subpixel coordinates.
fmt::screen_tri_t screen_tri(uint64_t id, std::array<int64_t, 6> xy, Rng& rng);

// Random attributes: Z in UNORM24, the SrcVertex rows in their formats (mostly
// in range), the AttrRhw rows from w = 1 + 3 Z / (2^24 - 1).
void random_attrs(Rng& rng, fmt::screen_tri_t& t);

// A random draw state of id: any cull mode, depth test, function and write,
// colour mask; attr_en every row (a quarter of the time), none (an eighth) or
// any mix.
fmt::draw_state_t random_draw_state(Rng& rng, uint64_t id);

// prims with a state token (random_draw_state) before the first and then
// after every 1..2 every primitives, as beats of union Beat.
template <typename Beat, typename Prim>
std::vector<Beat> with_tokens(const std::vector<Prim>& prims, Rng& rng, int every) {
  std::vector<Beat> out;
  uint64_t id = 0;
  int left = 0;
  for (const Prim& p : prims) {
    if (left-- <= 0) {
      out.push_back(Beat::from_state(random_draw_state(rng, id++)));
      left = 1 + int(rng() % uint64_t(2 * every));
    }
    out.push_back(Beat::from_prim(p));
  }
  out.push_back(Beat::from_state(random_draw_state(rng, id++)));  // a token last, behind the last primitive
  return out;
}

// The model chain: a screen triangle through rs_cull (the reset state: no culling).
std::optional<fmt::cull_tri_t> model_cull(const fmt::screen_tri_t& t);

// Directed screen-space triangles for rs_setup and below, in a viewport of w x h
// (stiff cases: slivers, sub-pixel, guard band, horizontal and vertical edges,
// vertices on pixel centres, outside the viewport, steep attribute gradients).
std::vector<fmt::screen_tri_t> directed_screen_tris(const fmt::cfg_t& cfg, Rng& rng);

// Valid rs_setup inputs for a viewport: directed_screen_tris() in both windings,
// n_clip random clip-space triangles through the model's rs_viewport and rs_cull,
// n_screen random screen triangles through the model's rs_cull; tri_id = index.
std::vector<fmt::cull_tri_t> setup_inputs(const fmt::cfg_t& cfg, uint64_t seed, int n_clip, int n_screen);
// The model's rs_setup of those that it does not drop: valid rs_span inputs.
std::vector<fmt::setup_tri_t> span_inputs(const fmt::cfg_t& cfg, uint64_t seed, int n_clip, int n_screen);

}  // namespace rs::bench
