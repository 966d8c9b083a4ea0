// Unit bench: the stream plumbing, rs_fifo (DEPTH 4, as rs_core's span FIFO)
// and rs_stream_reg: every beat comes out once, in order, under random input
// gaps and output stalls; the flags follow the occupancy (FIFO: ready_o low
// exactly when four beats are held, valid_o and empty_o from the count; stream
// register: ready_o = !valid_o || ready_i); full throughput without stalls.
#include "bench_common.hpp"

namespace rs::bench {
namespace {

struct Word {
  uint32_t v = 0;
  bool operator==(const Word&) const = default;
  std::string describe() const {
    std::string s = "{";  // (built up: GCC 12 warns falsely on "{" + ... + "}")
    s += std::to_string(v);
    s += '}';
    return s;
  }
};

constexpr int kFifoDepth = 4;

StreamIo<Word, Word> fifo_io(int* count) {
  StreamIo<Word, Word> io;
  io.drive_in = [](Units& u, bool valid, const Word* w) {
    u->fifo_valid_i = valid;
    if (w) u->fifo_data_i = w->v;
  };
  io.in_ready = [](Units& u) { return bool(u->fifo_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->fifo_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->fifo_valid_o); };
  io.out_beat = [](Units& u) { return Word{u->fifo_data_o}; };
  io.busy = [](Units& u) { return !u->fifo_empty_o; };
  io.on_clock = [count](Units& u, bool offered, bool ready) -> std::string {
    // The occupancy, counted here from the handshakes.
    const std::string held = " with " + std::to_string(*count) + " beats held";
    if (bool(u->fifo_ready_o) != (*count < kFifoDepth)) return "ready_o is " + std::to_string(u->fifo_ready_o) + held;
    if (bool(u->fifo_valid_o) != (*count > 0)) return "valid_o is " + std::to_string(u->fifo_valid_o) + held;
    if (bool(u->fifo_empty_o) != (*count == 0)) return "empty_o is " + std::to_string(u->fifo_empty_o) + held;
    *count += int(offered && u->fifo_ready_o) - int(u->fifo_valid_o && ready);
    return "";
  };
  return io;
}

StreamIo<Word, Word> sreg_io() {
  StreamIo<Word, Word> io;
  io.drive_in = [](Units& u, bool valid, const Word* w) {
    u->sreg_valid_i = valid;
    if (w) u->sreg_data_i = w->v;
  };
  io.in_ready = [](Units& u) { return bool(u->sreg_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->sreg_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->sreg_valid_o); };
  io.out_beat = [](Units& u) { return Word{u->sreg_data_o}; };
  io.busy = [](Units& u) { return bool(u->sreg_valid_o); };
  io.on_clock = [](Units& u, bool, bool ready) -> std::string {
    if (bool(u->sreg_ready_o) != (!u->sreg_valid_o || ready)) return "ready_o is not !valid_o || ready_i";
    return "";
  };
  return io;
}

std::vector<Word> words(uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<Word> v;
  for (int i = 0; i < n; ++i) v.push_back({uint32_t(rng())});
  // Repeated values too: order is still checked by position.
  for (int i = 0; i < 50; ++i) v.push_back({uint32_t(i / 10)});
  return v;
}

class StreamBench : public ::testing::TestWithParam<StallPlan> {};

TEST_P(StreamBench, Fifo) {
  const std::vector<Word> in = words(0xF1F0, 20000);
  Units u;
  int count = 0;
  RunLog<Word> log = run_stream(u, fifo_io(&count), in, GetParam(), DropOwner::Newest, in.size());
  expect_same_stream(in, log.out, "rs_fifo", log.ok);
  ASSERT_TRUE(log.ok);
  EXPECT_EQ(count, 0);
  if (GetParam().none()) {
    for (size_t i = 0; i < in.size(); ++i) {
      ASSERT_EQ(log.in_cycle[i], i) << "one beat in per clock";
      ASSERT_EQ(log.out_cycle[i], i + 1) << "one beat out per clock, one clock through";
    }
  }
}

TEST_P(StreamBench, StreamReg) {
  const std::vector<Word> in = words(0x5E60, 20000);
  Units u;
  RunLog<Word> log = run_stream(u, sreg_io(), in, GetParam(), DropOwner::Newest, in.size());
  expect_same_stream(in, log.out, "rs_stream_reg", log.ok);
  ASSERT_TRUE(log.ok);
  if (GetParam().none()) {
    for (size_t i = 0; i < in.size(); ++i) {
      ASSERT_EQ(log.in_cycle[i], i) << "one beat in per clock";
      ASSERT_EQ(log.out_cycle[i], i + 1) << "one beat out per clock, one clock through";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Stalls, StreamBench, ::testing::ValuesIn(stall_plans()), plan_name);

// The FIFO holds exactly DEPTH beats against a blocked output, loses none,
// and drains them in order. The beat it refuses while full stays offered, as
// the valid/ready rule wants (withdrawing it fails the input's stream
// check), and enters in the clock after the first beat leaves.
TEST(StreamDirected, FifoFillsToDepthAndDrains) {
  Units u;
  u->fifo_ready_i = 0;
  int taken = 0;
  for (int c = 0; c < 12; ++c) {
    u->fifo_valid_i = 1;
    u->fifo_data_i = 100 + taken;
    u.settle();
    if (u->fifo_ready_o) ++taken;
    u.edge();
  }
  EXPECT_EQ(taken, kFifoDepth);
  u->fifo_ready_i = 1;
  for (int i = 0; i <= kFifoDepth; ++i) {
    u.settle();
    ASSERT_TRUE(u->fifo_valid_o);
    EXPECT_EQ(u->fifo_data_o, uint32_t(100 + i));
    const bool in = u->fifo_valid_i && u->fifo_ready_o;
    EXPECT_EQ(in, i == 1) << "clock " << i << " of the drain";
    u.edge();
    if (in) u->fifo_valid_i = 0;
  }
  u.settle();
  EXPECT_FALSE(u->fifo_valid_o);
  EXPECT_TRUE(u->fifo_empty_o);
}

// With the FIFO full, a beat can enter in the clock one leaves only if ready_o
// says so (it does not: ready_o is low when full, whatever ready_i is).
TEST(StreamDirected, FifoFullTakesNothingEvenWhileDraining) {
  Units u;
  u->fifo_ready_i = 0;
  u->fifo_valid_i = 1;
  for (int c = 0; c < kFifoDepth; ++c) {
    u->fifo_data_i = c;
    u.tick();
  }
  u->fifo_ready_i = 1;
  u->fifo_data_i = 99;
  u.settle();
  EXPECT_FALSE(u->fifo_ready_o);
  EXPECT_TRUE(u->fifo_valid_o);
  EXPECT_EQ(u->fifo_data_o, 0u);
  u.edge();
  u.settle();
  EXPECT_TRUE(u->fifo_ready_o);
  EXPECT_EQ(u->fifo_data_o, 1u);
}

}  // namespace
}  // namespace rs::bench
