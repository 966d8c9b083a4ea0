// Unit bench: rs_divider at the widths the sequential rs_setup and rs_viewport gave it, its
// widest cases, which rs_formats.def keeps for this bench (the clipper, its one user now,
// divides at narrower ones): NUM_W, DEN_W, QUO_W, STEPS SETUP_NUM_BITS, AREA_BITS,
// SETUP_EDGE_QUO_BITS, SETUP_EDGE_DIV_STEPS as the edge walkers had them; the same with
// SETUP_ATTR_QUO_BITS, SETUP_ATTR_DIV_STEPS as the attribute planes had them; VP_NUM_BITS,
// VP_DEN_BITS, VP_QUO_BITS, VP_DIV_STEPS as the viewport had them. Against the model
// rs_divider(): ovf always, quotient and remainder when there is no overflow,
// the model against exact arithmetic, the latency. Directed
// operands at the edges of the ranges and of the overflow test, random
// operands over all magnitudes, random input gaps and output stalls.
#include <algorithm>

#include "bench_common.hpp"

namespace rs::bench {
namespace {

using u128 = unsigned __int128;

struct DivIn {
  i128 num;
  uint64_t den;
};

struct DivOut {
  i128 quo = 0;
  uint64_t rem = 0;
  bool ovf = false;
  bool operator==(const DivOut&) const = default;
  std::string describe() const;
};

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

std::string DivOut::describe() const {
  return "{quo=" + to_string(quo) + " rem=" + std::to_string(rem) + " ovf=" + std::to_string(ovf) + "}";
}

struct Widths {
  int num_w, den_w, quo_w, steps;
  const char* name;
  int clocks() const { return (quo_w + steps - 1) / steps; }  // busy clocks per division
};
// The instances of rs_units_top.sv (div_edge_, div_attr_, div_vp_), their widths from rs_formats.
using namespace fmt;
constexpr Widths kSetupEdge{SETUP_NUM_BITS, AREA_BITS, SETUP_EDGE_QUO_BITS, SETUP_EDGE_DIV_STEPS, "div_edge"};
constexpr Widths kSetupAttr{SETUP_NUM_BITS, AREA_BITS, SETUP_ATTR_QUO_BITS, SETUP_ATTR_DIV_STEPS, "div_attr"};
constexpr Widths kViewport{VP_NUM_BITS, VP_DEN_BITS, VP_QUO_BITS, VP_DIV_STEPS, "div_vp"};

// Two's complement of num in NUM_W bits, into a wide port.
template <std::size_t N>
void put_num(VlWide<N>& port, i128 num, int num_w) {
  u128 bits = u128(num);
  if (num_w < 128) bits &= (u128(1) << num_w) - 1;
  for (std::size_t i = 0; i < N; ++i) port[i] = uint32_t(bits >> (32 * i));
}

// A signed quotient of `bits` bits from a port.
i128 sext(u128 v, int bits) {
  const u128 m = u128(1) << (bits - 1);
  v &= (u128(1) << bits) - 1;
  return i128(v ^ m) - i128(m);
}
template <std::size_t N>
u128 wide_bits(const VlWide<N>& port) {
  u128 v = 0;
  for (std::size_t i = 0; i < N && i < 4; ++i) v |= u128(port[i]) << (32 * i);
  return v;
}
u128 wide_bits(uint64_t v) { return v; }
u128 wide_bits(uint32_t v) { return v; }

// The streams of one divider instance (prefix P of rs_units_top).
#define RS_DIV_IO(P, W)                                                                                     \
  [] {                                                                                                      \
    StreamIo<DivIn, DivOut> io;                                                                             \
    io.drive_in = [](Units& u, bool valid, const DivIn* in) {                                               \
      u->P##_valid_i = valid;                                                                               \
      if (in) {                                                                                             \
        put_num(u->P##_num_i, in->num, W.num_w);                                                            \
        u->P##_den_i = in->den;                                                                             \
      }                                                                                                     \
    };                                                                                                      \
    io.in_ready = [](Units& u) { return bool(u->P##_ready_o); };                                            \
    io.drive_out_ready = [](Units& u, bool r) { u->P##_ready_i = r; };                                      \
    io.out_valid = [](Units& u) { return bool(u->P##_valid_o); };                                           \
    io.out_beat = [](Units& u) {                                                                            \
      return DivOut{sext(wide_bits(u->P##_quo_o), W.quo_w + 1), uint64_t(u->P##_rem_o), bool(u->P##_ovf_o)}; \
    };                                                                                                      \
    io.busy = [](Units& u) { return !u->P##_ready_o; };                                                     \
    return io;                                                                                              \
  }()

i128 num_min(const Widths& w) { return -(i128(1) << (w.num_w - 1)); }
i128 num_max(const Widths& w) { return (i128(1) << (w.num_w - 1)) - 1; }
uint64_t den_max(const Widths& w) { return (uint64_t(1) << w.den_w) - 1; }

std::vector<DivIn> vectors(const Widths& w, uint64_t seed, int n_random) {
  std::vector<DivIn> v;
  auto add = [&](i128 num, u128 den) {
    if (num < num_min(w) || num > num_max(w) || den == 0 || den > den_max(w)) return;
    v.push_back({num, uint64_t(den)});
  };
  // Directed: the corners of the operand ranges.
  const i128 nums[] = {0, 1, -1, 2, -2, 255, -256, num_max(w), num_min(w), num_max(w) - 1, num_min(w) + 1};
  const u128 dens[] = {1, 2, 3, 7, 256, den_max(w), den_max(w) - 1, u128(1) << (w.den_w - 1),
                       (u128(1) << (w.den_w - 1)) + 1};
  for (i128 n : nums)
    for (u128 d : dens) add(n, d);
  // Directed: the overflow boundary |num| / den = 2^QUO_W - 1 (no overflow) or 2^QUO_W.
  const u128 qmax = (u128(1) << w.quo_w) - 1;
  for (u128 d : dens) {
    for (int s = -1; s <= 1; s += 2) {
      const i128 top = i128(qmax * d + (d - 1));  // largest magnitude without overflow
      add(s * top, d);
      add(s * (top + 1), d);  // the first overflowing magnitude
      add(s * i128(qmax * d), d);
      add(s * (i128(qmax * d) - 1), d);
      add(s * i128(d), d);  // quotient +-1, remainder 0
      add(s * (i128(d) + 1), d);
      add(s * (i128(d) - 1), d);
    }
  }
  // Random: magnitudes of every length, so both overflow and exact results occur.
  Rng rng(seed);
  auto bits = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto random_u = [&](int nbits) -> u128 {
    if (nbits <= 0) return 0;
    u128 x = (u128(rng()) << 64) | rng();
    if (nbits < 128) x &= (u128(1) << nbits) - 1;
    return x | (u128(1) << (nbits - 1));  // exactly nbits long
  };
  while (int(v.size()) < n_random + 200) {
    const u128 d = random_u(bits(1, w.den_w));
    const int mode = int(rng() % 5);
    if (mode == 4) {
      // Around the overflow boundary: |quotient| = 2^QUO_W + [-1024, 1024].
      const int dbits = std::min(w.den_w, w.num_w - 1 - w.quo_w);
      if (dbits < 1) continue;
      const u128 dd = random_u(bits(1, dbits));
      const u128 q = (u128(1) << w.quo_w) - 1024 + (rng() % 2048);
      const u128 m = q * dd + random_u(64) % dd;
      if (m > u128(num_max(w)) + 1) continue;
      add((rng() & 1) ? -i128(m) : i128(m), dd);
    } else if (mode < 2) {
      // Free operands.
      const u128 m = random_u(bits(0, w.num_w - 1));
      add((rng() & 1) ? -i128(m) : i128(m), d);
    } else {
      // A quotient that fits (mostly): q * d + r.
      const u128 q = random_u(bits(0, w.quo_w));
      const u128 r = (rng() & 3) == 0 ? 0 : random_u(64) % d;
      const u128 m = q * d + r;
      if (q != 0 && m / q != d) continue;  // wrapped
      if (m > u128(num_max(w)) + 1) continue;
      add((rng() & 1) ? -i128(m) : i128(m), d);
    }
  }
  return v;
}

class DividerBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  void run(const Widths& w, const StreamIo<DivIn, DivOut>& io) {
    const std::vector<DivIn> in = vectors(w, 0xD1D1 + uint64_t(w.num_w) + uint64_t(w.quo_w), 3000);
    Units u;
    RunLog<DivOut> log = run_stream(u, io, in, GetParam(), DropOwner::Newest, in.size());
    ASSERT_TRUE(log.ok);
    ASSERT_EQ(log.out.size(), in.size()) << w.name << ": every operand pair gives one result";
    int n_ovf = 0, n_exact = 0;
    for (size_t i = 0; i < in.size(); ++i) {
      const DivResult m = rs::rs_divider(in[i].num, in[i].den, w.quo_w);
      const DivOut& r = log.out[i];
      SCOPED_TRACE(std::string(w.name) + " beat " + std::to_string(i) + ": num " + to_string(in[i].num) + " den " +
                   std::to_string(in[i].den));
      ASSERT_EQ(r.ovf, m.ovf);
      // The model itself against exact arithmetic.
      const u128 mag = in[i].num < 0 ? u128(-in[i].num) : u128(in[i].num);
      ASSERT_EQ(m.ovf, mag / in[i].den >= (u128(1) << w.quo_w));
      if (m.ovf) {
        ++n_ovf;
        continue;
      }
      ++n_exact;
      ASSERT_TRUE(r.quo == i128(m.quo)) << "quotient: rtl " << to_string(r.quo) << ", model " << to_string(i128(m.quo));
      ASSERT_EQ(r.rem, m.rem);
      ASSERT_LT(m.rem, in[i].den);
      ASSERT_TRUE(i128(m.quo) * i128(in[i].den) + i128(m.rem) == in[i].num) << "the model's quotient and remainder";
    }
    EXPECT_GT(n_ovf, 50);
    EXPECT_GT(n_exact, 100);
    if (GetParam().none()) {
      // Latency ceil(QUO_W / STEPS) + 1 clocks from taking the operands to offering the
      // result; a new pair is taken in the clock after the result leaves.
      for (size_t i = 0; i < in.size(); ++i) ASSERT_EQ(log.out_cycle[i] - log.in_cycle[i], uint64_t(w.clocks() + 1));
      for (size_t i = 1; i < in.size(); ++i) ASSERT_EQ(log.in_cycle[i], log.out_cycle[i - 1] + 1);
    }
  }
};

TEST_P(DividerBench, SetupEdgeWidths) { run(kSetupEdge, RS_DIV_IO(div_edge, kSetupEdge)); }
TEST_P(DividerBench, SetupAttrWidths) { run(kSetupAttr, RS_DIV_IO(div_attr, kSetupAttr)); }
TEST_P(DividerBench, ViewportWidths) { run(kViewport, RS_DIV_IO(div_vp, kViewport)); }

INSTANTIATE_TEST_SUITE_P(Stalls, DividerBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
