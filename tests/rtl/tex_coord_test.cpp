// Unit bench: rs_tex_coord (rs_units_top.sv, prefix tc_, a 16-bit tag as its user
// bits) against the model's rs_tex_coord() bit for bit, beat by beat, under every
// stall plan, in both projections and a range of draw states (texture sides 1 to
// 2^TEX_LOG2_MAX, bias, clamps with lod_min > lod_max among them).
// Inputs: fragments of real perspective planes (random U', V' within what a
// triangle gives, Q from 1.0 down to one LSB), fully random fields, and the stiff
// cases: Q = 1.0, just below, tiny (1, 2, 3 LSB) and 0; U', V' at 0, at Q (u =
// 0) and at their top; gradients 0 (rho = 0: lod_min), tiny, huge and at both
// ends of their range. Without stalls: one result a clock at the stated latency.
#include <algorithm>

#include "bench_common.hpp"

namespace rs::bench {
namespace {

using fmt::tex_coord_t;
using fmt::tex_frag_t;
using fmt::tex_state_t;

struct TcIn {
  tex_frag_t frag;
  uint16_t tag = 0;
};

struct TcOut {
  tex_coord_t tex;
  uint16_t tag = 0;
  bool operator==(const TcOut&) const = default;
  std::string describe() const { return tex.describe() + " tag=" + std::to_string(tag); }
};

template <typename T>
uint64_t pack64(const T& v) {
  static_assert(T::WORDS <= 2, "a port of up to 64 bits");
  uint32_t w[2] = {};
  v.pack(w);
  return uint64_t(w[0]) | (uint64_t(w[1]) << 32);
}

StreamIo<TcIn, TcOut> tc_io() {
  StreamIo<TcIn, TcOut> io;
  io.drive_in = [](Units& u, bool valid, const TcIn* in) {
    u->tc_valid_i = valid;
    if (in) {
      put(u->tc_frag_i, in->frag);
      u->tc_tag_i = in->tag;
    }
  };
  io.in_ready = [](Units& u) { return bool(u->tc_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->tc_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->tc_valid_o); };
  io.out_beat = [](Units& u) { return TcOut{get<tex_coord_t>(u->tc_tex_o), uint16_t(u->tc_tag_o)}; };
  io.busy = [](Units& u) { return bool(u->tc_busy_o); };
  return io;
}

constexpr int64_t kIn = int64_t(1) << fmt::TEX_IN_BITS;                                  // U', V', Q < kIn
constexpr int64_t kOne = int64_t(1) << (fmt::RHW_FRAC_BITS + fmt::TEX_IN_FRAC_BITS);    // Q = 1.0
constexpr int64_t kGradMax = (int64_t(1) << (fmt::ATTR_BITS - 1)) - 1;

int64_t uni(Rng& rng, int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); }

// A gradient: 0, tiny, of a random magnitude, or at the ends of its range.
int64_t random_grad(Rng& rng) {
  switch (rng() % 8) {
    case 0: return 0;
    case 1: return uni(rng, -3, 3);
    case 2: return rng() % 2 ? kGradMax : -kGradMax - 1;
    default: {
      const int bits = int(uni(rng, 1, fmt::ATTR_BITS - 1));
      const int64_t m = uni(rng, 0, (int64_t(1) << bits) - 1);
      return rng() % 2 ? m : -m;
    }
  }
}

// Q: 1.0, just below, tiny, 0, or anywhere on a log scale.
int64_t random_q(Rng& rng) {
  switch (rng() % 10) {
    case 0: return kOne;
    case 1: return kOne - uni(rng, 1, 16);
    case 2: return uni(rng, 0, 3);
    case 3: return uni(rng, 0, kIn - 1);
    default: return std::max<int64_t>(1, kOne >> uni(rng, 0, 26)) + uni(rng, 0, 15);
  }
}

std::vector<TcIn> tc_vectors(uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<TcIn> v;
  auto add = [&](int64_t u, int64_t vv, int64_t q, std::array<int64_t, 6> g) {
    TcIn x;
    x.frag.u = uint64_t(std::clamp<int64_t>(u, 0, kIn - 1));
    x.frag.v = uint64_t(std::clamp<int64_t>(vv, 0, kIn - 1));
    x.frag.q = uint64_t(std::clamp<int64_t>(q, 0, kIn - 1));
    x.frag.u_dx = g[0];
    x.frag.u_dy = g[1];
    x.frag.v_dx = g[2];
    x.frag.v_dy = g[3];
    x.frag.q_dx = g[4];
    x.frag.q_dy = g[5];
    v.push_back(x);
  };
  // Stiff cases.
  const int64_t qs[] = {kOne, kOne - 1, kOne + 1, 1, 2, 3, 0, kIn - 1, kOne >> 12, kOne >> 23};
  for (int64_t q : qs) {
    const int64_t half = q / 2;  // U' = Q / 2: ub = 2^23, u = 0
    for (int64_t u : {int64_t(0), half, q, q * 2 - 1, kIn - 1}) {
      add(u, half, q, {0, 0, 0, 0, 0, 0});                                     // rho = 0
      add(u, half, q, {1, 0, 0, 1, 0, 0});                                     // tiny
      add(u, half, q, {kGradMax, -kGradMax - 1, kGradMax, kGradMax, kGradMax, -kGradMax - 1});
      add(u, q - 1, q, {-kGradMax - 1, -kGradMax - 1, -kGradMax - 1, -kGradMax - 1, kGradMax, kGradMax});
      add(u, u, q, {0, 0, 0, int64_t(1) << 20, 0, 0});                         // one axis only
    }
  }
  // Fragments as a perspective plane gives them: U' = ub Q / 2^23 for ub in range.
  for (int i = 0; i < n; ++i) {
    const int64_t q = random_q(rng);
    auto coord = [&] {
      const int64_t ub = uni(rng, 0, (int64_t(1) << fmt::TEXCOORD_BITS) - 1);
      return int64_t((__int128(ub) * q) >> fmt::RHW_FRAC_BITS) + uni(rng, -8, 8);
    };
    if (rng() % 5 == 0) {
      add(uni(rng, 0, kIn - 1), uni(rng, 0, kIn - 1), q, {random_grad(rng), random_grad(rng), random_grad(rng),
                                                         random_grad(rng), random_grad(rng), random_grad(rng)});
    } else {
      // Gradients of a plane of the same order as its values over a few to 2^12 pixels.
      const int scale = int(uni(rng, -4, 24));
      auto g = [&] {
        const int64_t m = uni(rng, -(int64_t(1) << 28), int64_t(1) << 28);
        return scale >= 0 ? m >> scale : m << -scale;
      };
      add(coord(), coord(), q, {g(), g(), g(), g(), g() / 8, g() / 8});
    }
  }
  for (size_t i = 0; i < v.size(); ++i) v[i].tag = uint16_t(i * 0x9E37u + 7);
  return v;
}

std::vector<tex_state_t> tc_states() {
  std::vector<tex_state_t> s;
  auto st = [&](fmt::tex_proj_e p, int lw, int lh, int64_t bias, int64_t lo, int64_t hi) {
    tex_state_t t;
    t.proj = p;
    t.log2_w = uint64_t(lw);
    t.log2_h = uint64_t(lh);
    t.lod_bias = bias;
    t.lod_min = lo;
    t.lod_max = hi;
    s.push_back(t);
  };
  const int64_t lmin = -(int64_t(1) << (fmt::LOD_BITS - 1)), lmax = (int64_t(1) << (fmt::LOD_BITS - 1)) - 1;
  const int big = int(fmt::TEX_LOG2_MAX);
  st(fmt::tex_proj_e::TexPersp, big, big, 0, lmin, lmax);      // no clamp
  st(fmt::tex_proj_e::TexPersp, 8, 3, 3 * 256 + 17, 0, 11 * 256);
  st(fmt::tex_proj_e::TexPersp, 0, big, -5 * 256, -2 * 256, 4 * 256);
  st(fmt::tex_proj_e::TexPersp, 5, 5, lmax, lmin, lmax);       // the largest bias
  st(fmt::tex_proj_e::TexPersp, 4, 9, lmin, 3 * 256, 256);     // lod_min > lod_max
  st(fmt::tex_proj_e::TexAffine, big, big, 0, lmin, lmax);
  st(fmt::tex_proj_e::TexAffine, 7, 10, 128, 0, 10 * 256);
  return s;
}

// One result a clock when nothing stalls, each `latency` clocks after its fragment.
void expect_one_a_clock(const RunLog<TcOut>& log, size_t n, int latency) {
  ASSERT_EQ(log.in_cycle.size(), n);
  ASSERT_EQ(log.out_cycle.size(), n);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << "fragment " << i << " was not taken in its clock";
    ASSERT_EQ(log.out_cycle[i] - log.in_cycle[i], uint64_t(latency)) << "latency of fragment " << i;
  }
}

class TexCoordBench : public ::testing::TestWithParam<StallPlan> {};

TEST_P(TexCoordBench, EveryStateRandomAndStiff) {
  Units u;
  const std::vector<tex_state_t> states = tc_states();
  uint64_t lod_min_seen = 0, saturated = 0, checked = 0;
  for (size_t s = 0; s < states.size(); ++s) {
    SCOPED_TRACE("state " + states[s].describe());
    u->tc_state_i = pack64(states[s]);
    const std::vector<TcIn> in = tc_vectors(0x7C00 + s, 1500);
    RunLog<TcOut> log = run_stream(u, tc_io(), in, GetParam(), DropOwner::Newest, in.size());
    ASSERT_TRUE(log.ok);
    std::vector<TcOut> want;
    for (const TcIn& x : in) {
      const tex_coord_t t = rs_tex_coord(states[s], x.frag);
      want.push_back({t, x.tag});
      lod_min_seen += t.lod == std::min(states[s].lod_min, states[s].lod_max);
      saturated += t.u == -fmt::TEX_COORD_BIAS || t.u == fmt::TEX_COORD_BIAS - 1;
    }
    checked += in.size();
    expect_same_stream(want, log.out, "rs_tex_coord");
    if (GetParam().none()) expect_one_a_clock(log, in.size(), tex_coord_latency());
    if (::testing::Test::HasFailure()) return;
  }
  // The vectors reached the clamps and the saturation.
  EXPECT_GT(lod_min_seen, 100u);
  EXPECT_GT(saturated, 100u);
  EXPECT_GT(checked, 10000u);
}

INSTANTIATE_TEST_SUITE_P(tex, TexCoordBench, ::testing::ValuesIn(stall_plans()), plan_name);

// The stated latency: the reciprocal's (6 clocks at TEX_RECIP_BITS) and three stages.
TEST(TexCoordUnit, LatencyIsNineClocks) { EXPECT_EQ(tex_coord_latency(), 9); }

}  // namespace
}  // namespace rs::bench
