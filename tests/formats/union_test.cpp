// The generated C++ of a tagged union (tests/formats/union_test.def): the
// layout is the tag above a body as wide as the widest member, the body
// holds the member the tag names in its low bits and zeros above it, and
// only that member is compared, packed and described.
#include <gtest/gtest.h>

#include <array>

#include "union_test_formats.hpp"

namespace {

using namespace rs::fmt;

TEST(FormatsUnion, WidthIsTagPlusWidestMember) {
  EXPECT_EQ(prim_t::WIDTH, 32 + 3 * 40);
  EXPECT_EQ(cmd_t::BODY_WIDTH, prim_t::WIDTH);
  EXPECT_EQ(cmd_t::WIDTH, cmd_kind_e_WIDTH + prim_t::WIDTH);
  EXPECT_EQ(wrapped_t::WIDTH, 3 + cmd_t::WIDTH + 5);
}

TEST(FormatsUnion, EachMemberRoundTripsAtAnyOffset) {
  prim_t p;
  p.id = 0xDEADBEEF;
  p.x = {-(int64_t(1) << 39), (int64_t(1) << 39) - 1, -5};
  state_t s;
  s.cull = 2;
  s.bias = -1234;
  for (const cmd_t& c : {cmd_t::from_prim(p), cmd_t::from_state(s)}) {
    wrapped_t w;
    w.tag = 5;
    w.cmd = c;
    w.tail = 17;
    std::array<uint32_t, wrapped_t::WORDS> bits;
    bits.fill(0xFFFFFFFFu);  // what pack must overwrite
    w.pack(bits.data());
    const wrapped_t back = wrapped_t::unpack(bits.data());
    EXPECT_EQ(back, w) << back.describe();
    EXPECT_EQ(back.tag, 5u);
    EXPECT_EQ(back.tail, 17u);
  }
}

TEST(FormatsUnion, TheBodyAboveTheMemberIsZeroAndTheTagOnTop) {
  state_t s;
  s.cull = 3;
  s.bias = -1;  // all ones: 18 low bits set
  std::array<uint32_t, cmd_t::WORDS> bits;
  bits.fill(0xFFFFFFFFu);
  cmd_t::from_state(s).pack(bits.data());
  for (int b = 0; b < cmd_t::WIDTH; ++b) {
    const bool set = (bits[b / 32] >> (b % 32)) & 1;
    const bool want = b < state_t::WIDTH || (b >= cmd_t::BODY_WIDTH && ((uint32_t(cmd_kind_e::CmdState) >>
                                                                       (b - cmd_t::BODY_WIDTH)) & 1));
    EXPECT_EQ(set, want) << "bit " << b;
  }
}

TEST(FormatsUnion, OnlyTheTaggedMemberCounts) {
  cmd_t a = cmd_t::from_state({});
  cmd_t b = a;
  b.prim.id = 99;  // not the member the tag names
  EXPECT_EQ(a, b);
  b.state.cull = 1;
  EXPECT_NE(a, b);
  cmd_t f;
  f.kind = cmd_kind_e::CmdFlush;  // a tag without a member: nothing but the tag
  std::array<uint32_t, cmd_t::WORDS> bits{};
  f.pack(bits.data());
  EXPECT_EQ(cmd_t::unpack(bits.data()), f);
  EXPECT_EQ(f.describe(), "{CmdFlush}");
  EXPECT_EQ(cmd_t::from_state(b.state).describe(), "{CmdState state={cull=1 bias=0}}");
  EXPECT_NE(a, f);
}

TEST(FormatsUnion, PackRefusesAMemberThatDoesNotFit) {
  state_t s;
  s.cull = 4;  // two bits
  std::array<uint32_t, cmd_t::WORDS> bits{};
  EXPECT_THROW(cmd_t::from_state(s).pack(bits.data()), std::logic_error);
}

}  // namespace
