// Unit bench: rs_shade (rs_units_top.sv, prefix shade_, a 32-bit tag as its user
// bits) against the model's rs_shade() bit for bit, beat by beat.
// * Every mode (Gouraud, Phong, toon and the code not yet defined) with kd from
//   the base and from the state, shine 0, 1, 128, 255 and random, on random
//   vectors, highlights (N.H near 1), toon fragments at the thresholds and the
//   extremes (the shortest vectors, axes, cube corners, N along and against L,
//   L = -V exactly), under every stall plan.
// * Toon fragments exactly at both thresholds and one step either side, the model
//   against the toon rule as well (RTL == model alone cannot see a bug in both).
// * Without stalls: one fragment a clock, each at the stated latency (18 clocks),
//   N beats through in N + 18 clocks.
// * Every field of the state is honoured: changing it alone changes some output
//   (model and RTL both), and the outputs of both states match the model.
#include <cmath>

#include "bench_common.hpp"

namespace rs::bench {
namespace {

using fmt::shade_mode_e;
using fmt::shade_state_t;
using fmt::shade_vec_t;

constexpr int kLatency = int(rs::fmt::SHADE_LATENCY);
constexpr int64_t kD = fmt::SHADE_NORMAL_ONE;
constexpr int kNb = int(fmt::NORMAL_BITS);

struct ShadeIn {
  shade_vec_t n, l, v;
  uint32_t base = 0, tag = 0;
};

struct ShadeOut {
  uint32_t rgba = 0, tag = 0;
  bool operator==(const ShadeOut&) const = default;
  std::string describe() const {
    char b[64];
    std::snprintf(b, sizeof b, "{rgba=%08x tag=%u}", rgba, tag);
    return b;
  }
};

// A packed struct onto a port of any width (a VlWide or an integer of up to 64 bits).
template <typename T, typename P>
void set_port(P& port, const T& v) {
  if constexpr (requires { port[0]; }) {
    put(port, v);
  } else {
    static_assert(T::WORDS <= 2);
    uint32_t w[2] = {};
    v.pack(w);
    port = P(uint64_t(w[0]) | (uint64_t(w[1]) << 32));
  }
}

StreamIo<ShadeIn, ShadeOut> shade_io() {
  StreamIo<ShadeIn, ShadeOut> io;
  io.drive_in = [](Units& u, bool valid, const ShadeIn* in) {
    u->shade_valid_i = valid;
    if (in) {
      set_port(u->shade_n_i, in->n);
      set_port(u->shade_l_i, in->l);
      set_port(u->shade_v_i, in->v);
      u->shade_base_i = in->base;
      u->shade_tag_i = in->tag;
    }
  };
  io.in_ready = [](Units& u) { return bool(u->shade_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->shade_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->shade_valid_o); };
  io.out_beat = [](Units& u) { return ShadeOut{uint32_t(u->shade_color_o), uint32_t(u->shade_tag_o)}; };
  io.busy = [](Units& u) { return bool(u->shade_busy_o); };
  return io;
}

shade_vec_t vec(int64_t x, int64_t y, int64_t z) {
  shade_vec_t v;
  v.x = uint64_t(std::clamp<int64_t>(x, 0, kD));
  v.y = uint64_t(std::clamp<int64_t>(y, 0, kD));
  v.z = uint64_t(std::clamp<int64_t>(z, 0, kD));
  return v;
}
shade_vec_t random_vec(Rng& rng) {
  auto c = [&] { return int64_t(rng() % uint64_t(kD + 1)); };
  return vec(c(), c(), c());
}
// A direction d (not unit length) scaled by s in (0, 1], as codes.
shade_vec_t encode(const std::array<double, 3>& d, double s) {
  const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  auto e = [&](double c) { return std::llround((c / l * s + 1.0) * 0.5 * double(kD)); };
  return vec(e(d[0]), e(d[1]), e(d[2]));
}
std::array<double, 3> gauss3(Rng& rng, double sigma) {
  std::normal_distribution<double> g(0.0, sigma);
  return {g(rng), g(rng), g(rng)};
}
double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
std::array<double, 3> unit3(const std::array<double, 3>& a) {
  const double l = std::sqrt(dot3(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}

// The vectors of a stream: random; highlights (V the mirror of L about N, perturbed);
// N.L at 1/2 or N.V at +-0.2 (the toon thresholds); and the extremes.
std::vector<ShadeIn> vectors(uint64_t seed, int n) {
  Rng rng(seed);
  const int64_t mid = int64_t(1) << (kNb - 1);
  std::vector<ShadeIn> out;
  out.reserve(size_t(n));
  for (int i = 0; i < n; ++i) {
    ShadeIn x;
    x.base = uint32_t(rng());
    x.tag = uint32_t(rng());
    auto scale = [&] { return 0.1 + 0.9 * double(rng() % 1000) / 1000.0; };
    switch (rng() % 8) {
      case 0:
      case 1:
        x.n = random_vec(rng);
        x.l = random_vec(rng);
        x.v = random_vec(rng);
        break;
      case 2:
      case 3: {
        const auto nn = unit3(gauss3(rng, 1.0)), ll = unit3(gauss3(rng, 1.0));
        const double d = dot3(nn, ll);
        const auto p = gauss3(rng, std::ldexp(1.0, -int(rng() % 12)));
        const std::array<double, 3> r = {2 * d * nn[0] - ll[0] + p[0], 2 * d * nn[1] - ll[1] + p[1],
                                         2 * d * nn[2] - ll[2] + p[2]};
        x.n = encode(nn, scale());
        x.l = encode(ll, scale());
        x.v = encode(r, scale());
        break;
      }
      case 4:
      case 5: {
        // N.L = 1/2 or N.V = +-0.2 up to 2^-k.
        const auto nn = unit3(gauss3(rng, 1.0));
        auto t = gauss3(rng, 1.0);
        const double dt = dot3(t, nn);
        for (int k = 0; k < 3; ++k) t[size_t(k)] -= dt * nn[size_t(k)];
        t = unit3(t);
        const double target = rng() % 2 ? 0.5 : rng() % 2 ? 0.2 : -0.2;
        const double c = target + std::ldexp(double(rng() % 2000) / 1000.0 - 1.0, -int(rng() % 18));
        const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
        const std::array<double, 3> w = {c * nn[0] + s * t[0], c * nn[1] + s * t[1], c * nn[2] + s * t[2]};
        x.n = encode(nn, scale());
        x.l = target == 0.5 ? encode(w, scale()) : random_vec(rng);
        x.v = target == 0.5 ? random_vec(rng) : encode(w, scale());
        break;
      }
      default: {
        // The extremes: the shortest vectors (the middle codes), axes, corners, N = +-L, L = -V.
        auto pick = [&]() -> shade_vec_t {
          switch (rng() % 4) {
            case 0: return vec(mid - 1 + int64_t(rng() % 2), mid - 1 + int64_t(rng() % 2), mid - 1 + int64_t(rng() % 2));
            case 1: {
              int64_t c[3] = {mid - 1 + int64_t(rng() % 2), mid - 1 + int64_t(rng() % 2), mid - 1 + int64_t(rng() % 2)};
              c[rng() % 3] = rng() % 2 ? kD : 0;
              return vec(c[0], c[1], c[2]);
            }
            case 2: return vec(rng() % 2 ? kD : 0, rng() % 2 ? kD : 0, rng() % 2 ? kD : 0);
            default: return random_vec(rng);
          }
        };
        x.n = pick();
        x.l = pick();
        x.v = pick();
        const auto flip = [](const shade_vec_t& a) {
          return vec(kD - int64_t(a.x), kD - int64_t(a.y), kD - int64_t(a.z));
        };
        switch (rng() % 4) {
          case 0: x.v = flip(x.l); break;  // L = -V
          case 1: x.l = x.n; break;        // N = L
          case 2: x.l = flip(x.n); break;  // N = -L
          default: break;
        }
      }
    }
    out.push_back(x);
  }
  return out;
}

std::vector<ShadeOut> model_stream(const shade_state_t& st, const std::vector<ShadeIn>& in) {
  std::vector<ShadeOut> want;
  want.reserve(in.size());
  for (const ShadeIn& x : in) want.push_back({rs_shade(st, x.n, x.l, x.v, x.base), x.tag});
  return want;
}

// One fragment a clock when nothing stalls, each kLatency clocks after its input.
void expect_one_a_clock(const RunLog<ShadeOut>& log, size_t n) {
  ASSERT_EQ(log.in_cycle.size(), n);
  ASSERT_EQ(log.out_cycle.size(), n);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << "beat " << i << " was not taken in its clock";
    ASSERT_EQ(log.out_cycle[i] - log.in_cycle[i], uint64_t(kLatency)) << "latency of beat " << i;
  }
  // From the clock the first beat goes in to the clock the last comes out, inclusive: N + latency.
  ASSERT_EQ(log.out_cycle.back() + 1 - log.in_cycle.front(), uint64_t(n + kLatency)) << "N beats take N + latency clocks";
}

RunLog<ShadeOut> run_state(Units& u, const shade_state_t& st, const std::vector<ShadeIn>& in, const StallPlan& plan) {
  SCOPED_TRACE("state " + st.describe());
  put(u->shade_state_i, st);
  const RunLog<ShadeOut> log = run_stream(u, shade_io(), in, plan, DropOwner::Newest, in.size());
  EXPECT_TRUE(log.ok);
  expect_same_stream(model_stream(st, in), log.out, "rs_shade");
  if (plan.none()) expect_one_a_clock(log, in.size());
  return log;
}

std::vector<shade_state_t> states(uint64_t seed) {
  Rng rng(seed);
  auto colour = [&] { return uint32_t(rng()) & 0xFFFFFFu; };
  std::vector<shade_state_t> s;
  for (uint32_t shine : {0u, 1u, 128u, 255u, 1 + uint32_t(rng() % 255)})
    for (bool from_base : {false, true})
      s.push_back(shade_state(shade_mode_e::ShadePhong, from_base, shine, colour() & 0x3F3F3Fu, colour(), colour(),
                              colour()));
  s.push_back(shade_state(shade_mode_e::ShadePhong, true, 40, 0xFFFFFF, 0xFFFFFF, 0xFFFFFF, 0xFFFFFF));  // saturates
  s.push_back(shade_state(shade_mode_e::ShadePhong, false, 255, 0, 0, 0xFFFFFF, 0xFFFFFF));             // specular alone
  s.push_back(shade_state(shade_mode_e::ShadeToon, false, 7, colour(), colour(), colour(), colour()));
  s.push_back(shade_state(shade_mode_e::ShadeToon, true, 7, colour(), colour(), colour(), colour()));
  s.push_back(shade_state(shade_mode_e::ShadeGouraud, false, 90, colour(), colour(), colour(), colour()));
  s.push_back(shade_state(shade_mode_e(3), true, 90, colour(), colour(), colour(), colour()));
  return s;
}

class ShadeBench : public ::testing::TestWithParam<StallPlan> {};

// Every mode and kind of state on a stream of random and extreme vectors.
TEST_P(ShadeBench, EveryModeAndState) {
  Units u;
  uint64_t seed = 0x5AD0;
  for (const shade_state_t& st : states(0x5AE0)) {
    run_state(u, st, vectors(seed++, 600), GetParam());
    if (::testing::Test::HasFailure()) return;
  }
}

// Phong with random states, a new state for every stream (the unit empty between them).
TEST_P(ShadeBench, RandomPhongStates) {
  Units u;
  Rng rng(0x5AF0);
  for (int k = 0; k < 8; ++k) {
    auto colour = [&] { return uint32_t(rng()) & 0xFFFFFFu; };
    const shade_state_t st = shade_state(k % 4 == 3 ? shade_mode_e::ShadeToon : shade_mode_e::ShadePhong, rng() % 2,
                                         uint32_t(rng() % 256), colour() & 0x7F7F7Fu, colour(), colour(), colour());
    run_state(u, st, vectors(0x5B00 + uint64_t(k), 500), GetParam());
    if (::testing::Test::HasFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(shade, ShadeBench, ::testing::ValuesIn(stall_plans()), plan_name);

// Every field of the state changes the output of some fragment when it alone
// changes (model and RTL alike, both states checked against the model).
TEST(ShadeState, EveryFieldIsHonoured) {
  Units u;
  const StallPlan none = stall_plans().front();
  const std::vector<ShadeIn> in = vectors(0x5B10, 400);
  const shade_state_t base =
      shade_state(shade_mode_e::ShadePhong, false, 20, 0x102030, 0x808080, 0xC0C0C0, 0xE0E0E0);
  struct Change {
    const char* field;
    std::function<void(shade_state_t&)> apply;
  };
  const Change changes[] = {
      {"mode Toon", [](shade_state_t& s) { s.mode = shade_mode_e::ShadeToon; }},
      {"mode Gouraud", [](shade_state_t& s) { s.mode = shade_mode_e::ShadeGouraud; }},
      {"kd_from_base", [](shade_state_t& s) { s.kd_from_base = 1; }},
      {"shine", [](shade_state_t& s) { s.shine = 100; }},
      {"ambient.r", [](shade_state_t& s) { s.ambient.r = 0x70; }},
      {"ambient.g", [](shade_state_t& s) { s.ambient.g = 0x70; }},
      {"ambient.b", [](shade_state_t& s) { s.ambient.b = 0x70; }},
      {"kd.r", [](shade_state_t& s) { s.kd.r = 0x10; }},
      {"kd.g", [](shade_state_t& s) { s.kd.g = 0x10; }},
      {"kd.b", [](shade_state_t& s) { s.kd.b = 0x10; }},
      {"ks.r", [](shade_state_t& s) { s.ks.r = 0x10; }},
      {"ks.g", [](shade_state_t& s) { s.ks.g = 0x10; }},
      {"ks.b", [](shade_state_t& s) { s.ks.b = 0x10; }},
      {"le.r", [](shade_state_t& s) { s.le.r = 0x40; }},
      {"le.g", [](shade_state_t& s) { s.le.g = 0x40; }},
      {"le.b", [](shade_state_t& s) { s.le.b = 0x40; }},
  };
  const RunLog<ShadeOut> ref = run_state(u, base, in, none);
  ASSERT_EQ(ref.out.size(), in.size());
  for (const Change& c : changes) {
    SCOPED_TRACE(c.field);
    shade_state_t st = base;
    c.apply(st);
    const RunLog<ShadeOut> log = run_state(u, st, in, none);
    ASSERT_EQ(log.out.size(), in.size());
    size_t differ = 0;
    for (size_t i = 0; i < in.size(); ++i) differ += log.out[i].rgba != ref.out[i].rgba;
    EXPECT_GT(differ, 10u) << c.field << " changed no output";
  }
  // Toon's kd from the base and the state.
  shade_state_t toon = base;
  toon.mode = shade_mode_e::ShadeToon;
  const RunLog<ShadeOut> t0 = run_state(u, toon, in, none);
  toon.kd_from_base = 1;
  const RunLog<ShadeOut> t1 = run_state(u, toon, in, none);
  size_t differ = 0;
  for (size_t i = 0; i < in.size(); ++i) differ += t0.out[i].rgba != t1.out[i].rgba;
  EXPECT_GT(differ, 10u) << "toon's kd_from_base changed no output";
}

// Toon fragments whose Q1.16 N.L is exactly SHADE_TOON_LIT or one step either
// side, and whose |N.V| is exactly SHADE_TOON_EDGE or one step either side
// (found by the model's trace among vectors aimed at the thresholds): the RTL
// against the model, and the model's colour against the rule (lit only above
// the threshold, outline only below its own). The random streams come near the
// thresholds but need not land on them (the lit test taking N.L = 1/2 went
// through every stream).
TEST(ShadeToon, ExactlyAtAndBesideBothThresholds) {
  Units u;
  Rng rng(0x5B30);
  const uint32_t lit = uint32_t(fmt::SHADE_TOON_LIT), edge = uint32_t(fmt::SHADE_TOON_EDGE);
  const shade_state_t st = shade_state(shade_mode_e::ShadeToon, false, 7, 0, 0x4080FF, 0, 0);
  // found[t][k]: fragments with N.L (t = 0) or |N.V| (t = 1) at the threshold + k - 1.
  std::vector<ShadeIn> found[2][3];
  for (int it = 0; it < 400000; ++it) {
    const bool at_lit = it % 2 == 0;
    const auto nn = unit3(gauss3(rng, 1.0));
    auto t = gauss3(rng, 1.0);
    const double dt = dot3(t, nn);
    for (int k = 0; k < 3; ++k) t[size_t(k)] -= dt * nn[size_t(k)];
    t = unit3(t);
    const double c = (at_lit ? 0.5 : rng() % 2 ? 0.2 : -0.2) + std::ldexp(double(rng() % 2000) / 1000.0 - 1.0, -10);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const std::array<double, 3> w = {c * nn[0] + s * t[0], c * nn[1] + s * t[1], c * nn[2] + s * t[2]};
    ShadeIn x;
    x.base = uint32_t(rng());
    x.tag = uint32_t(it);
    x.n = encode(nn, 1.0);
    x.l = at_lit ? encode(w, 1.0) : encode(nn, 1.0);  // |N.V| tests with N.L = 1: lit
    x.v = at_lit ? encode(nn, 1.0) : encode(w, 1.0);  // N.L tests with N.V = 1: no outline
    ShadeTrace tr;
    rs_shade(st, x.n, x.l, x.v, x.base, &tr);
    const uint32_t got = at_lit ? tr.nl : tr.nv, thr = at_lit ? lit : edge;
    if (got + 1 < thr || got > thr + 1) continue;
    if (at_lit ? tr.nv < edge : tr.nl <= lit) continue;  // the other threshold stays out of the way
    std::vector<ShadeIn>& bin = found[at_lit ? 0 : 1][got + 1 - thr];
    if (bin.size() < 8) bin.push_back(x);
  }
  std::vector<ShadeIn> in;
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) {
      ASSERT_FALSE(found[t][k].empty()) << (t == 0 ? "N.L" : "|N.V|") << " at the threshold " << (k - 1)
                                        << ": no vectors found";
      for (const ShadeIn& x : found[t][k]) {
        // The rule: kd at N.L > lit, half of kd (rounded up) at or below it; 0 at |N.V| < edge.
        const uint32_t kd[3] = {0xFF, 0x80, 0x40};
        uint32_t want = x.base & 0xFF000000u;
        for (int ch = 0; ch < 3; ++ch) {
          const bool outline = t == 1 && k == 0, lit_band = !(t == 0 && k < 2);
          want |= (outline ? 0 : lit_band ? kd[ch] : (kd[ch] + 1) >> 1) << (8 * ch);
        }
        EXPECT_EQ(rs_shade(st, x.n, x.l, x.v, x.base), want)
            << "model: " << (t == 0 ? "N.L" : "|N.V|") << " at the threshold " << (k - 1);
        in.push_back(x);
      }
    }
  run_state(u, st, in, stall_plans().front());
}

// A long stream without stalls: N + latency clocks for N beats, the pipeline full.
TEST(ShadeRate, OneFragmentAClock) {
  Units u;
  const std::vector<ShadeIn> in = vectors(0x5B20, 5000);
  const RunLog<ShadeOut> log =
      run_state(u, shade_state(shade_mode_e::ShadePhong, true, 64, 0x101010, 0, 0xFFFFFF, 0xFFFFFF), in,
                stall_plans().front());
  ASSERT_EQ(log.out.size(), in.size());
  std::printf("rs_shade: %zu fragments, first in at clock %llu, last out at clock %llu (latency %d)\n", in.size(),
              (unsigned long long)log.in_cycle.front(), (unsigned long long)log.out_cycle.back(), kLatency);
}

}  // namespace
}  // namespace rs::bench
