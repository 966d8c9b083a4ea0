// Precision of rs_recip and exactness of rs_qdiv (the model, which the unit
// bench holds bit exact with the RTL), against exact integer arithmetic.
//
// * The reciprocal's bound, 0 < 2^shift / d - r < 2 (so -2^-(RECIP_BITS-2) < e < 0),
//   with r's top bit set and shift = RECIP_BITS + floor(log2 d): over every d of
//   16 bits for every RECIP_BITS at its default table and for every table at a few
//   RECIP_BITS, over every d of 20 bits at the front end's three plans, and over
//   millions of random and extreme d at the front end's widths (48 and 41 bits).
// * Each step of the proof in rtl/rs_recip.sv: the table's |eps0| < 1.25 2^-(K+1)
//   (every entry, exactly, at both ends of its interval), and 0 < eps_j < 2^-b_j
//   after every iteration before the last (every d of 16 bits).
// * The plans: every accepted parameter set keeps the model's products within
//   128 bits and its shifts non-negative.
// * rs_qdiv equals floor division (quotient, remainder, overflow) over every
//   operand pair of small widths, and on millions of random and extreme operands
//   at the edge walkers' and the viewport's widths and at the widest accepted.
#include "prec_util.hpp"
#include "rs_qdiv.hpp"
#include "rs_recip.hpp"

namespace rs::prec {
namespace {

using u128 = unsigned __int128;

int floor_log2(uint64_t d) { return 63 - __builtin_clzll(d); }

// The bound for one d; the worst 2^shift / d - r seen, in units of r, kept in *worst.
::testing::AssertionResult recip_ok(uint64_t d, const RecipPlan& p, double* worst) {
  const RecipResult r = rs_recip(d, p);
  const int rb = p.recip_bits;
  auto fail = [&](const char* what) {
    return ::testing::AssertionFailure() << what << ": DEN_W " << p.den_w << " RECIP_BITS " << rb << " TABLE_BITS "
                                         << p.table_bits << " d " << d << " -> r " << r.r << " shift " << r.shift;
  };
  if (((r.r >> (rb - 1)) & 1) == 0 || (rb < 64 && (r.r >> rb) != 0)) return fail("r not normalized");
  if (r.shift != rb + floor_log2(d)) return fail("shift");
  const u128 two = u128(1) << r.shift, rd = u128(r.r) * d;
  if (rd >= two) return fail("r not below 2^shift / d");
  if (two - rd >= 2 * u128(d)) return fail("2^shift / d - r not below 2");
  if (worst) *worst = std::max(*worst, double(two - rd) / double(d));
  return ::testing::AssertionSuccess();
}

TEST(Recip, EveryDivisorOf16BitsEveryRecipBits) {
  for (int rb = 2; rb <= 64; ++rb) {
    const RecipPlan p = recip_plan(16, rb, recip_default_table_bits(rb));
    double worst = 0;
    for (uint64_t d = 1; d < (1u << 16); ++d) ASSERT_TRUE(recip_ok(d, p, &worst));
    EXPECT_LT(worst, 2.0);
  }
}

TEST(Recip, EveryDivisorOf16BitsEveryTable) {
  for (int rb : {8, 18, 27, 33, 49, 64}) {
    for (int k = kRecipMinTableBits; k <= kRecipMaxTableBits; ++k) {
      const RecipPlan p = recip_plan(16, rb, k);
      for (uint64_t d = 1; d < (1u << 16); ++d) ASSERT_TRUE(recip_ok(d, p, nullptr));
    }
  }
}

// The front end's three reciprocals: 1 / area2, and those of rs_qdiv at the edge
// walkers' and the viewport's widths (RECIP_BITS = QUO_W + 2).
struct FrontPlan {
  int den_w, recip_bits;
  const char* name;
};
const FrontPlan kFront[] = {
    {int(fmt::AREA_BITS), int(fmt::AREA_RECIP_BITS), "area"},
    {int(fmt::AREA_BITS), int(fmt::EDGE_BITS) - 1 + 2, "edge"},
    {int(fmt::CLIP_BITS) + 1, int(fmt::DEPTH_BITS) + 1 + 2, "viewport"},
};

TEST(Recip, EveryDivisorOf20BitsFrontEndPlans) {
  for (const FrontPlan& f : kFront) {
    const RecipPlan p = recip_plan(20, f.recip_bits, recip_default_table_bits(f.recip_bits));
    double worst = 0;
    for (uint64_t d = 1; d < (1u << 20); ++d) ASSERT_TRUE(recip_ok(d, p, &worst)) << f.name;
    std::printf("rs_recip %s plan at 20 bits: max 2^shift/d - r = %.4f over every d\n", f.name, worst);
  }
}

// Millions of d at the full width: every bit length equally often, random bits, and
// the extremes (powers of two and their neighbours, all-ones runs, the ends of every
// table interval at every exponent).
TEST(Recip, RandomAndExtremeAtFrontEndWidths) {
  std::mt19937_64 rng(test_seed(0x12EC1F));
  for (const FrontPlan& f : kFront) {
    const RecipPlan p = recip_plan(f.den_w, f.recip_bits, recip_default_table_bits(f.recip_bits));
    const uint64_t top = f.den_w == 64 ? ~uint64_t(0) : (uint64_t(1) << f.den_w) - 1;
    double worst = 0;
    uint64_t n = 0;
    bool ok = true;  // the first failure ends the test
    auto check = [&](u128 d) {
      if (!ok || d < 1 || d > top) return;
      ++n;
      const ::testing::AssertionResult r = recip_ok(uint64_t(d), p, &worst);
      if (!r) ADD_FAILURE() << f.name << ": " << r.message();
      ok = bool(r);
    };
    for (int e = 0; e < f.den_w; ++e) {
      const u128 pw = u128(1) << e;
      for (int s = -3; s <= 3; ++s) check(pw + u128(int64_t(s)));
      check((pw << 1) - 1);  // all ones: M just below 2
      const int k = p.table_bits;
      if (e >= k) {
        for (u128 i = 0; i < (u128(1) << k); ++i) {
          const u128 d = ((u128(1) << k) + i) << (e - k);
          check(d);
          check(d - 1);
          check(d + 1);
        }
      }
    }
    for (int i = 0; i < 3000000; ++i) {
      const int bits = 1 + int(rng() % uint64_t(f.den_w));
      const uint64_t low = bits == 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1;
      const uint64_t d = (rng() & low) | (uint64_t(1) << (bits - 1));
      check(d);
    }
    if (!ok) return;
    EXPECT_LT(worst, 2.0);
    std::printf("rs_recip %s (DEN_W %d, RECIP_BITS %d, TABLE_BITS %d, %d iterations, latency %d): "
                "max 2^shift/d - r = %.4f over %llu d\n",
                f.name, f.den_w, f.recip_bits, p.table_bits, p.iters, p.latency, worst, (unsigned long long)n);
  }
}

// The first lemma, exactly: |1 - M x0| < 1.25 2^-(K+1) at both ends of every interval
// [a, b) (1 - M x0 is linear in M: its extremes are at the ends), and T[i] in [2^(E-1), 2^E).
TEST(Recip, TableError) {
  for (int k = kRecipMinTableBits; k <= kRecipMaxTableBits; ++k) {
    const int e = recip_entry_bits(k);
    double worst = 0;
    for (int i = 0; i < (1 << k); ++i) {
      const uint64_t t = recip_table_entry(k, i);
      ASSERT_GE(t, uint64_t(1) << (e - 1));
      ASSERT_LT(t, uint64_t(1) << e);
      for (int end = 0; end <= 1; ++end) {
        // M = (2^k + i + end) / 2^k, x0 = t / 2^e: 1 - M x0 = (2^(k+e) - (2^k + i + end) t) / 2^(k+e).
        const i128 num = (i128(1) << (k + e)) - i128((uint64_t(1) << k) + uint64_t(i) + uint64_t(end)) * i128(t);
        const i128 mag = num < 0 ? -num : num;
        // |num| / 2^(k+e) < 5 2^-(k+3)  <=>  |num| 2^(k+3) < 5 2^(k+e)
        ASSERT_LT(mag << (k + 3), i128(5) << (k + e)) << "K " << k << " entry " << i;
        worst = std::max(worst, double(mag) / std::ldexp(1.0, k + e) * std::ldexp(1.0, k + 1));
      }
    }
    EXPECT_LT(worst, 1.25) << "K " << k;
  }
}

// Every iteration before the last reaches its target: 0 < eps_j < 2^-b_j, with
// eps_j = 1 - M x_j = (2^(D-1+F) - m X) / 2^(D-1+F), over every d of 16 bits.
TEST(Recip, EveryIterationReachesItsTarget) {
  constexpr int D = 16;
  int checked = 0;
  for (int rb : {8, 18, 27, 33, 40, 49, 56, 64}) {
    for (int k = kRecipMinTableBits; k <= kRecipMaxTableBits; ++k) {
      const RecipPlan p = recip_plan(D, rb, k);
      for (uint64_t d = 1; d < (1u << D); ++d) {
        RecipTrace t;
        rs_recip(d, p, &t);
        for (int j = 1; j < p.iters; ++j) {
          const int f = p.x_bits[j], b = recip_target(rb, k, j);
          const u128 one = u128(1) << (D - 1 + f), mx = u128(t.m) * t.x[j];
          ASSERT_LT(mx, one) << "eps_" << j << " <= 0: RECIP_BITS " << rb << " K " << k << " d " << d;
          ASSERT_LT(one - mx, u128(1) << (D - 1 + f - b))
              << "eps_" << j << " >= 2^-" << b << ": RECIP_BITS " << rb << " K " << k << " d " << d;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000000);
}

// Every accepted parameter set: the model's products fit 128 bits, its shifts are
// non-negative, and the iteration count is within the model's arrays.
TEST(Recip, EveryPlanFitsTheModel) {
  for (int den_w = 1; den_w <= 64; ++den_w) {
    for (int rb = 2; rb <= 64; ++rb) {
      for (int k = kRecipMinTableBits; k <= kRecipMaxTableBits; ++k) {
        ASSERT_EQ(rs_recip_refusal(den_w, rb, k), nullptr);
        const RecipPlan p = recip_plan(den_w, rb, k);
        ASSERT_LE(p.iters, kRecipMaxIters);
        ASSERT_GE(p.carry_m_bits, std::min(den_w, k + 1));
        ASSERT_LE(p.carry_m_bits, den_w);
        ASSERT_LE(p.shift_bits, 7);
        for (int j = 1; j <= p.iters; ++j) {
          const int J = p.m_bits[j], G = p.p_bits[j], F = p.x_bits[j], FIn = p.x_bits[j - 1];
          const int pad_l = std::max(0, -(J - 1 + FIn - G));
          ASSERT_LE(J, p.carry_m_bits);
          ASSERT_LE(J + 1 + FIn + pad_l, 128) << den_w << " " << rb << " " << k << " " << j;
          ASSERT_LE(FIn + G + 1, 128);
          ASSERT_GE(FIn + G - F, 0);
          ASSERT_LE(F, 64);
        }
        ASSERT_EQ(p.x_bits[p.iters], rb);
      }
    }
  }
  EXPECT_NE(rs_recip_refusal(0, 33, 8), nullptr);
  EXPECT_NE(rs_recip_refusal(48, 65, 8), nullptr);
  EXPECT_NE(rs_recip_refusal(48, 33, 13), nullptr);
}

// ---------------------------------------------------------------------------
// rs_qdiv
// ---------------------------------------------------------------------------
struct Exact {
  i128 quo;
  uint64_t rem;
  bool ovf;
};
Exact exact_div(i128 num, uint64_t den, int quo_w) {
  const u128 mag = num < 0 ? u128(-num) : u128(num);
  Exact e{0, 0, mag / den >= (u128(1) << quo_w)};
  i128 q = num / i128(den), r = num % i128(den);
  if (r < 0) {
    q -= 1;
    r += i128(den);
  }
  e.quo = q;
  e.rem = uint64_t(r);
  return e;
}

::testing::AssertionResult qdiv_ok(i128 num, uint64_t den, int num_w, int den_w, int quo_w) {
  const DivResult m = rs_qdiv(num, den, num_w, den_w, quo_w);
  const Exact e = exact_div(num, den, quo_w);
  if (m.ovf != e.ovf)
    return ::testing::AssertionFailure() << "ovf " << m.ovf << ", exact " << e.ovf << ": num " << to_string(num)
                                         << " den " << den << " QUO_W " << quo_w;
  if (!e.ovf && (m.quo != e.quo || m.rem != e.rem))
    return ::testing::AssertionFailure() << "num " << to_string(num) << " den " << den << " (NUM_W " << num_w
                                         << ", DEN_W " << den_w << ", QUO_W " << quo_w << "): quo "
                                         << to_string(m.quo) << " rem " << m.rem << ", exact " << to_string(e.quo)
                                         << " rem " << e.rem;
  return ::testing::AssertionSuccess();
}

TEST(Qdiv, EveryPairOfSmallWidths) {
  constexpr int num_w = 12, den_w = 8;
  for (int quo_w = 1; quo_w <= num_w; ++quo_w)
    for (int num = -(1 << (num_w - 1)); num < (1 << (num_w - 1)); ++num)
      for (uint64_t den = 1; den < (1u << den_w); ++den) ASSERT_TRUE(qdiv_ok(num, den, num_w, den_w, quo_w));
}

struct QdivWidths {
  int num_w, den_w, quo_w;
  const char* name;
};

TEST(Qdiv, RandomAndExtremeOperands) {
  const QdivWidths widths[] = {
      {74, int(fmt::AREA_BITS), int(fmt::EDGE_BITS) - 1, "edge walkers"},
      {2 * int(fmt::CLIP_BITS) - 14, int(fmt::CLIP_BITS) + 1, int(fmt::DEPTH_BITS) + 1, "viewport"},
      {64, 64, 62, "widest"},
      {40, 40, 1, "one quotient bit"},
  };
  std::mt19937_64 rng(test_seed(0x9D1F));
  auto random_bits = [&](int nbits) -> u128 {
    if (nbits <= 0) return 0;
    u128 x = (u128(rng()) << 64) | rng();
    if (nbits < 128) x &= (u128(1) << nbits) - 1;
    return x | (u128(1) << (nbits - 1));
  };
  for (const QdivWidths& w : widths) {
    const i128 nmin = -(i128(1) << (w.num_w - 1)), nmax = (i128(1) << (w.num_w - 1)) - 1;
    const u128 dmax = w.den_w == 64 ? u128(~uint64_t(0)) : (u128(1) << w.den_w) - 1;
    const u128 lim = u128(1) << w.quo_w;
    uint64_t n = 0, n_ovf = 0;
    bool ok = true;  // the first failure ends the test
    auto check = [&](i128 num, u128 den) {
      if (!ok || num < nmin || num > nmax || den < 1 || den > dmax) return;
      ++n;
      n_ovf += exact_div(num, uint64_t(den), w.quo_w).ovf;
      const ::testing::AssertionResult r = qdiv_ok(num, uint64_t(den), w.num_w, w.den_w, w.quo_w);
      if (!r) ADD_FAILURE() << w.name << ": " << r.message();
      ok = bool(r);
    };
    // Extremes: numerators at both ends, divisors at powers of two and their neighbours,
    // magnitudes around the overflow limit.
    std::vector<u128> dens = {1, 2, 3, dmax, dmax - 1};
    for (int k = 1; k < w.den_w; ++k)
      for (int s = -1; s <= 1; ++s) dens.push_back((u128(1) << k) + u128(int64_t(s)));
    for (u128 d : dens) {
      for (i128 num : {nmin, nmin + 1, nmax, nmax - 1, i128(0), i128(1), i128(-1)}) check(num, d);
      for (int s = -1; s <= 1; s += 2) {
        const i128 at = i128(lim * d);
        for (int o = -2; o <= 2; ++o) {
          check(s * (at + o), d);
          check(s * (at - i128(d) + o), d);
        }
      }
    }
    // Random: free operands, quotient-shaped ones, and around the limit.
    for (int i = 0; i < 2000000; ++i) {
      const u128 d = random_bits(1 + int(rng() % uint64_t(w.den_w)));
      const int mode = int(rng() % 3);
      u128 m;
      if (mode == 0) {
        m = random_bits(int(rng() % uint64_t(w.num_w)));
      } else if (mode == 1) {
        const u128 q = random_bits(int(rng() % uint64_t(w.quo_w + 1)));
        m = q * d + (rng() & 1 ? random_bits(64) % d : 0);
        if (q != 0 && m / q != d) continue;
      } else {
        const i128 q = i128(lim) + i128(rng() % 64) - 32;  // a quotient within 32 of the limit
        if (q < 0) continue;
        m = u128(q) * d + random_bits(64) % d;
        if (q != 0 && m / u128(q) != d) continue;  // wrapped
      }
      check(rng() & 1 ? -i128(m) : i128(m), d);
    }
    if (!ok) return;
    std::printf("rs_qdiv %s (NUM_W %d, DEN_W %d, QUO_W %d): %llu pairs exact, %llu of them overflows\n", w.name,
                w.num_w, w.den_w, w.quo_w, (unsigned long long)n, (unsigned long long)n_ovf);
    EXPECT_GT(n_ovf, 1000u);
    EXPECT_GT(n - n_ovf, 100000u);
  }
}

}  // namespace
}  // namespace rs::prec
