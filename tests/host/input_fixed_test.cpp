// The host's conversion of clip-space positions into the hardware's input
// format (to_hardware): the nearest multiple of 2^-CLIP_FRAC_BITS, ties up,
// checked against an integer computation from the double's own mantissa and
// exponent, for values that are not multiples of the step (the ones where
// rounding happens), ties of both signs, and the ends of the accepted range.
#include "host/to_hardware.hpp"
#include "rs_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rs {
namespace {

// v * 2^CLIP_FRAC_BITS rounded to the nearest integer, ties towards +inf,
// in integers only: v = m * 2^e with an integer m of at most 53 bits.
int64_t exact_fixed(double v) {
  int e = 0;
  const double f = std::frexp(v, &e);                   // v = f * 2^e, 0.5 <= |f| < 1
  const int64_t m = int64_t(std::ldexp(f, 53));          // exact: f has 53 significant bits
  const int shift = 53 - e - fmt::CLIP_FRAC_BITS;        // v * 2^FRAC = m * 2^-shift
  if (shift <= 0) return m << -shift;
  if (shift > 62) return 0;                              // far below half a step (|v| < 2^-21 here)
  // floor((m + 2^(shift-1)) / 2^shift): the arithmetic shift floors negatives too.
  return (m + (int64_t(1) << (shift - 1))) >> shift;
}

int64_t converted(double x) {
  ClipStream s;
  s.width = s.height = 8;
  ClipTriangle t;
  t.v[0].pos = {x, 0.25, 0.0, 1.0};
  t.v[1].pos = {1.0, 0.0, 0.0, 1.0};
  t.v[2].pos = {0.0, 1.0, 0.0, 1.0};
  s.tris.push_back(t);
  return triangles_of(to_hardware(s, make_cfg(s)))[0].v[0].x;
}

TEST(InputFixed, RandomValuesRoundToTheNearestStep) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> mag(-20.0, 17.9);  // |v| from 2^-20 to 2^17.9
  int rounded = 0;
  for (int i = 0; i < 200000; ++i) {
    const double v = (rng() & 1 ? -1.0 : 1.0) * std::exp2(mag(rng));
    const int64_t want = exact_fixed(v);
    ASSERT_EQ(converted(v), want) << "v = " << v;
    if (std::ldexp(double(want), -fmt::CLIP_FRAC_BITS) != v) ++rounded;
  }
  EXPECT_GT(rounded, 190000) << "nearly every random value falls between two steps";
}

TEST(InputFixed, FloatsOfTheScenesRoundToTheNearestStep) {
  // What the scenes compute in float: values with more fraction bits than the step.
  for (float f : {0.1f, -0.1f, 1.0f / 3.0f, -2.0f / 3.0f, 3.14159274f, std::nextafter(1.0f, 0.0f),
                  std::nextafter(-0.5f, 0.0f), 1e-7f, 4e-7f, 5e-7f, 6e-7f, 7.99999952f}) {
    EXPECT_EQ(converted(double(f)), exact_fixed(double(f))) << f;
  }
  // 1e-7 is below half a step: 0; 6e-7 is above: one step.
  EXPECT_EQ(converted(double(1e-7f)), 0);
  EXPECT_EQ(converted(double(6e-7f)), 1);
}

TEST(InputFixed, TiesRoundUp) {
  const double half = std::ldexp(1.0, -fmt::CLIP_FRAC_BITS - 1);
  for (int64_t k : {int64_t(0), int64_t(1), int64_t(-1), int64_t(2), int64_t(-2), int64_t(12345),
                    int64_t(-12345), (int64_t(1) << 37) - 2, -(int64_t(1) << 37)}) {
    const double v = std::ldexp(double(k), -fmt::CLIP_FRAC_BITS) + half;  // exactly between k and k + 1
    EXPECT_EQ(converted(v), k + 1) << "tie above step " << k;
    // Just below and above the tie.
    EXPECT_EQ(converted(std::nextafter(v, -1e9)), k) << "below the tie above step " << k;
    EXPECT_EQ(converted(std::nextafter(v, 1e9)), k + 1) << "above the tie above step " << k;
  }
}

TEST(InputFixed, EndsOfTheAcceptedRange) {
  const double lim = CLIP_INPUT_LIMIT;  // 2^18
  const double step = std::ldexp(1.0, -fmt::CLIP_FRAC_BITS);
  const int64_t top = int64_t(std::ldexp(lim, fmt::CLIP_FRAC_BITS));  // 2^38: not in the format
  EXPECT_EQ(converted(lim - step), top - 1);
  EXPECT_EQ(converted(262143.995), exact_fixed(262143.995)) << "not a float: a double keeps it";
  EXPECT_EQ(converted(-(lim - step)), -(top - 1));
  EXPECT_EQ(converted(-lim + step / 2), -(top - 1)) << "a tie, up, stays inside";
  EXPECT_THROW(converted(lim - step / 4), InputRangeError) << "rounds to 2^18";
  EXPECT_THROW(converted(lim - step / 2), InputRangeError) << "a tie, up, to 2^18";
  EXPECT_THROW(converted(-lim + step / 4), InputRangeError) << "rounds to -2^18";
  EXPECT_THROW(converted(lim), InputRangeError);
  EXPECT_THROW(converted(-1e300), InputRangeError);
  try {
    converted(lim - step / 4);
  } catch (const InputRangeError& e) {
    EXPECT_NE(std::string(e.what()).find("rounds to the end of the clip-space input range"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rs
