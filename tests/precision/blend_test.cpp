// The blending ALU (rs_blend, rtl/rs_blend.sv) against exact rational
// arithmetic, on integers: a channel is (s f_s + d f_d) / 255 correctly rounded
// to nearest and clamped to 255, each factor f standing for f / 255.
// * The rounding step on every x in [0, 2 * 255^2]: the identity the unit uses,
//   no ties anywhere, and the shorter identity's failure above one product.
// * Every (s, d, a) triple for each of the 36 pairs of factors.
// * Additive (ONE, ONE) saturates at 255; ZERO / ONE identities; en = 0 passes
//   the source whatever the factors; a source-alpha blend stays between its
//   two colours.
#include "prec_util.hpp"

namespace rs::prec {
namespace {

using fmt::blend_factor_e;
using fmt::blend_state_t;

constexpr uint32_t kOne = fmt::BLEND_ONE;
constexpr uint32_t kXMax = 2 * kOne * kOne;  // the largest s f_s + d f_d

// x / 255 rounded to nearest on exact integers: q = floor(x / 255) and the
// remainder r; x / 255 = q + r / 255 rounds up when r / 255 > 1/2 (r / 255 =
// 1/2 never holds: 2 r = 255 is odd). Then the clamp.
uint32_t ref_round(uint64_t x) {
  uint64_t q = x / kOne;
  const uint64_t r = x % kOne;
  if (2 * r > kOne) ++q;
  return uint32_t(std::min<uint64_t>(q, kOne));
}

uint32_t ref_factor(int f, uint32_t a_s, uint32_t a_d) {
  switch (f) {
    case 1: return kOne;
    case 2: return a_s;
    case 3: return kOne - a_s;
    case 4: return a_d;
    case 5: return kOne - a_d;
    default: return 0;
  }
}

uint32_t ch(uint32_t rgba, int c) { return (rgba >> (8 * c)) & 255; }

TEST(PrecBlend, FormatsFollowColorBits) {
  EXPECT_EQ(fmt::BLEND_ONE, (1 << fmt::COLOR_BITS) - 1);
  EXPECT_EQ(fmt::BLEND_ROUND, 1 << (fmt::COLOR_BITS - 1));
  // x <= 2 * 255^2 and x + 128 fit BLEND_SUM_BITS; the rounded value (<= 510) BLEND_OUT_BITS.
  EXPECT_LT(uint64_t(kXMax) + fmt::BLEND_ROUND, uint64_t(1) << fmt::BLEND_SUM_BITS);
  EXPECT_LT(uint64_t(kOne) * kOne, uint64_t(1) << fmt::BLEND_PROD_BITS);
  EXPECT_LT(2 * kOne, 1u << fmt::BLEND_OUT_BITS);
  EXPECT_EQ(fmt::blend_state_t::WIDTH, 1 + 4 * 3);
}

TEST(PrecBlend, FactorValues) {
  for (uint32_t a_s = 0; a_s < 256; ++a_s)
    for (uint32_t a_d = 0; a_d < 256; a_d += 5)
      for (int f = 0; f < 8; ++f)
        ASSERT_EQ(rs_blend_factor(blend_factor_e(f), a_s, a_d), ref_factor(f, a_s, a_d)) << f;
}

// The unit's rounding, every x; no ties; and the shorter (y + (y >> 8)) >> 8 of
// one product: one low above 255^2, only where q >= 258 (hidden by the clamp;
// the unit keeps q exact all the same).
TEST(PrecBlend, RoundingEveryX) {
  uint32_t short_first_bad = 0, short_bad = 0, short_least_q = ~0u;
  for (uint32_t x = 0; x <= kXMax; ++x) {
    // A tie x / 255 = k + 1/2 would be 2 x = 255 (2 k + 1).
    ASSERT_FALSE((2 * x) % kOne == 0 && ((2 * x) / kOne) % 2 == 1) << "a tie at x=" << x;
    // Against round-half-up of the exact x / 255, written as floor((2 x + 255) / 510).
    const uint32_t exact = std::min<uint32_t>((2 * x + kOne) / (2 * kOne), kOne);
    ASSERT_EQ(ref_round(x), exact) << x;
    ASSERT_EQ(rs_blend_round(x), exact) << "x=" << x;
    const uint32_t y = x + 128;
    const uint32_t q = (2 * x + kOne) / (2 * kOne), q_short = (y + (y >> 8)) >> 8;
    if (q_short != q) {
      if (!short_bad) short_first_bad = x;
      ++short_bad;
      short_least_q = std::min(short_least_q, q);
      ASSERT_EQ(q_short + 1, q) << x;
    }
    ASSERT_EQ(std::min(q_short, kOne), exact) << x;
  }
  EXPECT_EQ(short_first_bad, 65663u);
  EXPECT_EQ(short_bad, 253u);
  EXPECT_GT(short_first_bad, kOne * kOne);  // exact for a single product t c, as rs_texture's modulate
  EXPECT_EQ(short_least_q, 258u);
}

// Every (s, d, a) triple for every pair of factors (f_s, f_d), colour and alpha
// alike: R = s, G = 255 - s, B = d against dst R = d, G = 255 - d, B = s. The
// source's alpha is a; the destination's a (pairs that read one alpha) or, for
// pairs reading both, a function of (a, s, d) that takes every value.
TEST(PrecBlend, EveryTripleEveryFactorPair) {
  uint64_t n = 0;
  for (int fs = 0; fs < 6; ++fs) {
    for (int fd = 0; fd < 6; ++fd) {
      const blend_state_t st = rs::blend_state(true, fs, fd, fs, fd);
      for (uint32_t a = 0; a < 256; ++a) {
        for (uint32_t s = 0; s < 256; ++s) {
          for (uint32_t d = 0; d < 256; ++d) {
            const uint32_t a_d = (a + 3 * s + 7 * d) & 255;
            const uint32_t src = (a << 24) | (d << 16) | ((255 - s) << 8) | s;
            const uint32_t dst = (a_d << 24) | (s << 16) | ((255 - d) << 8) | d;
            const uint32_t out = rs_blend(st, src, dst);
            const uint64_t f_s = ref_factor(fs, a, a_d), f_d = ref_factor(fd, a, a_d);
            for (int c = 0; c < 4; ++c) {
              const uint32_t want = ref_round(uint64_t(ch(src, c)) * f_s + uint64_t(ch(dst, c)) * f_d);
              if (ch(out, c) != want) {
                FAIL() << "f_s=" << fs << " f_d=" << fd << " src=" << std::hex << src << " dst=" << dst << " channel "
                       << std::dec << c << ": " << ch(out, c) << ", exact " << want;
              }
            }
            ++n;
          }
        }
      }
    }
  }
  EXPECT_EQ(n, uint64_t(36) << 24);
}

TEST(PrecBlend, AdditiveSaturates) {
  const blend_state_t add = rs::blend_state(true, 1, 1, 1, 1);
  uint64_t saturated = 0;
  for (uint32_t s = 0; s < 256; ++s)
    for (uint32_t d = 0; d < 256; ++d) {
      const uint32_t src = (s << 24) | (d << 16) | (s << 8) | s, dst = (d << 24) | (s << 16) | (d << 8) | d;
      const uint32_t out = rs_blend(add, src, dst);
      for (int c = 0; c < 4; ++c) ASSERT_EQ(ch(out, c), std::min(ch(src, c) + ch(dst, c), 255u)) << s << " " << d;
      saturated += s + d > 255;
    }
  EXPECT_EQ(rs_blend(add, 0xFFFFFFFFu, 0xFFFFFFFFu), 0xFFFFFFFFu);
  EXPECT_GT(saturated, 30000u);
}

TEST(PrecBlend, ZeroOneIdentitiesAndOff) {
  std::mt19937_64 rng(test_seed(0xB1E4D));
  for (int i = 0; i < 2000000; ++i) {
    const uint32_t src = uint32_t(rng()), dst = uint32_t(rng());
    ASSERT_EQ(rs_blend(rs::blend_state(true, 1, 0, 1, 0), src, dst), src);  // replace
    ASSERT_EQ(rs_blend(rs::blend_state(true, 0, 1, 0, 1), src, dst), dst);  // keep
    ASSERT_EQ(rs_blend(rs::blend_state(true, 0, 0, 0, 0), src, dst), 0u);
    // Colour replaced, alpha kept, and the other way round.
    ASSERT_EQ(rs_blend(rs::blend_state(true, 1, 0, 0, 1), src, dst), (src & 0x00FFFFFFu) | (dst & 0xFF000000u));
    ASSERT_EQ(rs_blend(rs::blend_state(true, 0, 1, 1, 0), src, dst), (dst & 0x00FFFFFFu) | (src & 0xFF000000u));
    // Off: the source, whatever the factors (codes 6, 7 not yet defined included).
    const int f = int(rng() % 4096);
    ASSERT_EQ(rs_blend(rs::blend_state(false, f & 7, (f >> 3) & 7, (f >> 6) & 7, f >> 9), src, dst), src);
    // The codes not yet defined are ZERO.
    ASSERT_EQ(rs_blend(rs::blend_state(true, 6, 1, 7, 1), src, dst), dst);
  }
}

// SRC_ALPHA, ONE_MINUS_SRC_ALPHA: a convex combination, so in [min(s, d), max(s, d)];
// a = 255 gives the source, a = 0 the destination.
TEST(PrecBlend, TransparencyBetweenItsColours) {
  const blend_state_t st = rs::blend_state(true, 2, 3, 2, 3);
  for (uint32_t a = 0; a < 256; ++a)
    for (uint32_t s = 0; s < 256; ++s)
      for (uint32_t d = 0; d < 256; ++d) {
        const uint32_t r = rs_blend_channel(s, a, d, 255 - a);
        ASSERT_GE(r, std::min(s, d));
        ASSERT_LE(r, std::max(s, d));
        if (a == 255) {
          ASSERT_EQ(r, s);
        }
        if (a == 0) {
          ASSERT_EQ(r, d);
        }
      }
  EXPECT_EQ(rs_blend(st, 0xFF0000FFu, 0x00FF0000u), 0xFF0000FFu);
  EXPECT_EQ(rs_blend(st, 0x000000FFu, 0x80FF00FFu), 0x80FF00FFu);  // a_s = 0: the destination, its alpha too
}

}  // namespace
}  // namespace rs::prec
