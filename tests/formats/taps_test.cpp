// The generated stream monitor (tap lines of a .def): bound into a stand-in
// rs_core, it reports every beat that moves on each tapped stream through
// its DPI function, in order and bit for bit, and counts the clocks a beat
// moved, waited and nothing was offered, and a unit's busy and stalled
// clocks; the C++ side's tap list matches the .def; the stall injectors keep
// the valid/ready rule on both sides.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "Vtaps_core.h"
#include "Vtaps_core__Dpi.h"
#include "svdpi.h"
#include "taps_test_formats.hpp"

namespace {

using rs::fmt::item_t;

std::vector<item_t> g_first, g_second;

}  // namespace

extern "C" void rs_tap_first(const svBitVecVal* beat) { g_first.push_back(item_t::unpack(beat)); }
extern "C" void rs_tap_second(const svBitVecVal* beat) { g_second.push_back(item_t::unpack(beat)); }
// Every beat whole (the harness's mode with a sink): no head alone.
extern "C" svBit rs_tap_full() { return 1; }
extern "C" void rs_tap_head(int, const svBitVecVal*) { ADD_FAILURE() << "rs_tap_head with every beat asked whole"; }

namespace {

TEST(FormatsTaps, TheListOfTheDef) {
  static_assert(rs::fmt::NUM_TAPS == 2);
  EXPECT_STREQ(rs::fmt::TAPS[0].name, "first");
  EXPECT_STREQ(rs::fmt::TAPS[0].producer, "src");
  EXPECT_STREQ(rs::fmt::TAPS[1].consumer, "sink");
  EXPECT_STREQ(rs::fmt::TAPS[1].comment, "stage -> sink");
  ASSERT_EQ(rs::fmt::NUM_TAP_UNITS, 1);
  EXPECT_STREQ(rs::fmt::TAP_UNITS[0].busy, "stage_busy");
  EXPECT_EQ(rs::fmt::TAP_UNITS[0].in, 0);
  EXPECT_EQ(rs::fmt::TAP_UNITS[0].out, 1);
  int n = 0;
#define COUNT(name, type, from, to) ++n;
  RS_TAPS(COUNT)
#undef COUNT
  EXPECT_EQ(n, 2);
}

// The stand-in core, reset with nothing offered, and its clock.
struct Core {
  Vtaps_core c;
  Core() {
    c.rst_ni = 0;
    c.valid_i = 0;
    c.ready_i = 0;
    c.tap_stall_i = 0;
    tick();
    c.rst_ni = 1;
  }
  void tick() {
    c.clk_i = 0;
    c.eval();
    c.clk_i = 1;
    c.eval();
  }
};

TEST(FormatsTaps, EveryBeatInOrderAndTheCounts) {
  Core core;
  Vtaps_core& c = core.c;
  const auto tick = [&] { core.tick(); };
  std::mt19937 rng(5);
  std::vector<item_t> sent;
  uint64_t moved[2] = {}, waited[2] = {}, empty[2] = {}, busy = 0, stall = 0;
  int64_t next = -(int64_t(1) << 58);
  bool offering = false;
  item_t offer;
  for (int cyc = 0; cyc < 2000; ++cyc) {
    if (!offering && rng() % 3 != 0) {
      offer.tag = sent.size() & 0xFF;
      offer.value = next;
      next += int64_t(1) << 47;  // 2000 beats at most stay inside s:60
      offering = true;
    }
    c.valid_i = offering;
    offer.pack(c.item_i.data());
    c.ready_i = rng() % 2;
    c.eval();
    // What the monitor sees this clock, counted here from the ports.
    const bool fv = c.valid_i, fr = c.ready_o, sv = c.valid_o, sr = c.ready_i;
    moved[0] += fv && fr, waited[0] += fv && !fr, empty[0] += !fv;
    moved[1] += sv && sr, waited[1] += sv && !sr, empty[1] += !sv;
    busy += sv, stall += sv && !sr;
    // idle_o (rs_core_busy): nothing offered on either tap or the link, the stage empty.
    EXPECT_EQ(bool(c.idle_o), !fv && !sv) << "clock " << cyc;
    if (fv && fr) {
      sent.push_back(offer);
      offering = false;
    }
    tick();
  }
  ASSERT_EQ(g_first.size(), sent.size());
  for (size_t i = 0; i < sent.size(); ++i) EXPECT_EQ(g_first[i], sent[i]) << i;
  ASSERT_GE(g_second.size() + 1, sent.size());
  for (size_t i = 0; i < g_second.size(); ++i) {
    EXPECT_EQ(g_second[i].tag, sent[i].tag) << i;
    EXPECT_EQ(g_second[i].value, sent[i].value + 1) << i;
  }
  EXPECT_GT(waited[1], 100u);  // the output really waited
  svSetScope(svGetScopeFromName("TOP.rs_core.u_taps"));
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(rs_tap_count(0, t), moved[t]) << t;
    EXPECT_EQ(rs_tap_count(1, t), waited[t]) << t;
    EXPECT_EQ(rs_tap_count(2, t), empty[t]) << t;
  }
  EXPECT_EQ(rs_tap_count(3, 0), busy);
  EXPECT_EQ(rs_tap_count(4, 0), stall);
}

// The generated stall injectors (rs_core_stalls): with random stalls on both
// streams every beat still arrives, in order and unchanged, the consumer's
// side keeps the valid/ready rule (a beat offered stays offered, the same,
// until taken), and the stalls did hold beats back.
TEST(FormatsTaps, StallInjectorsKeepTheRuleAndTheBeats) {
  g_first.clear();
  g_second.clear();
  Core core;
  Vtaps_core& c = core.c;
  const auto tick = [&] { core.tick(); };
  std::mt19937 rng(11);
  std::vector<item_t> sent, out;
  bool offering = false, was_waiting = false;
  item_t offer, waiting;
  uint64_t held_first = 0, held_second = 0;
  for (int cyc = 0; cyc < 4000; ++cyc) {
    if (!offering && rng() % 2 == 0) {
      offer.tag = sent.size() & 0xFF;
      offer.value = int64_t(sent.size()) * 1000 - 7;
      offering = true;
    }
    c.valid_i = offering;
    offer.pack(c.item_i.data());
    c.ready_i = rng() % 4 != 0;
    c.tap_stall_i = rng() % 4;  // each stream held back a clock in two
    c.eval();
    const item_t o = item_t::unpack(c.item_o.data());
    if (was_waiting) {
      ASSERT_TRUE(c.valid_o) << "clock " << cyc << ": an offered beat was withdrawn";
      ASSERT_EQ(o, waiting) << "clock " << cyc << ": an offered beat changed";
    }
    held_first += (c.tap_stall_i & 1) && offering && !c.ready_o;
    held_second += (c.tap_stall_i & 2) && !c.valid_o;
    was_waiting = c.valid_o && !c.ready_i;
    waiting = o;
    if (c.valid_o && c.ready_i) out.push_back(o);
    if (offering && c.ready_o) {
      sent.push_back(offer);
      offering = false;
    }
    tick();
  }
  ASSERT_GT(sent.size(), 500u);
  ASSERT_EQ(g_first.size(), sent.size());
  ASSERT_GE(out.size() + 1, sent.size());
  ASSERT_EQ(g_second.size(), out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].tag, sent[i].tag) << i;
    EXPECT_EQ(out[i].value, sent[i].value + 1) << i;
    EXPECT_EQ(g_second[i], out[i]) << i;
  }
  EXPECT_GT(held_first, 100u);
  EXPECT_GT(held_second, 100u);
}

}  // namespace
