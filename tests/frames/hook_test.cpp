// Clock hooks added to a CoreSim (clock_hook.hpp): a hook sees every clock
// of a draw in its steps and every fragment, changes nothing it does not
// drive, ends the draw by throwing, and is gone once removed.
#include <gtest/gtest.h>

#include <stdexcept>

#include "clock_hook.hpp"
#include "frames_common.hpp"

namespace rs::test {
namespace {

// Counts the steps it is called in.
struct StepCounter : ClockHook {
  uint64_t begins = 0, drives = 0, settles = 0, clocks = 0, fragments = 0, ends = 0;
  uint64_t first_cycle = 0, last_cycle = 0;  // seen in the clocked step
  unsigned phases() const override { return Begin | Drive | Settled | Clocked | Fragment | End; }
  void begin(DrawLoop& d) override {
    ++begins;
    first_cycle = d.sim.cycle();
  }
  void drive(DrawLoop&) override { ++drives; }
  void settled(DrawLoop&) override { ++settles; }
  void clocked(DrawLoop& d) override {
    ++clocks;
    last_cycle = d.sim.cycle();
  }
  void fragment(DrawLoop&, const fmt::frag_t&) override { ++fragments; }
  void end(DrawLoop&) override { ++ends; }
};

TEST(FramesHooks, AHookSeesEveryClockOfADraw) {
  const Input in = scene_input("sphere", 160, 120);
  CoreSim plain(in.cfg);
  plain.clear();
  const uint64_t cycles = plain.draw(in.beats);

  CoreSim sim(in.cfg);
  StepCounter count;
  sim.add_hook(count);
  sim.clear();
  const uint64_t start = sim.cycle();
  EXPECT_EQ(sim.draw(in.beats), cycles) << "a hook that drives nothing changes no cycle";
  EXPECT_EQ(count.begins, 1u);
  EXPECT_EQ(count.ends, 1u);
  EXPECT_EQ(count.first_cycle, start);
  EXPECT_EQ(count.clocks, cycles);
  EXPECT_EQ(count.settles, cycles);
  EXPECT_EQ(count.drives, cycles + 1) << "the last clock is driven, found done and not clocked";
  EXPECT_EQ(count.last_cycle, start + cycles);
  EXPECT_EQ(count.fragments, sim.counts().fragments);
  EXPECT_EQ(sim.frame().color, plain.frame().color);

  sim.remove_hook(count);
  sim.clear();
  sim.draw(in.beats);
  EXPECT_EQ(count.clocks, cycles) << "a removed hook is not called";
}

struct Stop : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws after `after` clocks of a draw.
struct StopAfter : ClockHook {
  uint64_t after, start = 0;
  explicit StopAfter(uint64_t n) : after(n) {}
  unsigned phases() const override { return Begin | Clocked; }
  void begin(DrawLoop& d) override { start = d.start; }
  void clocked(DrawLoop& d) override {
    if (d.sim.cycle() - start == after) throw Stop("stopped");
  }
};

TEST(FramesHooks, AThrowingHookEndsTheDraw) {
  const Input in = scene_input("sphere", 160, 120);
  CoreSim sim(in.cfg);
  StopAfter stop(500);
  sim.add_hook(stop);
  sim.clear();
  const uint64_t start = sim.cycle();
  EXPECT_THROW(sim.draw(in.beats), Stop);
  EXPECT_EQ(sim.cycle(), start + 500);
}

}  // namespace
}  // namespace rs::test
