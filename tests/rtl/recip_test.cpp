// Unit bench: rs_recip and rs_qdiv, the pipelined reciprocal and the exact
// floor divider on it, as the front end instantiates them (rs_units_top.sv):
//   rcp_area  rs_recip as rs_setup_planes has it: DEN_W AREA_BITS, RECIP_BITS AREA_RECIP_BITS,
//             a tag as user bits
//   qd_edge   rs_qdiv as rs_setup_edges has it: SETUP_EDGE_NUM_BITS / SETUP_EDGE_DEN_BITS /
//             SETUP_EDGE_QUO_BITS (its quotients never overflow)
//   qd_vp     rs_qdiv as rs_viewport has it: VP_NUM_BITS / VP_DEN_BITS / VP_QUO_BITS
//   qd_wide   rs_qdiv wider than any user, at rs_divider's edge bench widths (SETUP_NUM_BITS /
//             AREA_BITS / SETUP_EDGE_QUO_BITS, its parameter defaults): quotients beyond
//             2^QUO_W, at -2^QUO_W, and products near the model's 128 bits
// Every beat against the model (rs_recip(), rs_qdiv()) bit for bit, under
// every stall plan; the model's results against exact arithmetic on the way
// (the reciprocal's bound, the floor quotient and remainder, the overflow
// test). Without stalls: one result a clock, and the stated latency.
// Directed stiff cases: d = 1, 2^k, 2^k +- 1, 2^DEN_W - 1, the ends of the
// table's intervals, numerators at both signed extremes, quotients just below,
// at and beyond the overflow limit for both signs.
#include <algorithm>

#include "bench_common.hpp"
#include "rs_qdiv.hpp"
#include "rs_recip.hpp"

namespace rs::bench {
namespace {

using u128 = unsigned __int128;

std::string to_string(i128 v) {
  if (v == 0) return "0";
  const bool neg = v < 0;
  u128 m = neg ? u128(-(v + 1)) + 1 : u128(v);
  std::string s;
  while (m) {
    s += char('0' + int(m % 10));
    m /= 10;
  }
  if (neg) s += '-';
  std::reverse(s.begin(), s.end());
  return s;
}

// Two's complement of v in `bits` bits, into a port (VlWide above 64 bits).
u128 twos(i128 v, int bits) {
  u128 b = u128(v);
  if (bits < 128) b &= (u128(1) << bits) - 1;
  return b;
}
template <std::size_t N>
void put_wide(VlWide<N>& port, i128 v, int bits) {
  const u128 b = twos(v, bits);
  for (std::size_t i = 0; i < N; ++i) port[i] = uint32_t(b >> (32 * i));
}
void put_wide(uint64_t& port, i128 v, int bits) { port = uint64_t(twos(v, bits)); }
i128 sext(u128 v, int bits) {
  const u128 m = u128(1) << (bits - 1);
  v &= (u128(1) << bits) - 1;
  return i128(v ^ m) - i128(m);
}
u128 low_bits(uint64_t v) { return v; }
u128 low_bits(uint32_t v) { return v; }

// Divisors at the stiff points of a den_w-bit range: 1, 2^k and 2^k +- 1 for every k,
// 2^den_w - 1 and - 2, and the ends of the table's intervals (mantissas 1 + i 2^-K and
// one unit below, for the first, second and last i) at a few exponents.
std::vector<uint64_t> stiff_divisors(int den_w, int table_bits) {
  std::vector<uint64_t> v;
  const u128 top = u128(1) << den_w;
  auto add = [&](u128 d) {
    if (d >= 1 && d < top) v.push_back(uint64_t(d));
  };
  add(1);
  add(2);
  add(3);
  for (int k = 1; k < den_w; ++k) {
    add(u128(1) << k);
    add((u128(1) << k) - 1);
    add((u128(1) << k) + 1);
  }
  add(top - 1);
  add(top - 2);
  for (int e : {table_bits, den_w / 2, den_w - 1}) {
    if (e < table_bits) continue;
    const int lo = e - table_bits;  // bits below the table index
    for (u128 i : {u128(0), u128(1), u128(2), (u128(1) << table_bits) - 1}) {
      const u128 d = ((u128(1) << table_bits) + i) << lo;
      add(d);
      add(d - 1);
      add(d + 1);
    }
  }
  return v;
}

// A random u128 of exactly nbits bits (0 for nbits 0).
u128 random_bits(Rng& rng, int nbits) {
  if (nbits <= 0) return 0;
  u128 x = (u128(rng()) << 64) | rng();
  if (nbits < 128) x &= (u128(1) << nbits) - 1;
  return x | (u128(1) << (nbits - 1));
}
int uniform(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

// ---------------------------------------------------------------------------
// rs_recip
// ---------------------------------------------------------------------------
struct RcpIn {
  uint64_t d;
  uint16_t tag;
};

struct RcpOut {
  uint64_t r = 0;
  int shift = 0;
  uint16_t tag = 0;
  bool operator==(const RcpOut&) const = default;
  std::string describe() const {
    return "{r=" + std::to_string(r) + " shift=" + std::to_string(shift) + " tag=" + std::to_string(tag) + "}";
  }
};

constexpr int kRcpDenW = int(fmt::AREA_BITS);
constexpr int kRcpBits = int(fmt::AREA_RECIP_BITS);
constexpr RecipPlan kRcpPlan = recip_plan(kRcpDenW, kRcpBits, recip_default_table_bits(kRcpBits));
static_assert(kRcpPlan.latency == 6, "two iterations from a table of 512 entries (README)");

StreamIo<RcpIn, RcpOut> rcp_io() {
  StreamIo<RcpIn, RcpOut> io;
  io.drive_in = [](Units& u, bool valid, const RcpIn* in) {
    u->rcp_area_valid_i = valid;
    if (in) {
      u->rcp_area_den_i = in->d;
      u->rcp_area_tag_i = in->tag;
    }
  };
  io.in_ready = [](Units& u) { return bool(u->rcp_area_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->rcp_area_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->rcp_area_valid_o); };
  io.out_beat = [](Units& u) {
    return RcpOut{uint64_t(u->rcp_area_recip_o), int(u->rcp_area_shift_o), uint16_t(u->rcp_area_tag_o)};
  };
  io.busy = [](Units& u) { return bool(u->rcp_area_busy_o); };
  return io;
}

std::vector<RcpIn> recip_vectors(uint64_t seed, int n_random) {
  std::vector<RcpIn> v;
  for (uint64_t d : stiff_divisors(kRcpDenW, kRcpPlan.table_bits)) v.push_back({d, 0});
  v.push_back({0, 0});  // not a divisor; the RTL's bits must still be the model's
  Rng rng(seed);
  for (int i = 0; i < n_random; ++i) v.push_back({uint64_t(random_bits(rng, uniform(rng, 1, kRcpDenW))), 0});
  for (size_t i = 0; i < v.size(); ++i) v[i].tag = uint16_t(i * 0x9E37u + 1);
  return v;
}

// One result a clock when nothing stalls, each `latency` clocks after its operand.
template <typename Out>
void expect_one_a_clock(const RunLog<Out>& log, size_t n, int latency) {
  ASSERT_EQ(log.in_cycle.size(), n);
  ASSERT_EQ(log.out_cycle.size(), n);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << "operand " << i << " was not taken in its clock";
    ASSERT_EQ(log.out_cycle[i] - log.in_cycle[i], uint64_t(latency)) << "latency of beat " << i;
  }
  EXPECT_EQ(log.out_cycle[n - 1] - log.in_cycle[0], n - 1 + uint64_t(latency))
      << "from the first operand taken to the last result: n - 1 + latency clocks";
}

class RecipBench : public ::testing::TestWithParam<StallPlan> {};

TEST_P(RecipBench, AreaWidths) {
  const std::vector<RcpIn> in = recip_vectors(0xAE48, 4000);
  Units u;
  RunLog<RcpOut> log = run_stream(u, rcp_io(), in, GetParam(), DropOwner::Newest, in.size());
  ASSERT_TRUE(log.ok);
  ASSERT_EQ(log.out.size(), in.size());
  std::vector<RcpOut> want;
  double worst = 0;
  for (const RcpIn& x : in) {
    const RecipResult m = rs_recip(x.d, kRcpPlan);
    want.push_back({m.r, m.shift, x.tag});
    if (x.d == 0) continue;
    // The model against exact arithmetic: 0 < 2^shift - r d < 2 d, r's top bit set.
    SCOPED_TRACE("d " + std::to_string(x.d));
    ASSERT_EQ(m.r >> (kRcpBits - 1), 1u);
    ASSERT_EQ(m.shift, kRcpBits + 63 - __builtin_clzll(x.d));
    const u128 two = u128(1) << m.shift, rd = u128(m.r) * x.d;
    ASSERT_LT(rd, two);
    ASSERT_LT(two - rd, 2 * u128(x.d));
    worst = std::max(worst, double(two - rd) / double(x.d));
  }
  expect_same_stream(want, log.out, "rs_recip (rcp_area)");
  EXPECT_LT(worst, 2.0);
  if (GetParam().none()) expect_one_a_clock(log, in.size(), kRcpPlan.latency);
}

INSTANTIATE_TEST_SUITE_P(Stalls, RecipBench, ::testing::ValuesIn(stall_plans()), plan_name);

// ---------------------------------------------------------------------------
// rs_qdiv
// ---------------------------------------------------------------------------
struct DivIn {
  i128 num;
  uint64_t den;
};

struct DivOut {
  i128 quo = 0;
  uint64_t rem = 0;
  bool ovf = false;
  bool operator==(const DivOut&) const = default;
  std::string describe() const {
    return "{quo=" + to_string(quo) + " rem=" + std::to_string(rem) + " ovf=" + std::to_string(ovf) + "}";
  }
};

struct Widths {
  int num_w, den_w, quo_w;
  const char* name;
  int recip_bits() const { return qdiv_default_recip_bits(quo_w); }
  int table_bits() const { return recip_default_table_bits(recip_bits()); }
  int latency() const { return qdiv_latency(recip_bits(), table_bits()); }
  // A quotient can reach 2^QUO_W: the most negative dividend over 1 does when NUM_W - 1 >= QUO_W.
  constexpr bool can_overflow() const { return num_w - 1 >= quo_w; }
  i128 num_min() const { return -(i128(1) << (num_w - 1)); }
  i128 num_max() const { return (i128(1) << (num_w - 1)) - 1; }
  u128 den_max() const { return (u128(1) << den_w) - 1; }
};
// As rs_setup_edges and rs_viewport instantiate it, and the wide instance (rs_units_top.sv).
constexpr Widths kEdge{int(fmt::SETUP_EDGE_NUM_BITS), int(fmt::SETUP_EDGE_DEN_BITS), int(fmt::SETUP_EDGE_QUO_BITS),
                       "qd_edge"};
constexpr Widths kViewport{int(fmt::VP_NUM_BITS), int(fmt::VP_DEN_BITS), int(fmt::VP_QUO_BITS), "qd_vp"};
constexpr Widths kWide{int(fmt::SETUP_NUM_BITS), int(fmt::AREA_BITS), int(fmt::SETUP_EDGE_QUO_BITS), "qd_wide"};
static_assert(kWide.can_overflow() && !kEdge.can_overflow(), "the wide instance is the one that overflows");

#define RS_QDIV_IO(P, W)                                                                                      \
  [] {                                                                                                        \
    StreamIo<DivIn, DivOut> io;                                                                               \
    io.drive_in = [](Units& u, bool valid, const DivIn* in) {                                                 \
      u->P##_valid_i = valid;                                                                                 \
      if (in) {                                                                                               \
        put_wide(u->P##_num_i, in->num, W.num_w);                                                             \
        u->P##_den_i = in->den;                                                                               \
      }                                                                                                       \
    };                                                                                                        \
    io.in_ready = [](Units& u) { return bool(u->P##_ready_o); };                                              \
    io.drive_out_ready = [](Units& u, bool r) { u->P##_ready_i = r; };                                        \
    io.out_valid = [](Units& u) { return bool(u->P##_valid_o); };                                             \
    io.out_beat = [](Units& u) {                                                                              \
      return DivOut{sext(low_bits(u->P##_quo_o), W.quo_w + 1), uint64_t(u->P##_rem_o), bool(u->P##_ovf_o)}; \
    };                                                                                                        \
    io.busy = [](Units& u) { return bool(u->P##_busy_o); };                                                   \
    return io;                                                                                                \
  }()

std::vector<DivIn> qdiv_vectors(const Widths& w, uint64_t seed, int n_random) {
  std::vector<DivIn> v;
  auto add = [&](i128 num, u128 den) {
    if (num < w.num_min() || num > w.num_max() || den == 0 || den > w.den_max()) return;
    v.push_back({num, uint64_t(den)});
  };
  const std::vector<uint64_t> dens = stiff_divisors(w.den_w, w.table_bits());
  // Numerators at the corners of the range, over every stiff divisor.
  const i128 nums[] = {0, 1, -1, 2, -2, 255, -256, w.num_max(), w.num_min(), w.num_max() - 1, w.num_min() + 1};
  for (i128 n : nums)
    for (u128 d : dens) add(n, d);
  // The overflow limit, |num| / den = 2^QUO_W: just below, at and beyond it, both signs;
  // exact quotients (remainder 0) and one off them.
  const u128 lim = u128(1) << w.quo_w;
  for (u128 d : dens) {
    for (int s = -1; s <= 1; s += 2) {
      const i128 at = i128(lim * d);  // the least overflowing magnitude
      add(s * (at - 1), d);           // the largest that fits (floor -2^QUO_W when negative)
      add(s * at, d);
      add(s * (at + 1), d);
      add(s * (at - i128(d)), d);     // quotient 2^QUO_W - 1 exactly
      add(s * (at - i128(d) - 1), d);
      add(s * (at - i128(d) + 1), d);
      add(s * i128(d), d);            // quotient +-1, remainder 0
      add(s * (i128(d) + 1), d);
      add(s * (i128(d) - 1), d);
    }
  }
  // Random: magnitudes of every length, quotient-shaped operands, and around the limit.
  Rng rng(seed);
  while (int(v.size()) < n_random + 400) {
    const u128 d = random_bits(rng, uniform(rng, 1, w.den_w));
    const int mode = int(rng() % 5);
    if (mode == 4) {
      const int dbits = std::min(w.den_w, w.num_w - 1 - w.quo_w);
      if (dbits < 1) continue;
      const u128 dd = random_bits(rng, uniform(rng, 1, dbits));
      const u128 q = lim - 1024 + (rng() % 2048);
      const u128 m = q * dd + random_bits(rng, 64) % dd;
      if (m > u128(w.num_max()) + 1) continue;
      add((rng() & 1) ? -i128(m) : i128(m), dd);
    } else if (mode < 2) {
      const u128 m = random_bits(rng, uniform(rng, 0, w.num_w - 1));
      add((rng() & 1) ? -i128(m) : i128(m), d);
    } else {
      const u128 q = random_bits(rng, uniform(rng, 0, w.quo_w));
      const u128 r = (rng() & 3) == 0 ? 0 : random_bits(rng, 64) % d;
      const u128 m = q * d + r;
      if (q != 0 && m / q != d) continue;
      if (m > u128(w.num_max()) + 1) continue;
      add((rng() & 1) ? -i128(m) : i128(m), d);
    }
  }
  return v;
}

// floor(num / den) and its remainder, in exact arithmetic.
DivOut exact_floor(i128 num, uint64_t den) {
  i128 q = num / i128(den), r = num % i128(den);
  if (r < 0) {
    q -= 1;
    r += i128(den);
  }
  return {q, uint64_t(r), false};
}

class QdivBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  void run(const Widths& w, const StreamIo<DivIn, DivOut>& io) {
    const std::vector<DivIn> in = qdiv_vectors(w, 0x9D17 + uint64_t(w.num_w), 4000);
    Units u;
    RunLog<DivOut> log = run_stream(u, io, in, GetParam(), DropOwner::Newest, in.size());
    ASSERT_TRUE(log.ok);
    ASSERT_EQ(log.out.size(), in.size()) << w.name << ": every operand pair gives one result";
    std::vector<DivOut> want;
    int n_ovf = 0, n_exact = 0, n_most_negative = 0;
    const u128 lim = u128(1) << w.quo_w;
    // The most negative quotient that fits: -2^QUO_W, or the most negative dividend over 1.
    const i128 most_negative = w.can_overflow() ? -i128(lim) : w.num_min();
    for (const DivIn& x : in) {
      const DivResult m = rs_qdiv(x.num, x.den, w.num_w, w.den_w, w.quo_w);
      want.push_back({m.quo, m.rem, m.ovf});
      // The model against exact arithmetic, and against rs_divider's model.
      SCOPED_TRACE(std::string(w.name) + ": num " + to_string(x.num) + " den " + std::to_string(x.den));
      const u128 mag = x.num < 0 ? u128(-x.num) : u128(x.num);
      ASSERT_EQ(m.ovf, mag / x.den >= lim);
      if (m.ovf) {
        ++n_ovf;
        continue;
      }
      ++n_exact;
      const DivOut e = exact_floor(x.num, x.den);
      ASSERT_TRUE(m.quo == e.quo) << "quotient: model " << to_string(m.quo) << ", exact " << to_string(e.quo);
      ASSERT_EQ(m.rem, e.rem);
      const DivResult s = rs_divider(x.num, x.den, w.quo_w);
      ASSERT_TRUE(s.quo == m.quo && s.rem == m.rem && !s.ovf) << "rs_divider's model differs";
      n_most_negative += m.quo == most_negative;
    }
    expect_same_stream(want, log.out, std::string("rs_qdiv (") + w.name + ")");
    if (w.can_overflow()) {
      EXPECT_GT(n_ovf, 100);
      EXPECT_GT(n_most_negative, 10) << "quotients at -2^QUO_W, the most negative that fits";
    } else {
      EXPECT_EQ(n_ovf, 0) << "a quotient of at most NUM_W - 1 magnitude bits never overflows";
      EXPECT_GT(n_most_negative, 0) << "the most negative dividend over 1";
    }
    EXPECT_GT(n_exact, 1000);
    if (GetParam().none()) expect_one_a_clock(log, in.size(), w.latency());
  }
};

TEST_P(QdivBench, EdgeWalkerWidths) { run(kEdge, RS_QDIV_IO(qd_edge, kEdge)); }
TEST_P(QdivBench, ViewportWidths) { run(kViewport, RS_QDIV_IO(qd_vp, kViewport)); }
TEST_P(QdivBench, WideWidths) { run(kWide, RS_QDIV_IO(qd_wide, kWide)); }

INSTANTIATE_TEST_SUITE_P(Stalls, QdivBench, ::testing::ValuesIn(stall_plans()), plan_name);

// The latencies docs/front-end.md and the RTL headers state.
TEST(RecipPlan, Latencies) {
  EXPECT_EQ(kRcpPlan.latency, 6);
  EXPECT_EQ(kEdge.latency(), 11);
  EXPECT_EQ(kViewport.latency(), 9);
  EXPECT_EQ(kWide.latency(), 11);
}

}  // namespace
}  // namespace rs::bench
