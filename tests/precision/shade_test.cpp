// The fragment shading unit (rs_shade, rtl/rs_shade.sv) against the formula in
// double precision on the same inputs: the vectors decoded from their UNORMs
// (n = 2 u / D - 1), the state's colours as value / 255.
// * The tables against their formulas, entry by entry; the widths' relations.
// * The pieces alone: 1 / sqrt on every |a|^2 of NORMAL_BITS, the normalized
//   components, the dot products, log2, exp2 and x^s, each against its bound.
// * Phong on random fragments (shine 1 .. 255, random colours, half of them near
//   a highlight) and on extreme ones (grazing light, N.H -> 1 at high shine, N
//   along or against L, the shortest vectors, axes, the largest components, L
//   nearly opposite V): at most 1 LSB on 99.9 % of the channels and 2 LSB on every
//   one (the spec), and the tighter bound the header derives (0.75 LSB).
// * Toon away from its thresholds exactly as the double decides, within 1 LSB;
//   near them (within 2^-16) either way. Gouraud passes the base.
// * The degenerate inputs: L = -V exactly (no H: the specular term is 0).
#include "prec_util.hpp"
#include "reference/shade_ideal.hpp"

namespace rs::prec {
namespace {

using fmt::shade_mode_e;
using fmt::shade_state_t;
using fmt::shade_vec_t;
using Rng = std::mt19937_64;
using namespace shade_ref;

constexpr int kNb = int(fmt::NORMAL_BITS);
constexpr double kVecOne = double(int64_t(1) << fmt::SHADE_VEC_FRAC_BITS);
constexpr double kDotOne = double(int64_t(1) << fmt::SHADE_DOT_FRAC_BITS);
constexpr double kQ16 = double(1 << fmt::SHADE_NL_FRAC_BITS);

// The bounds the header states (rtl/rs_shade.sv).
constexpr double kRsqrtBound = 0x1p-25;                      // |y1 sqrt(sq) 2^-(28 + k) - 1|
constexpr double kCompBound = 0x1p-25 + 0x1p-25;             // a normalized component, absolute
constexpr double kDotBound = 0x1p-22;                        // N.L, N.V, absolute
const double kLog2Bound = std::exp2(-18.4);                  // log2 of an integer, absolute
constexpr double kPhongBound = 0.75;                         // |out - 255 c| in LSBs, |L + V| >= 2^-8

shade_vec_t vec(int64_t x, int64_t y, int64_t z) {
  shade_vec_t v;
  v.x = uint64_t(x);
  v.y = uint64_t(y);
  v.z = uint64_t(z);
  return v;
}
// The code nearest to a component value n in [-1, 1].
int64_t encode(double n) { return std::clamp<int64_t>(std::llround((n + 1.0) * 0.5 * double(kD)), 0, kD); }
shade_vec_t encode(D3 a) { return vec(encode(a.x), encode(a.y), encode(a.z)); }
// L and V exactly opposite: -a is the code D - u.
bool opposite(const shade_vec_t& l, const shade_vec_t& v) {
  const int64_t a[3] = {2 * int64_t(l.x) - kD, 2 * int64_t(l.y) - kD, 2 * int64_t(l.z) - kD};
  const int64_t b[3] = {2 * int64_t(v.x) - kD, 2 * int64_t(v.y) - kD, 2 * int64_t(v.z) - kD};
  const bool parallel = a[1] * b[2] == a[2] * b[1] && a[2] * b[0] == a[0] * b[2] && a[0] * b[1] == a[1] * b[0];
  return parallel && a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 0;
}

// Errors of many channels: the fraction within 1 LSB, the largest.
struct ErrStats {
  uint64_t n = 0, over1 = 0, over2 = 0, over_bound = 0;
  double max = 0;
  void add(double e) {
    ++n;
    over1 += e > 1.0;
    over2 += e > 2.0;
    over_bound += e > kPhongBound;
    max = std::max(max, e);
  }
  double within1() const { return n ? 1.0 - double(over1) / double(n) : 0.0; }
  void expect_spec(const char* what) const {
    std::printf("rs_shade %s: %llu channels, max error %.4f LSB, %.5f %% within 1 LSB, %llu over 2 LSB\n", what,
                (unsigned long long)n, max, 100.0 * within1(), (unsigned long long)over2);
    EXPECT_GT(n, 0u);
    EXPECT_GE(within1(), 0.999) << what;
    EXPECT_EQ(over2, 0u) << what;
    EXPECT_EQ(over_bound, 0u) << what << ": above the stated " << kPhongBound << " LSB";
  }
};

shade_state_t random_state(Rng& rng, shade_mode_e mode) {
  auto colour = [&] {
    uint32_t c = 0;
    for (int k = 0; k < 3; ++k) {
      const uint32_t r = uint32_t(rng() % 8);
      c |= (r == 0 ? 0u : r == 1 ? 255u : uint32_t(rng() & 255)) << (8 * k);
    }
    return c;
  };
  // The ambient term small (as a scene has it) half of the time, so that the sums do not all saturate.
  const uint32_t amb = rng() % 2 ? colour() & 0x3F3F3Fu : colour();
  const uint32_t shine = 1 + uint32_t(rng() % 255);
  return shade_state(mode, rng() % 2, shine, amb, colour(), colour(), colour());
}

shade_vec_t random_vec(Rng& rng) {
  return vec(int64_t(rng() % uint64_t(kD + 1)), int64_t(rng() % uint64_t(kD + 1)), int64_t(rng() % uint64_t(kD + 1)));
}

D3 gauss3(Rng& rng, double sigma) {
  std::normal_distribution<double> g(0.0, sigma);
  return {g(rng), g(rng), g(rng)};
}

// N, L, V near a highlight: V the mirror image of L about N, perturbed by up to
// 2^-k (k random), L and V of random lengths (0.1 .. 1).
void highlight(Rng& rng, shade_vec_t& n, shade_vec_t& l, shade_vec_t& v) {
  const D3 N = unit(gauss3(rng, 1.0)), L = unit(gauss3(rng, 1.0));
  const D3 R = (2.0 * dot(N, L)) * N + (-1.0) * L;
  const D3 Vp = unit(R + gauss3(rng, std::ldexp(1.0, -int(rng() % 14))));
  auto scale = [&] { return 0.1 + 0.9 * double(rng() % 1000) / 1000.0; };
  n = encode(scale() * N);
  l = encode(scale() * L);
  v = encode(scale() * Vp);
}

// One Phong fragment into the statistics (channels where |L + V| >= kHMin).
void check_phong(const shade_state_t& st, const shade_vec_t& n, const shade_vec_t& l, const shade_vec_t& v,
                 uint32_t base, ErrStats& s, uint64_t* spec_seen = nullptr) {
  const uint32_t out = rs_shade(st, n, l, v, base);
  ASSERT_EQ(out >> 24, base >> 24) << "alpha";
  const Ref r = ref_shade(st, n, l, v, base);
  if (r.hl < kHMin) return;
  const auto ks = rgb(st.ks), le = rgb(st.le);
  for (int c = 0; c < 3; ++c) {
    const double e = std::fabs(double(chan(out, c)) - r.c[size_t(c)]);
    s.add(e);
    if (spec_seen && r.spec * ks[size_t(c)] * le[size_t(c)] / 255.0 > 32.0 && r.c[size_t(c)] < 254.0) ++*spec_seen;
    if (e > kPhongBound) {
      ADD_FAILURE() << "channel " << c << ": " << chan(out, c) << ", exact " << r.c[size_t(c)] << " (N.H " << r.nh
                    << ", |L + V| " << r.hl << ", shine " << st.shine << ") n " << n.describe() << " l "
                    << l.describe() << " v " << v.describe();
      return;
    }
  }
}

// ---------------------------------------------------------------------------

TEST(PrecShade, FormatsFollowNormalBits) {
  EXPECT_GE(kNb, 10);
  EXPECT_LE(kNb, 16);
  EXPECT_EQ(kD, (int64_t(1) << kNb) - 1);
  // |a| <= D in COMP_BITS signed; 3 D^2 in SQ_BITS; k <= NORMAL_BITS in K_BITS.
  EXPECT_LE(kD, (int64_t(1) << (fmt::SHADE_COMP_BITS - 1)) - 1);
  EXPECT_LT(3 * kD * kD, int64_t(1) << fmt::SHADE_SQ_BITS);
  EXPECT_LT(kNb, 1 << fmt::SHADE_K_BITS);
  EXPECT_GE(fmt::SHADE_SQ_FRAC_BITS, fmt::SHADE_RSQ_SEG_BITS + fmt::SHADE_RSQ_INTERP_BITS);
  EXPECT_EQ(fmt::SHADE_RSQ_ENTRIES, (3 << fmt::SHADE_RSQ_SEG_BITS) + 1);
  EXPECT_EQ(fmt::SHADE_LOG2_ENTRIES, (1 << fmt::SHADE_LOG_SEG_BITS) + 1);
  EXPECT_EQ(fmt::SHADE_EXP2_ENTRIES, (1 << fmt::SHADE_EXP_SEG_BITS) + 1);
  // Products and sums of the dot stage: |c| <= 2^VF.
  const int vf = int(fmt::SHADE_VEC_FRAC_BITS);
  EXPECT_GE(fmt::SHADE_VEC_BITS, vf + 2);
  EXPECT_GE(fmt::SHADE_DOT_BITS, 2 * vf + 3);  // 3 2^2VF, signed
  EXPECT_GE(fmt::SHADE_HH_BITS, 2 * vf + 4);   // 3 (2^(VF+1))^2
  EXPECT_GE(fmt::SHADE_NH_BITS, 2 * vf + 4);   // 6 2^2VF, signed
  EXPECT_GE(fmt::SHADE_LOG_IN_BITS, fmt::SHADE_HH_BITS);
  EXPECT_LT(fmt::SHADE_LOG_IN_BITS, 1 << fmt::SHADE_LOG_E_BITS);
  // The colour sums.
  const uint64_t one16 = uint64_t(1) << fmt::SHADE_NL_FRAC_BITS;
  EXPECT_LT(2 * 255 * one16, uint64_t(1) << fmt::SHADE_W_BITS);
  EXPECT_LT((2 * 255 * one16) * 255 + 255 * 255 * one16, uint64_t(1) << fmt::SHADE_X_BITS);
  EXPECT_LT(765u, 1u << fmt::SHADE_OUT_BITS);
  EXPECT_EQ(fmt::SHADE_TOON_LIT, one16 / 2);
  EXPECT_NEAR(double(fmt::SHADE_TOON_EDGE) / kQ16, 0.2, 0x1p-17);
  EXPECT_EQ(fmt::shade_state_t::WIDTH, 2 + 1 + 8 + 4 * 24);
}

TEST(PrecShade, TablesMatchTheirFormulas) {
  for (size_t j = 0; j < size_t(fmt::SHADE_RSQ_ENTRIES); ++j) {
    const double m = 1.0 + std::ldexp(double(j), -int(fmt::SHADE_RSQ_SEG_BITS));
    ASSERT_EQ(fmt::SHADE_RSQ_VAL[j], std::llround(std::ldexp(1.0 / std::sqrt(m), int(fmt::SHADE_RSQ_FRAC_BITS)))) << j;
  }
  for (size_t i = 0; i < size_t(fmt::SHADE_LOG2_ENTRIES); ++i) {
    const double m = 1.0 + std::ldexp(double(i), -int(fmt::SHADE_LOG_SEG_BITS));
    ASSERT_EQ(fmt::SHADE_LOG2_VAL[i], std::llround(std::ldexp(std::log2(m), int(fmt::SHADE_LOG_FRAC_BITS)))) << i;
  }
  for (size_t j = 0; j < size_t(fmt::SHADE_EXP2_ENTRIES); ++j) {
    const double f = std::ldexp(double(j), -int(fmt::SHADE_EXP_SEG_BITS));
    ASSERT_EQ(fmt::SHADE_EXP2_VAL[j], std::llround(std::ldexp(std::exp2(-f), int(fmt::SHADE_EXP_FRAC_BITS)))) << j;
  }
}

// Every |a|^2 from 3 (the shortest vector) to 3 D^2 (the longest), reachable or not.
TEST(PrecShade, RsqrtEverySquare) {
  double worst = 0, worst0 = 0, above = 0;
  uint64_t n = 0;
  for (uint64_t sq = 3; sq <= uint64_t(3 * kD * kD); ++sq) {
    const ShadeRsqrt r = rs_shade_rsqrt(sq);
    const double s = std::sqrt(double(sq));
    const double scale = std::ldexp(1.0, -(int(fmt::SHADE_RSQ_FRAC_BITS) + r.k));
    const double e1 = double(r.y1) * scale * s - 1.0, e0 = double(r.y0) * scale * s - 1.0;
    worst = std::max(worst, std::fabs(e1));
    worst0 = std::max(worst0, std::fabs(e0));
    above = std::max(above, e1);
    ASSERT_LT(std::fabs(e1), kRsqrtBound) << "sq=" << sq;
    ASSERT_LE(r.y1, uint64_t(1) << fmt::SHADE_RSQ_FRAC_BITS) << "sq=" << sq;
    ++n;
  }
  std::printf("rs_shade rsqrt: %llu squares, table chord 2^%.2f, after Newton 2^%.2f (above by at most %.3g)\n",
              (unsigned long long)n, std::log2(worst0), std::log2(worst), above);
  EXPECT_LT(worst0, std::exp2(-13.4));
  EXPECT_GT(worst0, std::exp2(-14.5));  // the chord's error is there: the Newton step is what brings it down
}

// The normalized components on random vectors and every shortest one, against
// a / |a| exactly; c and -c for a and -a; |c| <= 1.
TEST(PrecShade, NormalizedComponents) {
  Rng rng(test_seed(0x5AD1));
  double worst = 0;
  auto check = [&](const shade_vec_t& v) {
    const ShadeVec c = rs_shade_normalize(v);
    const D3 u = unit(decode(v));
    const double want[3] = {u.x, u.y, u.z};
    const ShadeVec m = rs_shade_normalize(vec(kD - int64_t(v.x), kD - int64_t(v.y), kD - int64_t(v.z)));
    for (size_t i = 0; i < 3; ++i) {
      const double e = std::fabs(double(c[i]) / kVecOne - want[i]);
      worst = std::max(worst, e);
      ASSERT_LT(e, kCompBound) << v.describe();
      ASSERT_LE(std::llabs(c[i]), int64_t(1) << fmt::SHADE_VEC_FRAC_BITS) << v.describe();
      ASSERT_EQ(m[i], -c[i]) << v.describe();
    }
  };
  for (int i = 0; i < 300000; ++i) check(random_vec(rng));
  const int64_t mid = int64_t(1) << (kNb - 1);  // a = +1 at mid, -1 at mid - 1
  for (int64_t x = mid - 2; x <= mid + 1; ++x)
    for (int64_t y = mid - 2; y <= mid + 1; ++y)
      for (int64_t z = mid - 2; z <= mid + 1; ++z) check(vec(x, y, z));
  for (int64_t a : {int64_t(0), kD})
    for (int64_t b : {mid - 1, mid, int64_t(0), kD})
      for (int64_t c : {mid - 1, mid}) {
        check(vec(a, b, c));
        check(vec(c, a, b));
        check(vec(b, c, a));
      }
  std::printf("rs_shade normalize: component error at most 2^%.2f\n", std::log2(worst));
}

TEST(PrecShade, DotProducts) {
  Rng rng(test_seed(0x5AD2));
  double worst = 0;
  for (int i = 0; i < 300000; ++i) {
    shade_vec_t n = random_vec(rng), l = random_vec(rng), v = random_vec(rng);
    if (i % 2) highlight(rng, n, l, v);
    const ShadeDots d = rs_shade_dots(rs_shade_normalize(n), rs_shade_normalize(l), rs_shade_normalize(v));
    const D3 N = unit(decode(n)), L = unit(decode(l)), V = unit(decode(v));
    const double enl = std::fabs(double(d.nl) / kDotOne - dot(N, L)), env = std::fabs(double(d.nv) / kDotOne - dot(N, V));
    worst = std::max({worst, enl, env});
    ASSERT_LT(enl, kDotBound);
    ASSERT_LT(env, kDotBound);
    ASSERT_EQ(d.nh, d.nl + d.nv);
    // Q1.16 N.L and |N.V|: the dot rounded, within 2^-17 + the bound.
    ASSERT_LE(std::fabs(rs_shade_nl(d.nl) / kQ16 - std::min(std::max(dot(N, L), 0.0), 1.0)), 0x1p-17 + kDotBound);
    ASSERT_LE(std::fabs(rs_shade_abs_nv(d.nv) / kQ16 - std::fabs(dot(N, V))), 0x1p-17 + kDotBound);
  }
  std::printf("rs_shade dots: N.L, N.V error at most 2^%.2f\n", std::log2(worst));
}

// log2 of integers of every length, against log2: below by the chord (<= 2^-18.5),
// above by an entry's rounding.
TEST(PrecShade, Log2) {
  Rng rng(test_seed(0x5AD3));
  double lo = 0, hi = 0;
  for (int i = 0; i < 1000000; ++i) {
    const int bits = 1 + int(rng() % uint64_t(fmt::SHADE_LOG_IN_BITS));
    const uint64_t x = (uint64_t(1) << (bits - 1)) | (rng() & ((uint64_t(1) << (bits - 1)) - 1));
    const double e = double(rs_shade_log2(x)) / double(int64_t(1) << fmt::SHADE_LOG_FRAC_BITS) - std::log2(double(x));
    lo = std::min(lo, e);
    hi = std::max(hi, e);
    ASSERT_LT(std::fabs(e), kLog2Bound) << x;
  }
  for (int e = 0; e < int(fmt::SHADE_LOG_IN_BITS); ++e)
    ASSERT_EQ(rs_shade_log2(uint64_t(1) << e), int64_t(e) << fmt::SHADE_LOG_FRAC_BITS);
  std::printf("rs_shade log2: error in [-2^%.2f, 2^%.2f]\n", std::log2(-lo), std::log2(hi));
  EXPECT_LT(lo, -std::exp2(-19.5));  // the chord's error shows
}

// 2^-u over u in [0, 18], against exp2: relative error of the chord 2^-15 plus
// the rounding to Q1.16.
TEST(PrecShade, Exp2) {
  Rng rng(test_seed(0x5AD4));
  const int tf = int(fmt::SHADE_LOG_FRAC_BITS) + 1;
  double worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    const uint64_t u = rng() % (uint64_t(19) << tf);
    const double want = std::exp2(-std::ldexp(double(u), -tf));
    const double got = rs_shade_exp2(u) / kQ16;
    const double e = std::fabs(got - want);
    worst = std::max(worst, e);
    ASSERT_LE(e, 0x1p-17 + want * 0x1p-15) << u;
  }
  EXPECT_EQ(rs_shade_exp2(0), 1u << fmt::SHADE_POW_FRAC_BITS);
  EXPECT_EQ(rs_shade_exp2(uint64_t(18) << tf), 0u);
  std::printf("rs_shade exp2: error at most %.3g (2^-16 = %.3g)\n", worst, 0x1p-16);
}

// x^s alone: x = nh / sqrt(hh) of random integers (x spread over (0, 1], most
// of them near 1), s = 1 .. 255, against pow() of the same x. The bound, in
// units of 1.0: s x^s (2^-18.5 + 2^-23) ln 2 (the logs' chords and truncation) +
// x^s 2^-15 (exp2's chord) + 2^-17 (the rounding), below 0.13 / 255 everywhere.
TEST(PrecShade, PowAlone) {
  Rng rng(test_seed(0x5AD5));
  const int vf = int(fmt::SHADE_VEC_FRAC_BITS);
  double worst = 0, worst128 = 0;
  uint64_t big = 0;
  for (int i = 0; i < 1000000; ++i) {
    const uint32_t s = 1 + uint32_t(rng() % 255);
    const uint64_t hh = (uint64_t(1) << (2 * vf - 6)) + rng() % (uint64_t(4) << (2 * vf));  // |L + V|^2 in [2^-6, 4]
    const double sh = std::sqrt(double(hh)) * std::ldexp(1.0, vf);                       // nh of x = 1
    const double d = std::ldexp(double(rng() % 100000) / 100000.0, -int(rng() % 24));
    const int64_t nh = std::max<int64_t>(1, int64_t((1.0 - d) * sh));
    const double x = double(nh) / sh;
    const double want = std::pow(x, double(s)), got = rs_shade_pow(nh, hh, s) / kQ16;
    const double bound = double(s) * want * (std::exp2(-18.5) + 0x1p-23) * std::log(2.0) + want * 0x1p-15 + 0x1p-17;
    const double e = std::fabs(got - want);
    ASSERT_LE(e, bound) << "nh=" << nh << " hh=" << hh << " s=" << s;
    worst = std::max(worst, e);
    if (s <= 128) worst128 = std::max(worst128, e);
    big += want > 0.5;
  }
  std::printf("rs_shade pow: error at most %.4f LSB (shine <= 128: %.4f LSB)\n", 255 * worst, 255 * worst128);
  EXPECT_LT(255 * worst, 0.13);
  EXPECT_GT(big, 100000u);
  // x > 1 by rounding: t clamped to 0, x^s = 1; nh <= 0: 0.
  EXPECT_EQ(rs_shade_pow(int64_t(3) << (2 * vf), uint64_t(4) << (2 * vf), 200), 1u << fmt::SHADE_POW_FRAC_BITS);
  EXPECT_EQ(rs_shade_pow(0, uint64_t(1) << (2 * vf), 1), 0u);
  EXPECT_EQ(rs_shade_pow(-5, uint64_t(1) << (2 * vf), 1), 0u);
}

// Phong on random fragments: uniform codes (any lengths and directions) and
// highlights, shine spread over 1 .. 255, random colours.
TEST(PrecShade, PhongRandom) {
  Rng rng(test_seed(0x5AD6));
  ErrStats all, high;
  uint64_t spec = 0;
  for (int i = 0; i < 600000; ++i) {
    const shade_state_t st = random_state(rng, shade_mode_e::ShadePhong);
    shade_vec_t n = random_vec(rng), l = random_vec(rng), v = random_vec(rng);
    if (i % 2) highlight(rng, n, l, v);
    check_phong(st, n, l, v, uint32_t(rng()), st.shine > 128 ? high : all, &spec);
    if (::testing::Test::HasFailure()) return;
  }
  all.expect_spec("Phong random, shine 1 .. 128");
  high.expect_spec("Phong random, shine 129 .. 255");
  std::printf("  (%llu channels with a specular term above 32 LSB, unsaturated)\n", (unsigned long long)spec);
  EXPECT_GT(spec, 50000u);
}

// Phong on extreme fragments.
TEST(PrecShade, PhongExtremes) {
  Rng rng(test_seed(0x5AD7));
  ErrStats grazing, peak, along, shortv, axes, largest, opposite_lv;
  auto state = [&](uint32_t shine) {
    shade_state_t st = random_state(rng, shade_mode_e::ShadePhong);
    st.shine = shine;
    return st;
  };
  auto rlen = [&] { return 0.1 + 0.9 * double(rng() % 1000) / 1000.0; };
  const int64_t mid = int64_t(1) << (kNb - 1);
  for (int i = 0; i < 100000; ++i) {
    // Grazing light: L perpendicular to N up to 2^-k, V random.
    {
      const D3 N = unit(gauss3(rng, 1.0));
      D3 t = gauss3(rng, 1.0);
      t = unit(t + (-dot(t, N)) * N);
      const double eps = std::ldexp(double(rng() % 2000) / 1000.0 - 1.0, -int(rng() % 12));
      check_phong(state(1 + uint32_t(rng() % 255)), encode(rlen() * N), encode(rlen() * unit(t + eps * N)),
                  random_vec(rng), uint32_t(rng()), grazing);
    }
    // N.H -> 1: V the mirror of L about N, perturbed by 2^-k, shine 128 and 255.
    {
      shade_vec_t n, l, v;
      highlight(rng, n, l, v);
      check_phong(state(i % 2 ? 128 : 255), n, l, v, uint32_t(rng()), peak);
    }
    // N along or against L (up to 2^-k).
    {
      const D3 N = unit(gauss3(rng, 1.0));
      const D3 L = unit((i % 2 ? 1.0 : -1.0) * N + gauss3(rng, std::ldexp(1.0, -int(rng() % 14))));
      check_phong(state(1 + uint32_t(rng() % 255)), encode(rlen() * N), encode(rlen() * L), random_vec(rng),
                  uint32_t(rng()), along);
    }
    // The shortest vectors: every component within 3 codes of the middle.
    {
      auto near_mid = [&] { return vec(mid - 3 + int64_t(rng() % 6), mid - 3 + int64_t(rng() % 6), mid - 3 + int64_t(rng() % 6)); };
      check_phong(state(1 + uint32_t(rng() % 255)), near_mid(), i % 3 ? near_mid() : random_vec(rng), near_mid(),
                  uint32_t(rng()), shortv);
    }
    // Axis-aligned vectors (0, +-1 components: the middle codes, 0 and D), in any combination.
    {
      auto axis = [&] {
        const int64_t vals[4] = {mid - 1, mid, 0, kD};
        const int k = int(rng() % 3);
        int64_t c[3] = {vals[rng() % 2], vals[rng() % 2], vals[rng() % 2]};
        c[k] = vals[2 + rng() % 2];
        return vec(c[0], c[1], c[2]);
      };
      check_phong(state(1 + uint32_t(rng() % 255)), axis(), axis(), axis(), uint32_t(rng()), axes);
    }
    // The largest components: every one 0 or D (the cube's corners) or one code in.
    {
      auto corner = [&] {
        auto c = [&] { return (rng() % 2 ? kD : 0) + (rng() % 4 == 0 ? (rng() % 2 ? -1 : 1) : 0); };
        return vec(std::clamp<int64_t>(c(), 0, kD), std::clamp<int64_t>(c(), 0, kD), std::clamp<int64_t>(c(), 0, kD));
      };
      check_phong(state(1 + uint32_t(rng() % 255)), corner(), corner(), corner(), uint32_t(rng()), largest);
    }
    // L nearly opposite V (|L + V| down to 2^-8 and below, where the bound is not claimed), N along L + V's
    // direction's normal so that N.H may be near 1.
    {
      const D3 L = unit(gauss3(rng, 1.0));
      D3 t = gauss3(rng, 1.0);
      t = unit(t + (-dot(t, L)) * L);
      const D3 V = unit((-1.0) * L + std::ldexp(0.5 + double(rng() % 1000) / 1000.0, -int(rng() % 9)) * t);
      check_phong(state(1 + uint32_t(rng() % 255)), encode(rlen() * unit(t + gauss3(rng, 0.01))), encode(rlen() * L),
                  encode(rlen() * V), uint32_t(rng()), opposite_lv);
    }
    if (::testing::Test::HasFailure()) return;
  }
  grazing.expect_spec("Phong grazing light");
  peak.expect_spec("Phong N.H -> 1, shine 128 and 255");
  along.expect_spec("Phong N along / against L");
  shortv.expect_spec("Phong shortest vectors");
  axes.expect_spec("Phong axis-aligned vectors");
  largest.expect_spec("Phong largest components");
  opposite_lv.expect_spec("Phong L nearly opposite V, |L + V| >= 2^-8");
}

// Toon on random fragments and on fragments at its thresholds: away from them
// (by more than kToonMargin) within 1 LSB of the double's y kd; near them one
// of the two sides' values.
TEST(PrecShade, Toon) {
  Rng rng(test_seed(0x5AD8));
  uint64_t n_far = 0, n_near = 0, n_black = 0, n_lit = 0, n_half = 0;
  for (int i = 0; i < 400000; ++i) {
    const shade_state_t st = random_state(rng, shade_mode_e::ShadeToon);
    shade_vec_t n = random_vec(rng), l = random_vec(rng), v = random_vec(rng);
    if (i % 2) {
      // N.L near 1/2 or |N.V| near 0.2 (within 2^-k).
      const D3 N = unit(gauss3(rng, 1.0));
      D3 t = gauss3(rng, 1.0);
      t = unit(t + (-dot(t, N)) * N);
      auto at = [&](double c) {
        const double cc = c + std::ldexp(double(rng() % 2000) / 1000.0 - 1.0, -int(rng() % 20));
        return cc * N + std::sqrt(std::max(0.0, 1.0 - cc * cc)) * t;
      };
      n = encode(N);
      if (rng() % 2)
        l = encode(at(0.5));
      else
        v = encode(at(rng() % 2 ? 0.2 : -0.2));
    }
    const uint32_t base = uint32_t(rng());
    const uint32_t out = rs_shade(st, n, l, v, base);
    ASSERT_EQ(out >> 24, base >> 24);
    const Ref r = ref_shade(st, n, l, v, base);
    const bool near = std::fabs(r.nl - 0.5) <= kToonMargin || std::fabs(std::fabs(r.nv) - 0.2) <= kToonMargin;
    const auto kd_st = rgb(st.kd);
    for (int c = 0; c < 3; ++c) {
      const double kd = st.kd_from_base ? chan(base, c) : kd_st[size_t(c)];
      const double got = chan(out, c);
      if (!near) {
        ASSERT_LE(std::fabs(got - r.c[size_t(c)]), 1.0) << "N.L " << r.nl << " N.V " << r.nv;
      } else {
        const bool ok = got == 0 || std::fabs(got - kd) <= 1.0 || std::fabs(got - kd / 2) <= 1.0;
        ASSERT_TRUE(ok) << got << " kd " << kd;
      }
    }
    near ? ++n_near : ++n_far;
    if (!near) std::fabs(r.nv) < 0.2 ? ++n_black : r.nl > 0.5 ? ++n_lit : ++n_half;
  }
  std::printf("rs_shade toon: %llu fragments away from the thresholds (%llu black, %llu lit, %llu half), %llu near\n",
              (unsigned long long)n_far, (unsigned long long)n_black, (unsigned long long)n_lit,
              (unsigned long long)n_half, (unsigned long long)n_near);
  EXPECT_GT(n_black, 20000u);
  EXPECT_GT(n_lit, 20000u);
  EXPECT_GT(n_half, 20000u);
  EXPECT_GT(n_near, 100u);
}

// Gouraud and the undefined mode code: the base colour, whatever the vectors.
TEST(PrecShade, GouraudPasses) {
  Rng rng(test_seed(0x5AD9));
  for (int i = 0; i < 10000; ++i) {
    shade_state_t st = random_state(rng, i % 2 ? shade_mode_e::ShadeGouraud : shade_mode_e(3));
    const uint32_t base = uint32_t(rng());
    ASSERT_EQ(rs_shade(st, random_vec(rng), random_vec(rng), random_vec(rng), base), base);
  }
}

// L = -V exactly (the double formula has no H): the specular term is 0, the rest
// as the formula without it; the shortest vectors of all (the middle codes) shade
// as their (+-1, +-1, +-1) / sqrt(3) directions.
TEST(PrecShade, Degenerate) {
  Rng rng(test_seed(0x5ADA));
  uint64_t n_opp = 0;
  for (int i = 0; i < 100000; ++i) {
    shade_state_t st = random_state(rng, shade_mode_e::ShadePhong);
    const shade_vec_t n = random_vec(rng), l = random_vec(rng);
    // V = -L scaled by 1/3 .. 1 where the codes allow it exactly, else -L.
    const int64_t a[3] = {2 * int64_t(l.x) - kD, 2 * int64_t(l.y) - kD, 2 * int64_t(l.z) - kD};
    const int64_t k = (a[0] % 3 == 0 && a[1] % 3 == 0 && a[2] % 3 == 0 && rng() % 2) ? 3 : 1;
    const shade_vec_t v = vec((kD - a[0] / k) / 2, (kD - a[1] / k) / 2, (kD - a[2] / k) / 2);
    ASSERT_TRUE(opposite(l, v));
    ShadeTrace tr;
    const uint32_t base = uint32_t(rng());
    const uint32_t out = rs_shade(st, n, l, v, base, &tr);
    ASSERT_EQ(tr.p, 0u) << "the specular term of L = -V";
    ASSERT_LT(tr.dots.hh, uint64_t(fmt::SHADE_HH_MIN));
    st.ks = {};  // the formula without its specular term
    const Ref r = ref_shade(st, n, l, v, base);
    for (int c = 0; c < 3; ++c) ASSERT_LE(std::fabs(chan(out, c) - r.c[size_t(c)]), kPhongBound);
    ++n_opp;
  }
  EXPECT_EQ(n_opp, 100000u);
  const int64_t mid = int64_t(1) << (kNb - 1);
  const ShadeVec c = rs_shade_normalize(vec(mid, mid - 1, mid));
  const double s3 = kVecOne / std::sqrt(3.0);
  EXPECT_NEAR(double(c[0]), s3, 1.0);
  EXPECT_NEAR(double(c[1]), -s3, 1.0);
  EXPECT_NEAR(double(c[2]), s3, 1.0);
}

}  // namespace
}  // namespace rs::prec
