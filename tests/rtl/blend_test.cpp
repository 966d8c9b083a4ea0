// Unit bench: rs_blend (rs_units_top.sv, prefix blend_, a 32-bit tag as its
// user bits) against the model's rs_blend() bit for bit, beat by beat.
// * Every combination of the four factors (src_rgb, dst_rgb, src_a, dst_a:
//   each of the six), blending on and off, and the codes not yet defined (as
//   BlendZero), on random colours with the channel extremes 0 and 255 often,
//   under every stall plan.
// * Without stalls: one blend a clock at the stated latency (2 clocks).
// * Exhaustive, through the RTL: SRC_ALPHA / ONE_MINUS_SRC_ALPHA over every
//   (source channel, destination channel, source alpha) triple, 2^24 in all.
//   Each beat carries three of them, in R, G and B (the same source alpha).
// * The rounding through the RTL on every sum x in [0, 2 * 255^2] that a blend
//   can form.
#include <algorithm>
#include <chrono>

#include "bench_common.hpp"

namespace rs::bench {
namespace {

using fmt::blend_factor_e;
using fmt::blend_state_t;

struct BlendIn {
  uint32_t src = 0, dst = 0, tag = 0;
};

struct BlendOut {
  uint32_t rgba = 0, tag = 0;
  bool operator==(const BlendOut&) const = default;
  std::string describe() const {
    char b[64];
    std::snprintf(b, sizeof b, "{rgba=%08x tag=%u}", rgba, tag);
    return b;
  }
};

uint32_t pack_state(const blend_state_t& st) {
  static_assert(blend_state_t::WORDS == 1);
  uint32_t w[1] = {};
  st.pack(w);
  return w[0];
}

StreamIo<BlendIn, BlendOut> blend_io() {
  StreamIo<BlendIn, BlendOut> io;
  io.drive_in = [](Units& u, bool valid, const BlendIn* in) {
    u->blend_valid_i = valid;
    if (in) {
      u->blend_src_i = in->src;
      u->blend_dst_i = in->dst;
      u->blend_tag_i = in->tag;
    }
  };
  io.in_ready = [](Units& u) { return bool(u->blend_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->blend_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->blend_valid_o); };
  io.out_beat = [](Units& u) { return BlendOut{uint32_t(u->blend_color_o), uint32_t(u->blend_tag_o)}; };
  io.busy = [](Units& u) { return bool(u->blend_busy_o); };
  return io;
}

constexpr int kLatency = 2;

// A colour: random channels, each 0 or 255 an eighth of the time each.
uint32_t random_colour(Rng& rng) {
  uint32_t c = 0;
  for (int k = 0; k < 4; ++k) {
    const uint32_t r = uint32_t(rng() % 8);
    const uint32_t v = r == 0 ? 0u : r == 1 ? 255u : uint32_t(rng() & 255);
    c |= v << (8 * k);
  }
  return c;
}

std::vector<BlendIn> random_vectors(uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<BlendIn> v(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) v[size_t(i)] = {random_colour(rng), random_colour(rng), uint32_t(rng())};
  return v;
}

std::vector<BlendOut> model_stream(const blend_state_t& st, const std::vector<BlendIn>& in) {
  std::vector<BlendOut> want;
  want.reserve(in.size());
  for (const BlendIn& x : in) want.push_back({rs_blend(st, x.src, x.dst), x.tag});
  return want;
}

// One blend a clock when nothing stalls, each kLatency clocks after its input.
void expect_one_a_clock(const RunLog<BlendOut>& log, size_t n) {
  ASSERT_EQ(log.in_cycle.size(), n);
  ASSERT_EQ(log.out_cycle.size(), n);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << "beat " << i << " was not taken in its clock";
    ASSERT_EQ(log.out_cycle[i] - log.in_cycle[i], uint64_t(kLatency)) << "latency of beat " << i;
  }
}

void run_state(Units& u, const blend_state_t& st, const std::vector<BlendIn>& in, const StallPlan& plan) {
  SCOPED_TRACE("state " + st.describe());
  u->blend_state_i = pack_state(st);
  const RunLog<BlendOut> log = run_stream(u, blend_io(), in, plan, DropOwner::Newest, in.size());
  ASSERT_TRUE(log.ok);
  expect_same_stream(model_stream(st, in), log.out, "rs_blend");
  if (plan.none()) expect_one_a_clock(log, in.size());
}

class BlendBench : public ::testing::TestWithParam<StallPlan> {};

// Every combination of the six factors, blending on, 40 random colour pairs each.
TEST_P(BlendBench, EveryFactorCombination) {
  Units u;
  uint64_t seed = 0xB1E0;
  for (int sr = 0; sr < 6; ++sr)
    for (int dr = 0; dr < 6; ++dr)
      for (int sa = 0; sa < 6; ++sa)
        for (int da = 0; da < 6; ++da) {
          run_state(u, rs::blend_state(true, sr, dr, sa, da), random_vectors(seed++, 40), GetParam());
          if (::testing::Test::HasFailure()) return;
        }
}

// Blending off (the source passes whatever the factors), the common states
// with long streams, and the codes 6, 7 not yet defined (the model's ZERO).
TEST_P(BlendBench, OffCommonAndUndefined) {
  Units u;
  const blend_state_t states[] = {
      rs::blend_state(false, 0, 0, 0, 0),
      rs::blend_state(false, 2, 3, 2, 3),
      rs::blend_state(false, 1, 1, 7, 6),
      rs::blend_state(true, 2, 3, 2, 3),  // the lecture's transparency
      rs::blend_state(true, 1, 1, 1, 1),  // additive: saturates
      rs::blend_state(true, 1, 0, 1, 0),  // replace
      rs::blend_state(true, 0, 1, 0, 1),  // keep the destination
      rs::blend_state(true, 6, 7, 7, 6),
      rs::blend_state(true, 7, 2, 6, 5),
  };
  uint64_t seed = 0xB2E0;
  for (const blend_state_t& st : states) {
    const std::vector<BlendIn> in = random_vectors(seed++, 3000);
    run_state(u, st, in, GetParam());
    if (::testing::Test::HasFailure()) return;
    if (!st.en) {
      for (size_t i = 0; i < in.size(); ++i) ASSERT_EQ(rs_blend(st, in[i].src, in[i].dst), in[i].src);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(blend, BlendBench, ::testing::ValuesIn(stall_plans()), plan_name);

// SRC_ALPHA / ONE_MINUS_SRC_ALPHA (colour and alpha) over every triple (s, d, a):
// per source alpha a, the 2^16 pairs (s, d) three to a beat (R, G, B), the
// destination's alpha and the source's alpha channel from the beat's index.
// Each beat's result is checked against the model and, for R, G, B, against
// the exact rounding of (s a + d (255 - a)) / 255.
TEST(BlendExhaustive, SrcAlphaEveryTriple) {
  const auto t0 = std::chrono::steady_clock::now();
  Units u;
  const blend_state_t st = rs::blend_state(true, 2, 3, 2, 3);
  u->blend_state_i = pack_state(st);
  const StallPlan none = stall_plans().front();
  ASSERT_TRUE(none.none());
  constexpr uint32_t kPairs = 1u << 16;
  constexpr uint32_t kBeats = (kPairs + 2) / 3;
  std::vector<uint8_t> seen(size_t(1) << 24, 0);  // the triples covered, (a << 16) | (s << 8) | d
  std::vector<BlendIn> in(kBeats);
  uint64_t beats = 0, clocks = 0;
  for (uint32_t a = 0; a < 256; ++a) {
    for (uint32_t b = 0; b < kBeats; ++b) {
      uint32_t src = a << 24, dst = (b * 37u & 255u) << 24;
      for (uint32_t c = 0; c < 3; ++c) {
        const uint32_t p = std::min(3 * b + c, kPairs - 1);  // the last beat repeats the last pair
        src |= (p >> 8) << (8 * c);
        dst |= (p & 255) << (8 * c);
      }
      in[b] = {src, dst, (a << 16) | b};
    }
    const RunLog<BlendOut> log = run_stream(u, blend_io(), in, none, DropOwner::Newest, in.size());
    ASSERT_TRUE(log.ok);
    ASSERT_EQ(log.out.size(), in.size());
    for (uint32_t b = 0; b < kBeats; ++b) {
      const BlendIn& x = in[b];
      const BlendOut want{rs_blend(st, x.src, x.dst), x.tag};
      ASSERT_EQ(log.out[b], want) << "a=" << a << " beat " << b << ": model " << want.describe() << ", rtl "
                                  << log.out[b].describe();
      for (uint32_t c = 0; c < 3; ++c) {
        const uint32_t s = (x.src >> (8 * c)) & 255, d = (x.dst >> (8 * c)) & 255;
        const uint32_t num = s * a + d * (255 - a);
        const uint32_t exact = (2 * num + 255) / 510;  // round to nearest, no ties
        ASSERT_EQ((log.out[b].rgba >> (8 * c)) & 255, exact) << "s=" << s << " d=" << d << " a=" << a;
        seen[(size_t(a) << 16) | (s << 8) | d] = 1;
      }
    }
    ASSERT_EQ(log.in_cycle.back() - log.in_cycle.front() + 1, uint64_t(kBeats)) << "not one blend a clock";
    beats += kBeats;
    clocks += log.cycles;
  }
  size_t covered = 0;
  for (uint8_t v : seen) covered += v;
  EXPECT_EQ(covered, size_t(1) << 24);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("rs_blend exhaustive: %zu triples in %llu beats, %llu clocks, %.1f s\n", covered,
              (unsigned long long)beats, (unsigned long long)clocks, secs);
}

// The rounding on every sum x = s f_s + d f_d a blend can form, through the RTL:
// R with SRC_ALPHA / DST_ALPHA, x = s a_s + d a_d, one x a beat; against the
// exact rounding of x / 255, clamped, and the model (G, B, A as they come).
// Of [0, 2 * 255^2], 5786 values are no sum of two products of UNORM8s (the
// first 119579); every other x is here, the sums the clamp cuts to 255 among
// them (tests/precision/blend_test.cpp checks the rounding on every x).
TEST(BlendExhaustive, RoundingEverySum) {
  const blend_state_t st = rs::blend_state(true, 2, 4, 1, 1);
  constexpr uint32_t kOne = fmt::BLEND_ONE, kPMax = kOne * kOne, kXMax = 2 * kPMax;
  // One factorization p = f g (f, g <= 255) of every product p, f = 0 where none.
  std::vector<uint32_t> fac(kPMax + 1, 0);
  std::vector<uint32_t> products;
  for (uint32_t f = 1; f <= kOne; ++f)
    for (uint32_t g = 0; g <= kOne; ++g) fac[f * g] = f;
  for (uint32_t p = 0; p <= kPMax; ++p)
    if (fac[p]) products.push_back(p);
  std::vector<BlendIn> in;
  std::vector<uint32_t> xs;
  uint32_t unreachable = 0, first_unreachable = 0, clamped = 0;
  Rng rng(0xB5E0);
  for (uint32_t x = 0; x <= kXMax; ++x) {
    bool found = false;
    // q = d a_d from the largest product <= x down, while p = x - q is a product's range.
    auto it = std::upper_bound(products.begin(), products.end(), std::min(x, kPMax));
    while (it != products.begin() && !found) {
      const uint32_t q = *--it, p = x - q;
      if (p > kPMax) break;
      if (!fac[p]) continue;
      const uint32_t a = fac[p], s = p / a, ad = fac[q], d = q / ad;
      const uint32_t noise = uint32_t(rng()) & 0x00FFFF00u;  // G, B of both
      in.push_back({(a << 24) | noise | s, (ad << 24) | (noise ^ 0x00A5C300u) | d, x});
      xs.push_back(x);
      found = true;
    }
    if (!found) {
      if (!unreachable) first_unreachable = x;
      ++unreachable;
    } else {
      clamped += (2 * x + kOne) / (2 * kOne) > kOne;
    }
  }
  EXPECT_EQ(unreachable, 5786u);
  EXPECT_EQ(first_unreachable, 119579u);
  EXPECT_GT(clamped, 50000u);
  Units u;
  u->blend_state_i = pack_state(st);
  const RunLog<BlendOut> log = run_stream(u, blend_io(), in, stall_plans().front(), DropOwner::Newest, in.size());
  ASSERT_TRUE(log.ok);
  expect_same_stream(model_stream(st, in), log.out, "rs_blend");
  ASSERT_EQ(log.out.size(), xs.size());
  for (size_t i = 0; i < xs.size(); ++i) {
    const uint32_t exact = std::min<uint32_t>((2 * xs[i] + kOne) / (2 * kOne), kOne);
    ASSERT_EQ(log.out[i].rgba & 255, exact) << "x=" << xs[i];
  }
}

}  // namespace
}  // namespace rs::bench
