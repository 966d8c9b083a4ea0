// The Gray-Scott reaction-diffusion textures: the step against a plain
// reference of the formula, determinism, the torus (the texture tiles),
// patterns that are patterns, and parameter sets that differ.
#include "host/reaction_diffusion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace rs::host {
namespace {

// One step of the formula in double, with modulo indexing on the torus:
// slow and obvious, independent of the padded, vectorised loop.
void reference_step(std::vector<double>& a, std::vector<double>& b, int w, int h, const GrayScottParams& p) {
  std::vector<double> na(a.size()), nb(b.size());
  auto at = [&](const std::vector<double>& g, int x, int y) { return g[size_t(((y + h) % h) * w + (x + w) % w)]; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto lap = [&](const std::vector<double>& g) {
        double edge = at(g, x - 1, y) + at(g, x + 1, y) + at(g, x, y - 1) + at(g, x, y + 1);
        double corner = at(g, x - 1, y - 1) + at(g, x + 1, y - 1) + at(g, x - 1, y + 1) + at(g, x + 1, y + 1);
        return 0.2 * edge + 0.05 * corner - at(g, x, y);
      };
      const double A = at(a, x, y), B = at(b, x, y);
      na[size_t(y * w + x)] = A + (p.diffusion_a * lap(a) - A * B * B + p.feed * (1 - A)) * p.dt;
      nb[size_t(y * w + x)] = B + (p.diffusion_b * lap(b) + A * B * B - (p.kill + p.feed) * B) * p.dt;
    }
  a.swap(na);
  b.swap(nb);
}

// The red channel of each texel, as a double.
std::vector<double> reds(const Texture& t) {
  std::vector<double> r;
  for (uint32_t px : t.levels[0].texels) r.push_back(double(px & 0xFFu));
  return r;
}

double variance(const std::vector<double>& x) {
  double m = 0, v = 0;
  for (double e : x) m += e;
  m /= double(x.size());
  for (double e : x) v += (e - m) * (e - m);
  return v / double(x.size());
}

constexpr uint32_t kDark = 0xFF000000u, kLight = 0xFFFFFFFFu;  // ramp 0 .. 255 on every channel

TEST(GrayScott, StepMatchesTheFormula) {
  // A grid that is not square and not a multiple of the vector width.
  const int w = 37, h = 23;
  GrayScottParams p = gray_scott_maze();
  p.dt = 0.8f;
  p.diffusion_a = 0.9f;
  GrayScottField f = gray_scott_seed(w, h, 5);
  std::vector<double> a(f.a.begin(), f.a.end()), b(f.b.begin(), f.b.end());
  for (int n = 1; n <= 20; ++n) {
    gray_scott_run(f, p, 1);
    reference_step(a, b, w, h, p);
    double err = 0.0;
    for (size_t i = 0; i < a.size(); ++i) err = std::max({err, std::abs(f.a[i] - a[i]), std::abs(f.b[i] - b[i])});
    ASSERT_LT(err, 1e-5) << "step " << n;
  }
  // The start differs from the end: the test compared something that moved.
  const GrayScottField s = gray_scott_seed(w, h, 5);
  EXPECT_NE(s.b, f.b);
}

TEST(GrayScott, SeedPatches) {
  const GrayScottField f = gray_scott_seed(128, 128, 3);
  long perturbed = 0;
  for (size_t i = 0; i < f.a.size(); ++i) {
    EXPECT_TRUE((f.a[i] == 1.0f && f.b[i] == 0.0f) || (f.a[i] == 0.5f && f.b[i] == 0.25f));
    perturbed += f.b[i] != 0.0f;
  }
  // 40 patches of 36 to 100 cells, some overlapping.
  EXPECT_GT(perturbed, 500);
  EXPECT_LT(perturbed, 4000);
  EXPECT_EQ(gray_scott_seed(128, 128, 3).b, f.b);
  EXPECT_NE(gray_scott_seed(128, 128, 4).b, f.b);
}

TEST(GrayScott, DeterministicForASeed) {
  const Texture t1 = gray_scott_texture(6, gray_scott_stripes(9, 1500), kDark, kLight);
  const Texture t2 = gray_scott_texture(6, gray_scott_stripes(9, 1500), kDark, kLight);
  const Texture t3 = gray_scott_texture(6, gray_scott_stripes(10, 1500), kDark, kLight);
  ASSERT_EQ(t1.levels.size(), 7u);  // 64 x 64 .. 1 x 1
  EXPECT_EQ(t1.log2_w, 6);
  EXPECT_EQ(t1.log2_h, 6);
  EXPECT_EQ(t1.source.rfind("gray_scott 6 ", 0), 0u) << t1.source;  // a triangle file names it
  EXPECT_EQ(t1.levels[0].texels, t2.levels[0].texels);
  EXPECT_NE(t1.levels[0].texels, t3.levels[0].texels);
}

TEST(GrayScott, PeriodicGridSoTheTextureTiles) {
  // On a torus the system commutes with cyclic shifts: running a shifted
  // start gives the shifted result, to the bit (the update of every cell is
  // the same arithmetic). Clamped or zero-flux borders would not.
  const int w = 64, h = 48, sx = 37, sy = 11;
  const GrayScottParams p = gray_scott_stripes(2);
  GrayScottField f = gray_scott_seed(w, h, 2), g = f;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      g.A((x + sx) % w, (y + sy) % h) = f.A(x, y);
      g.B((x + sx) % w, (y + sy) % h) = f.B(x, y);
    }
  gray_scott_run(f, p, 800);
  gray_scott_run(g, p, 800);
  int differ = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) differ += g.B((x + sx) % w, (y + sy) % h) != f.B(x, y);
  EXPECT_EQ(differ, 0);

  // In the texture, neighbours across the seam differ no more than
  // neighbours inside it.
  const Texture t = gray_scott_texture(7, gray_scott_maze(4), kDark, kLight);
  const TexLevel& l = t.levels[0];
  auto red = [&](int x, int y) { return double(l.at((x + l.w) % l.w, (y + l.h) % l.h) & 0xFFu); };
  double seam = 0, inside = 0;
  for (int y = 0; y < l.h; ++y) {
    seam += std::abs(red(l.w - 1, y) - red(0, y)) + std::abs(red(y, l.h - 1) - red(y, 0));
    inside += std::abs(red(l.w / 2 - 1, y) - red(l.w / 2, y)) + std::abs(red(y, l.h / 2 - 1) - red(y, l.h / 2));
  }
  EXPECT_GT(inside, 0.0);
  EXPECT_LT(seam, 2.0 * inside);
}

TEST(GrayScott, PatternsNotUniformAndParameterSetsDiffer) {
  // 128 x 128 at 4000 steps, the size the scene uses.
  const Texture spots = gray_scott_texture(7, gray_scott_spots(1), kDark, kLight);
  const Texture stripes = gray_scott_texture(7, gray_scott_stripes(1), kDark, kLight);
  const Texture maze = gray_scott_texture(7, gray_scott_maze(1), kDark, kLight);
  // The ramp spans 0 .. 255: both ends are taken (min B and max B).
  for (const Texture* t : {&spots, &stripes, &maze}) {
    const std::vector<double> r = reds(*t);
    EXPECT_EQ(*std::min_element(r.begin(), r.end()), 0.0);
    EXPECT_EQ(*std::max_element(r.begin(), r.end()), 255.0);
    // A pattern, not a flat field with a few specks: a standard deviation of
    // at least a sixth of the range.
    EXPECT_GT(std::sqrt(variance(r)), 255.0 / 6.0);
    for (uint32_t px : t->levels[0].texels) {
      EXPECT_EQ(px >> 24, 0xFFu);                  // alpha of both ends
      EXPECT_EQ((px >> 8) & 0xFFu, px & 0xFFu);    // grey ramp
    }
  }
  // The sets differ texel by texel, and in kind: spots are isolated dots on
  // the background (a small part of the area is high), a maze covers about
  // as much as it leaves.
  auto high = [](const Texture& t) {
    double n = 0;
    for (double r : reds(t)) n += r > 127.5;
    return n / double(t.levels[0].texels.size());
  };
  auto differing = [](const Texture& x, const Texture& y) {
    double n = 0;
    for (size_t i = 0; i < x.levels[0].texels.size(); ++i)
      n += std::abs(double(x.levels[0].texels[i] & 0xFF) - double(y.levels[0].texels[i] & 0xFF)) > 32;
    return n / double(x.levels[0].texels.size());
  };
  EXPECT_GT(differing(spots, maze), 0.25);
  EXPECT_GT(differing(stripes, maze), 0.25);
  EXPECT_GT(differing(spots, stripes), 0.25);
  EXPECT_LT(high(spots), 0.3);
  EXPECT_GT(high(maze), 0.3);
  EXPECT_LT(high(maze), 0.7);
}

TEST(GrayScott, TwoColourRamp) {
  GrayScottField f;
  f.w = 4;
  f.h = 1;
  f.a = {1, 1, 1, 1};
  f.b = {0.1f, 0.3f, 0.2f, 0.5f};  // t = 0, 1/2, 1/4, 1
  const uint32_t c0 = 0x80402010u, c1 = 0xFE00F030u;
  const std::vector<uint32_t> px = gray_scott_colours(f, c0, c1);
  EXPECT_EQ(px[0], c0);
  EXPECT_EQ(px[3], c1);
  // Channel by channel: R 0x10 -> 0x30, G 0x20 -> 0xF0, B 0x40 -> 0x00, A 0x80 -> 0xFE.
  EXPECT_EQ(px[1], 0xBF208820u);
  EXPECT_EQ(px[2] & 0xFFu, 0x18u);
  // A uniform field maps to c0.
  f.b = {0.2f, 0.2f, 0.2f, 0.2f};
  for (uint32_t p : gray_scott_colours(f, c0, c1)) EXPECT_EQ(p, c0);
}

}  // namespace
}  // namespace rs::host
