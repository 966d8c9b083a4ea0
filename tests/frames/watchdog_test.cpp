// The watchdog: a core whose colour write is held off for good must be
// stopped with rs::WatchdogError about WATCHDOG_CYCLES after the last beat,
// not simulated forever. The test bounds the run in simulated cycles (the
// progress callback aborts a run that goes far past the deadline), so a
// broken watchdog fails the test instead of hanging it.
#include <gtest/gtest.h>

#include <string>

#include "frames_common.hpp"

namespace rs::test {
namespace {

// Notes the cycle of the last beat on any stream.
struct BeatClock : StageSink {
  const CoreSim& sim;
  uint64_t last = 0, frags = 0, passes = 0, inputs = 0;
  explicit BeatClock(const CoreSim& s) : sim(s) {}
  void beat() { last = sim.cycle(); }
  static bool prim(fmt::beat_kind_e k) { return k == fmt::beat_kind_e::BeatPrim; }
  void input(const fmt::clip_beat_t& b) override { beat(), inputs += prim(b.kind); }
  void screen(const fmt::screen_beat_t&) override { beat(); }
  void cull(const fmt::cull_beat_t&) override { beat(); }
  void setup(const fmt::setup_beat_t&) override { beat(); }
  void span(const fmt::span_beat_t&) override { beat(); }
  void frag(const fmt::frag_beat_t& b) override { beat(), frags += prim(b.kind); }
  void pass(const fmt::frag_beat_t& b) override { beat(), passes += prim(b.kind); }
};

struct RanAway : std::runtime_error {
  using std::runtime_error::runtime_error;
};

TEST(FramesWatchdog, StuckColourWriteEndsTheRun) {
  const Input in = scene_input("sphere", 160, 120);
  const Result model = run_model(in);
  ASSERT_GT(model.counts.fragments, 0u);

  CoreSim sim(in.cfg);
  sim.clear();
  sim.force_stall(true);
  BeatClock clock(sim);
  const uint64_t start = sim.cycle();
  // Far more than a stuck run may take; progress() is called every 65536 cycles.
  const uint64_t give_up = start + 10 * CoreSim::WATCHDOG_CYCLES + 1'000'000;
  try {
    sim.draw(in.beats, &clock, {}, [&](uint64_t) {
      if (sim.cycle() > give_up) throw RanAway("no watchdog after " + std::to_string(sim.cycle() - start) + " cycles");
    });
    FAIL() << "draw() returned with the colour write stalled";
  } catch (const WatchdogError& e) {
    EXPECT_NE(std::string(e.what()).find("watchdog"), std::string::npos) << e.what();
    EXPECT_EQ(e.cycle, sim.cycle());
    EXPECT_GT(e.cycle - clock.last, CoreSim::WATCHDOG_CYCLES) << e.what();
    // Events that are not stream beats (a triangle dropped by setup) may come
    // a setup latency after the last beat, and count as activity too.
    EXPECT_LE(e.cycle - clock.last, CoreSim::WATCHDOG_CYCLES + 64) << e.what();
  } catch (const RanAway& e) {
    FAIL() << e.what();
  }
  // It was stuck, not finished: fragments came, none got past the depth
  // unit into the stalled colour write, and the work was not done.
  EXPECT_GT(clock.frags, 0u);
  EXPECT_EQ(clock.passes, 0u);
  EXPECT_LT(clock.frags, model.counts.fragments);
}

// force_stall blocks only the colour write: a stream that writes nothing
// (the sphere's back faces alone, all culled) finishes without a watchdog.
TEST(FramesWatchdog, NothingToWriteIsNotStuck) {
  const Input in = scene_input("sphere", 160, 120);
  Input back = in;
  back.beats.clear();
  ASSERT_EQ(in.beats.front().kind, fmt::beat_kind_e::BeatState);
  const fmt::draw_state_t st = in.beats.front().state;
  ASSERT_EQ(st.cull_mode, fmt::cull_mode_e::CullBack);
  back.beats.push_back(in.beats.front());  // the sphere's draw: back faces culled
  for (const auto& t : in.beats) {
    if (t.kind != fmt::beat_kind_e::BeatPrim) continue;
    const auto screen = rs_viewport(in.cfg, t.prim);
    CullResult why = CullResult::Kept;
    if (screen && !rs_cull(st, *screen, &why) && why == CullResult::BackFace) back.beats.push_back(t);
    if (back.triangles() == 8) break;
  }
  ASSERT_EQ(back.triangles(), 8u);
  CoreSim sim(in.cfg);
  sim.clear();
  sim.force_stall(true);
  BeatClock clock(sim);
  EXPECT_NO_THROW(sim.draw(back.beats, &clock));
  EXPECT_EQ(clock.inputs, back.triangles());
  EXPECT_EQ(clock.frags, 0u);
  EXPECT_EQ(sim.counts().culled_back, back.triangles());
}

}  // namespace
}  // namespace rs::test
