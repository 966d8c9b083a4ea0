// rs_stream_check fires on a broken handshake and only then.
//
// The verilated rs_assert_top (the checker alone, on a stream of fragments)
// is driven clock by clock: legal traffic of every kind must pass; a valid
// dropped before its beat is taken, and a beat whose data changes while it
// waits (anywhere in the beat, also in the clock it is taken), must each fail
// in the clock it happens, with the message that says what went wrong; a
// beat whose source registers were not clocked (src_en_i low) is not
// compared, and one whose were is, in the next clock. The
// context is told not to abort on an error (fatalOnError(false)), so that a
// failing assertion is seen as VerilatedContext::gotError() plus its message
// on stdout; the models of the benches and of the core abort instead.
//
// The checker's X checks ($isunknown on valid, ready and an offered beat)
// cannot fire here: Verilator simulates two states and folds them away.
#include <gtest/gtest.h>
#include <verilated.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "Vrs_assert.h"
#include "rs_formats.hpp"

namespace rs::bench {
namespace {

class Checker {
 public:
  Checker() {
    ctx_ = std::make_unique<VerilatedContext>();
    ctx_->fatalOnError(false);  // a failing assertion sets gotError() and the simulation goes on
    top_ = std::make_unique<Vrs_assert>(ctx_.get(), "TOP");
    top_->clk_i = 0;
    top_->rst_ni = 0;
    top_->valid_i = 0;
    top_->ready_i = 0;
    top_->src_en_i = 1;
    top_->eval();
    for (int i = 0; i < 3; ++i) clock(false, false, {});
    top_->rst_ni = 1;
  }
  ~Checker() {
    // As in the benches: Verilator 5.006 unregisters a model's scopes from the
    // thread's current context, which must be this model's own.
    Verilated::threadContextp(ctx_.get());
    top_->final();
    top_.reset();
  }
  Checker(const Checker&) = delete;
  Checker& operator=(const Checker&) = delete;

  // One clock with these inputs, ending in its rising edge (where the checker
  // samples them). True if an assertion failed at that edge. src_en: the
  // beat's registers may be written at this edge (rs_stream_check's src_en_i).
  bool clock(bool valid, bool ready, const fmt::frag_t& beat, bool src_en = true) {
    const int before = ctx_->errorCount();
    top_->valid_i = valid;
    top_->ready_i = ready;
    top_->src_en_i = src_en;
    uint32_t w[fmt::frag_t::WORDS] = {};
    beat.pack(w);
    for (int i = 0; i < fmt::frag_t::WORDS; ++i) top_->data_i[i] = w[i];
    top_->clk_i = 0;
    top_->eval();
    top_->clk_i = 1;
    top_->eval();
    ++cycle_;
    return ctx_->errorCount() != before;
  }
  void reset(bool on) { top_->rst_ni = !on; }
  bool got_error() const { return ctx_->gotError(); }
  uint64_t cycle() const { return cycle_; }

 private:
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Vrs_assert> top_;
  uint64_t cycle_ = 0;
};

fmt::frag_t frag(uint64_t id) {
  fmt::frag_t f;
  f.tri_id = id;
  f.x = (id * 7) & 0xFFF;
  f.y = (id * 13) & 0xFFF;
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
    f.attr[k] = (id + 64 * uint64_t(k)) & ((uint64_t(1) << fmt::ATTR_OUT_BITS[k]) - 1);
  f.attr[fmt::ATTR_Z] = (id * 0x9E3779B9u) & 0xFFFFFF;
  return f;
}

// What Verilator printed while `run` ran (its messages go to stdout).
template <typename F>
std::string printed(F run) {
  ::testing::internal::CaptureStdout();
  run();
  std::fflush(stdout);
  return ::testing::internal::GetCapturedStdout();
}

constexpr const char* kScope = "Assertion failed in TOP.rs_assert_top.u_check";
constexpr const char* kValidFell = "valid fell before its beat was taken";
constexpr const char* kDataChanged = "data changed while its beat waited for ready";

// Random legal traffic: gaps between beats, back-pressure of every length,
// back-to-back beats, data that changes freely while valid is low, a beat
// that waits and is then taken, valid dropped right after a beat is taken.
TEST(StreamCheck, LegalTrafficPasses) {
  Checker c;
  std::mt19937 rng(0x5EC7);
  std::uniform_int_distribution<int> pct(0, 99);
  uint64_t next = 1, waited = 0, taken = 0, idle = 0;
  bool offer = false;
  std::string out = printed([&] {
    for (int i = 0; i < 20000; ++i) {
      if (!offer) offer = pct(rng) < 70;
      const bool ready = pct(rng) < 50;
      // While no beat is offered, the data lines carry anything.
      const fmt::frag_t beat = offer ? frag(next) : frag(rng());
      ASSERT_FALSE(c.clock(offer, ready, beat)) << "legal traffic failed at clock " << c.cycle();
      waited += offer && !ready;
      idle += !offer;
      if (offer && ready) {
        ++next;
        ++taken;
        offer = false;
      }
    }
  });
  EXPECT_FALSE(c.got_error());
  EXPECT_EQ(out.find("Assertion failed"), std::string::npos) << out;
  // The traffic had what the checker looks at: beats that waited, beats taken, clocks without a beat.
  EXPECT_GT(waited, 2000u);
  EXPECT_GT(taken, 2000u);
  EXPECT_GT(idle, 2000u);
}

// A beat that waited and is taken in a later clock, then valid low at once: legal.
TEST(StreamCheck, BeatTakenAfterWaitingThenWithdrawnPasses) {
  Checker c;
  std::string out = printed([&] {
    for (int i = 0; i < 5; ++i) EXPECT_FALSE(c.clock(true, false, frag(1)));
    EXPECT_FALSE(c.clock(true, true, frag(1)));
    EXPECT_FALSE(c.clock(false, false, frag(2)));  // taken: valid may fall, data may change
    EXPECT_FALSE(c.clock(true, false, frag(3)));   // the next beat
    EXPECT_FALSE(c.clock(true, true, frag(3)));
    EXPECT_FALSE(c.clock(true, false, frag(4)));   // back to back, and this one waits
    EXPECT_FALSE(c.clock(true, true, frag(4)));
  });
  EXPECT_FALSE(c.got_error()) << out;
}

TEST(StreamCheck, ValidDroppedBeforeReadyFails) {
  Checker c;
  std::string out = printed([&] {
    EXPECT_FALSE(c.clock(true, true, frag(1)));   // a beat taken at once
    EXPECT_FALSE(c.clock(true, false, frag(2)));  // the next one waits
    EXPECT_FALSE(c.clock(true, false, frag(2)));
    EXPECT_TRUE(c.clock(false, false, frag(2))) << "valid fell while the beat waited: not caught";
  });
  EXPECT_TRUE(c.got_error());
  EXPECT_NE(out.find(kScope), std::string::npos) << out;
  EXPECT_NE(out.find(kValidFell), std::string::npos) << out;
  EXPECT_EQ(out.find(kDataChanged), std::string::npos) << out;
}

// Dropped in the first clock after the one it waited in, with ready high then:
// the beat was never taken.
TEST(StreamCheck, ValidDroppedWhenReadyRisesFails) {
  Checker c;
  std::string out = printed([&] {
    EXPECT_FALSE(c.clock(true, false, frag(1)));
    EXPECT_TRUE(c.clock(false, true, frag(1)));
  });
  EXPECT_TRUE(c.got_error());
  EXPECT_NE(out.find(kValidFell), std::string::npos) << out;
}

// One bit of the beat changes while it waits: the lowest (attribute row 0's LSB) and the highest
// (the triangle id's top bit, in the last word of the port).
TEST(StreamCheck, DataChangedWhileWaitingFails) {
  for (const int bit : {0, fmt::frag_t::WIDTH - 1}) {
    SCOPED_TRACE("bit " + std::to_string(bit));
    Checker c;
    fmt::frag_t other = frag(5);
    if (bit == 0) other.attr[0] ^= 1;
    else other.tri_id ^= uint64_t(1) << 31;
    std::string out = printed([&] {
      EXPECT_FALSE(c.clock(true, false, frag(5)));
      EXPECT_FALSE(c.clock(true, false, frag(5)));
      EXPECT_TRUE(c.clock(true, false, other)) << "the beat changed while it waited: not caught";
    });
    EXPECT_TRUE(c.got_error());
    EXPECT_NE(out.find(kScope), std::string::npos) << out;
    EXPECT_NE(out.find(kDataChanged), std::string::npos) << out;
    EXPECT_EQ(out.find(kValidFell), std::string::npos) << out;
  }
}

// A beat made of registers behind a clock gate (src_en_i, the gate's
// enable): in a clock after one with the gate closed its registers had no
// edge, and it is not compared; after a clock with the gate open it is. The
// changes below are driven from outside, as no register behind a closed
// gate could make them.
TEST(StreamCheck, DataComparedOnlyAfterAClockItsRegistersRan) {
  Checker c;
  fmt::frag_t other = frag(6);
  other.attr[0] ^= 1;
  std::string out = printed([&] {
    EXPECT_FALSE(c.clock(true, false, frag(6), false));  // waits; the copy is taken
    EXPECT_FALSE(c.clock(true, false, frag(6), false));
    EXPECT_FALSE(c.clock(true, false, other, true)) << "compared after a clock with the gate closed";
    EXPECT_TRUE(c.clock(true, false, other, false)) << "the beat changed after a clock its registers ran: not caught";
  });
  EXPECT_TRUE(c.got_error());
  EXPECT_NE(out.find(kDataChanged), std::string::npos) << out;
}

// The beat taken is not the beat that waited.
TEST(StreamCheck, DataChangedInTheClockItIsTakenFails) {
  Checker c;
  std::string out = printed([&] {
    EXPECT_FALSE(c.clock(true, false, frag(7)));
    EXPECT_TRUE(c.clock(true, true, frag(8)));
  });
  EXPECT_TRUE(c.got_error());
  EXPECT_NE(out.find(kDataChanged), std::string::npos) << out;
}

// A reset ends the wait: a beat withdrawn during reset is no violation, and
// the first clock after it starts with nothing waiting.
TEST(StreamCheck, ResetForgetsAWaitingBeat) {
  Checker c;
  std::string out = printed([&] {
    EXPECT_FALSE(c.clock(true, false, frag(1)));
    c.reset(true);
    EXPECT_FALSE(c.clock(false, false, frag(2)));
    EXPECT_FALSE(c.clock(false, false, frag(2)));
    c.reset(false);
    EXPECT_FALSE(c.clock(false, false, frag(3)));
    EXPECT_FALSE(c.clock(true, true, frag(4)));
  });
  EXPECT_FALSE(c.got_error()) << out;
}

}  // namespace
}  // namespace rs::bench
