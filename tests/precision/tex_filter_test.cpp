// The texture sampler's model (rs_tex_sample and its steps) against exact
// arithmetic of the stated weights:
// * bilinear, exhaustively over all 256 x 256 sub-texel weight pairs, on
//   random and extreme texel quads: the channel is the exact weighted mean
//   rounded to nearest, ties up; through the whole sampler too (a 2048 x 2
//   texture, whose coordinate steps are exactly one weight unit);
// * trilinear: the exact rational of all eight weights (256 - f) wx wy and f
//   wx wy, rounded once; every filtered value (every filter) between the min
//   and max of the texels used;
// * the wraps against the Vulkan formulas; the banks: two texels of one
//   footprint in one bank are one texel;
// * no seams: sampling across the repeat (and mirrored repeat) seam equals
//   sampling a texture that holds the tiles side by side.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "host/texture.hpp"
#include "rs_model.hpp"

namespace rs {
namespace {

using Rng = std::mt19937_64;
constexpr int64_t kOneU = int64_t(1) << fmt::TEX_COORD_FRAC_BITS;

uint32_t chan(uint32_t t, size_t c) { return (t >> (8 * c)) & 0xFFu; }

// n / d rounded to nearest, ties up, checked as a property of the result r:
// |r d - n| <= d / 2, and a tie goes up.
::testing::AssertionResult rounds_to(uint64_t r, uint64_t n, uint64_t d) {
  const int64_t e = int64_t(r * d) - int64_t(n);  // r d - n
  if (2 * std::llabs(e) > int64_t(d) || (2 * e == -int64_t(d)))
    return ::testing::AssertionFailure() << r << " is not " << n << " / " << d << " rounded to nearest, ties up";
  return ::testing::AssertionSuccess();
}

// A level of w x h random texels.
host::TexLevel random_level(Rng& rng, int w, int h) {
  host::TexLevel l;
  l.w = w;
  l.h = h;
  l.texels.resize(size_t(w) * size_t(h));
  for (auto& t : l.texels) t = uint32_t(rng());
  return l;
}

TEST(TexFilter, BilinearEveryWeightPair) {
  Rng rng(0xB11);
  std::vector<std::array<uint32_t, 4>> quads = {
      {0, 0, 0, 0}, {255, 255, 255, 255}, {0, 255, 0, 255}, {255, 0, 0, 0}, {0, 0, 0, 255}, {1, 0, 0, 0}, {254, 255, 255, 255}};
  for (int i = 0; i < 9; ++i) quads.push_back({uint32_t(rng() % 256), uint32_t(rng() % 256), uint32_t(rng() % 256), uint32_t(rng() % 256)});
  for (const auto& t : quads) {
    const uint32_t lo = *std::min_element(t.begin(), t.end()), hi = *std::max_element(t.begin(), t.end());
    for (uint32_t a = 0; a < 256; ++a) {
      for (uint32_t b = 0; b < 256; ++b) {
        // The exact sum of the stated weights: (1 - a/256, a/256) x (1 - b/256, b/256), over 2^16.
        const uint64_t n = uint64_t(t[0]) * (256 - a) * (256 - b) + uint64_t(t[1]) * a * (256 - b) +
                           uint64_t(t[2]) * (256 - a) * b + uint64_t(t[3]) * a * b;
        const uint32_t s = rs_tex_bilinear_sum(t, a, b);
        ASSERT_EQ(s, n) << "a " << a << " b " << b;
        const uint32_t r = rs_tex_blend(s, 0, 0, false);
        ASSERT_TRUE(rounds_to(r, n, 65536)) << "a " << a << " b " << b;
        ASSERT_TRUE(r >= lo && r <= hi) << r << " outside [" << lo << ", " << hi << "]";
      }
    }
  }
}

// The whole sampler: a 2048 x 2 texture, bilinear, repeat. At level 0 one LSB of
// u is one weight unit (u has TEX_LOG2_MAX + 8 fraction bits), so u = (x + 1/2 + a /
// 256) / 2048 gives texels x, x + 1 and weight a exactly; v likewise, 2^10 LSB a unit.
TEST(TexFilter, BilinearEveryWeightPairThroughTheSampler) {
  Rng rng(0xB12);
  const host::TexLevel l0 = random_level(rng, 2048, 2);
  TexMemory mem;
  host::load_textures(mem, host::pack_textures({host::make_texture(l0, 1)}));
  fmt::tex_req_t req;
  req.sampler.filter = fmt::tex_filter_e::TexBilinear;
  req.sampler.wrap_u = fmt::tex_wrap_e::WrapRepeat;
  req.sampler.wrap_v = fmt::tex_wrap_e::WrapRepeat;
  req.sampler.tex = 0;
  req.coord.lod = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const int64_t x = int64_t(rng() % 2048);
    for (int64_t a = 0; a < 256; ++a) {
      for (int64_t b = 0; b < 256; ++b) {
        req.coord.u = x * 256 + 128 + a;                       // (x + 1/2 + a/256) / 2048
        req.coord.v = (int64_t(0) * 256 + 128 + b) << 10;      // (0 + 1/2 + b/256) / 2
        const uint32_t got = rs_tex_sample(mem, req).rgba;
        const std::array<uint32_t, 4> tx = {l0.at(int(x), 0), l0.at(int((x + 1) % 2048), 0), l0.at(int(x), 1),
                                            l0.at(int((x + 1) % 2048), 1)};
        for (size_t c = 0; c < 4; ++c) {
          const uint64_t n = uint64_t(chan(tx[0], c)) * uint64_t(256 - a) * uint64_t(256 - b) +
                             uint64_t(chan(tx[1], c)) * uint64_t(a) * uint64_t(256 - b) +
                             uint64_t(chan(tx[2], c)) * uint64_t(256 - a) * uint64_t(b) +
                             uint64_t(chan(tx[3], c)) * uint64_t(a) * uint64_t(b);
          ASSERT_TRUE(rounds_to(chan(got, c), n, 65536)) << "x " << x << " a " << a << " b " << b << " c " << c;
        }
      }
    }
  }
}

// Textures for the random tests: square, rectangular, thin, one texel, partial pyramid.
std::vector<host::Texture> some_textures(Rng& rng) {
  auto lvl = [&](int w, int h) {
    host::TexLevel l;
    l.w = w;
    l.h = h;
    l.texels.resize(size_t(w) * size_t(h));
    for (auto& t : l.texels) t = rng() % 4 == 0 ? ((rng() & 1) ? 0xFFFFFFFFu : 0u) : uint32_t(rng());
    return l;
  };
  return {host::make_texture(lvl(32, 32)), host::make_texture(lvl(64, 4)), host::make_texture(lvl(1, 128)),
          host::make_texture(lvl(1, 1)), host::make_texture(lvl(16, 16), 2), host::make_texture(lvl(256, 1))};
}

fmt::tex_req_t random_req(Rng& rng, uint64_t textures) {
  fmt::tex_req_t r;
  r.sampler.filter = fmt::tex_filter_e(rng() % 5);
  r.sampler.wrap_u = fmt::tex_wrap_e(rng() % 3);
  r.sampler.wrap_v = fmt::tex_wrap_e(rng() % 3);
  r.sampler.tex = rng() % textures;
  r.coord.u = int64_t(rng() % uint64_t(8 * kOneU)) - 4 * kOneU;
  r.coord.v = int64_t(rng() % uint64_t(8 * kOneU)) - 4 * kOneU;
  r.coord.lod = int64_t(rng() % (12 * 256)) - 2 * 256;
  return r;
}

// Every filter: the sample is the exact rational of its weights over the texels
// it uses (trilinear: all eight weights (256 - f) wx wy and f wx wy in one sum
// over 2^24), rounded once, and lies between their min and max per channel.
TEST(TexFilter, EveryFilterExactAndWithinTheTexelsUsed) {
  Rng rng(0x7C1);
  const std::vector<host::Texture> tex = some_textures(rng);
  TexMemory mem;
  host::load_textures(mem, host::pack_textures(tex));
  int two_levels = 0;
  for (int i = 0; i < 200000; ++i) {
    const fmt::tex_req_t r = random_req(rng, tex.size());
    const TexAddr ad = rs_tex_addr(mem.desc[size_t(r.sampler.tex)], r);
    const uint32_t got = rs_tex_sample(mem, r).rgba;
    two_levels += ad.levels == 2;
    for (size_t c = 0; c < 4; ++c) {
      uint64_t n = 0;
      uint32_t lo = 255, hi = 0;
      for (int p = 0; p < ad.levels; ++p) {
        const TexFootprint& fp = ad.fp[size_t(p)];
        const uint64_t wl = ad.levels == 1 ? 256 : (p == 0 ? 256 - ad.f : ad.f);
        const host::TexLevel& lv = tex[size_t(r.sampler.tex)].levels[size_t(fp.level)];
        for (int j = 0; j < 2; ++j) {
          for (int k = 0; k < 2; ++k) {
            const uint64_t wx = k ? fp.a : 256 - fp.a, wy = j ? fp.b : 256 - fp.b;
            const uint32_t t = chan(lv.at(int(fp.x[size_t(k)]), int(fp.y[size_t(j)])), c);
            n += uint64_t(t) * wl * wx * wy;
            if (wl * wx * wy != 0) {
              lo = std::min(lo, t);
              hi = std::max(hi, t);
            }
          }
        }
      }
      ASSERT_TRUE(rounds_to(chan(got, c), n, uint64_t(1) << 24)) << r.describe() << " channel " << c;
      ASSERT_TRUE(chan(got, c) >= lo && chan(got, c) <= hi)
          << r.describe() << " channel " << c << ": " << chan(got, c) << " outside [" << lo << ", " << hi << "]";
    }
  }
  EXPECT_GT(two_levels, 10000) << "too few trilinear samples between two levels";
}

// The level choice against the stated rules: lambda clamped to [0, levels - 1];
// point mip lambda + 1/2, integer part; linear mip integer part and fraction.
TEST(TexFilter, LevelOfDetail) {
  fmt::tex_desc_t d;
  d.base = 0;
  d.log2_w = 5;
  d.log2_h = 3;
  d.levels = 6;
  fmt::tex_req_t r;
  for (int64_t lod = -40000; lod <= 40000; lod += 7) {
    r.coord.lod = std::clamp<int64_t>(lod, -32768, 32767);
    const double lam = std::clamp(double(r.coord.lod) / 256.0, 0.0, 5.0);
    r.sampler.filter = fmt::tex_filter_e::TexBilinearMipNearest;
    EXPECT_EQ(rs_tex_addr(d, r).fp[0].level, int(std::floor(lam + 0.5))) << lod;
    r.sampler.filter = fmt::tex_filter_e::TexTrilinear;
    const TexAddr t = rs_tex_addr(d, r);
    EXPECT_EQ(t.fp[0].level, int(std::floor(lam))) << lod;
    EXPECT_EQ(double(t.f), (lam - std::floor(lam)) * 256.0) << lod;
    EXPECT_EQ(t.levels, t.f ? 2 : 1);
    if (t.levels == 2) {
      EXPECT_EQ(t.fp[1].level, t.fp[0].level + 1);
    }
    r.sampler.filter = fmt::tex_filter_e::TexBilinear;
    EXPECT_EQ(rs_tex_addr(d, r).fp[0].level, 0);
  }
}

// The wraps against the Vulkan specification's formulas, written out here.
TEST(TexFilter, WrapsAsVulkanDefinesThem) {
  for (int lw = 0; lw <= fmt::TEX_LOG2_MAX; ++lw) {
    const int64_t size = int64_t(1) << lw;
    for (int64_t i = -3 * size - 70; i <= 3 * size + 70; ++i) {
      const int64_t mod = ((i % size) + size) % size;
      const int64_t mod2 = ((i % (2 * size)) + 2 * size) % (2 * size);
      auto mirror = [](int64_t a) { return a >= 0 ? a : -(1 + a); };
      EXPECT_EQ(rs_tex_wrap(fmt::tex_wrap_e::WrapRepeat, i, lw), mod);
      EXPECT_EQ(rs_tex_wrap(fmt::tex_wrap_e::WrapClampToEdge, i, lw), std::min(std::max(i, int64_t(0)), size - 1));
      EXPECT_EQ(rs_tex_wrap(fmt::tex_wrap_e::WrapMirroredRepeat, i, lw), (size - 1) - mirror(mod2 - size))
          << "i " << i << " size " << size;
    }
  }
}

// The bank layout: a footprint's positions in one bank are one texel, so one
// read a bank serves the footprint (the RTL asserts it too).
TEST(TexFilter, FootprintReadsEachBankOnce) {
  Rng rng(0xBA4C);
  const std::vector<host::Texture> tex = some_textures(rng);
  TexMemory mem;
  host::load_textures(mem, host::pack_textures(tex));
  for (int i = 0; i < 200000; ++i) {
    const fmt::tex_req_t r = random_req(rng, tex.size());
    const fmt::tex_desc_t& d = mem.desc[size_t(r.sampler.tex)];
    const TexAddr ad = rs_tex_addr(d, r);
    for (int p = 0; p < ad.levels; ++p) {
      const TexFootprint& fp = ad.fp[size_t(p)];
      for (size_t q = 0; q < 4; ++q)
        for (size_t q2 = 0; q2 < q; ++q2) {
          const uint64_t x = uint64_t(fp.x[q & 1]), y = uint64_t(fp.y[q >> 1]);
          const uint64_t x2 = uint64_t(fp.x[q2 & 1]), y2 = uint64_t(fp.y[q2 >> 1]);
          if (TexMemory::bank_of(x, y) == TexMemory::bank_of(x2, y2)) {
            ASSERT_TRUE(x == x2 && y == y2) << r.describe() << ": two texels in bank " << TexMemory::bank_of(x, y);
          }
        }
    }
  }
}

// No seams: a texture A sampled across its repeat seam (u, v near 0) equals a
// texture B holding A tiled 2 x 2 sampled at the same texel-space point away
// from any edge (u_B = u_A / 2 + 1/2); likewise mirrored repeat against B =
// [flip(A) | A] over [flip(A) | A] flipped in y. Every filter of one level.
TEST(TexFilter, NoSeamAtTheWrap) {
  Rng rng(0x5EA);
  const host::TexLevel a = random_level(rng, 16, 8);
  host::TexLevel tiled, mirrored;
  tiled.w = mirrored.w = 32;
  tiled.h = mirrored.h = 16;
  tiled.texels.resize(512);
  mirrored.texels.resize(512);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      tiled.texels[size_t(y * 32 + x)] = a.at(x % 16, y % 8);
      const int mx = x < 16 ? 15 - x : x - 16, my = y < 8 ? 7 - y : y - 8;
      mirrored.texels[size_t(y * 32 + x)] = a.at(mx, my);
    }
  TexMemory mem;
  host::load_textures(mem, host::pack_textures({host::make_texture(a, 1), host::make_texture(tiled, 1),
                                                host::make_texture(mirrored, 1)}));
  int checked = 0;
  for (fmt::tex_filter_e f : {fmt::tex_filter_e::TexNearest, fmt::tex_filter_e::TexBilinear}) {
    for (int mode = 0; mode < 2; ++mode) {
      const fmt::tex_wrap_e w = mode ? fmt::tex_wrap_e::WrapMirroredRepeat : fmt::tex_wrap_e::WrapRepeat;
      // u_A in steps of 2 LSB (u_B = u_A / 2 + 1/2 exact), two texels either side of 0.
      for (int64_t ua = -kOneU / 8; ua <= kOneU / 8; ua += 2 * 37) {
        for (int64_t va = -kOneU / 4; va <= kOneU / 4; va += 2 * 1031) {
          fmt::tex_req_t r;
          r.sampler.filter = f;
          r.sampler.wrap_u = r.sampler.wrap_v = w;
          r.sampler.tex = 0;
          r.coord.u = ua;
          r.coord.v = va;
          r.coord.lod = 0;
          const uint32_t across = rs_tex_sample(mem, r).rgba;
          r.sampler.tex = mode ? 2 : 1;
          r.sampler.wrap_u = r.sampler.wrap_v = fmt::tex_wrap_e::WrapClampToEdge;  // never reaches an edge
          r.coord.u = ua / 2 + kOneU / 2;
          r.coord.v = va / 2 + kOneU / 2;
          ASSERT_EQ(across, rs_tex_sample(mem, r).rgba) << "u " << ua << " v " << va << " mode " << mode;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

// No seam at a mip transition: the trilinear filter is continuous in lambda.
// Just below an integer k the sample is (255 S_k-1 + S_k) / 256 weighted, at k
// it is level k alone: every channel moves by at most 1/256 of a texel
// difference plus the two roundings, 2 LSB; likewise from k to k + 1/256. The
// MipNearest filters, for contrast, jump at k + 1/2 by a whole level's
// difference (the seam the trilinear filter removes): measured, not bounded.
TEST(TexFilter, NoSeamAtMipTransitions) {
  Rng rng(0x5EB);
  const host::TexLevel a = random_level(rng, 64, 32);
  TexMemory mem;
  host::load_textures(mem, host::pack_textures({host::make_texture(a)}));
  std::uniform_int_distribution<int64_t> u(-2 * kOneU, 2 * kOneU - 1);
  uint32_t worst = 0, jump = 0;
  int checked = 0;
  for (int n = 0; n < 4000; ++n) {
    fmt::tex_req_t r;
    r.sampler.tex = 0;
    r.coord.u = u(rng);
    r.coord.v = u(rng);
    const int64_t k = 1 + int64_t(rng() % 5);  // transitions 1 .. 5 of the 7 levels
    auto at = [&](fmt::tex_filter_e f, int64_t lod) {
      r.sampler.filter = f;
      r.coord.lod = lod;
      return rs_tex_sample(mem, r).rgba;
    };
    const int64_t K = k * 256;
    const uint32_t below = at(fmt::tex_filter_e::TexTrilinear, K - 1), on = at(fmt::tex_filter_e::TexTrilinear, K),
                   above = at(fmt::tex_filter_e::TexTrilinear, K + 1);
    const uint32_t pn0 = at(fmt::tex_filter_e::TexBilinearMipNearest, K + 127),
                   pn1 = at(fmt::tex_filter_e::TexBilinearMipNearest, K + 128);
    for (size_t c = 0; c < 4; ++c) {
      const uint32_t d1 = uint32_t(std::abs(int(chan(below, c)) - int(chan(on, c))));
      const uint32_t d2 = uint32_t(std::abs(int(chan(above, c)) - int(chan(on, c))));
      worst = std::max({worst, d1, d2});
      ASSERT_LE(d1, 2u) << "channel " << c << " at level " << k << ", u " << r.coord.u << " v " << r.coord.v;
      ASSERT_LE(d2, 2u) << "channel " << c << " at level " << k << ", u " << r.coord.u << " v " << r.coord.v;
      jump = std::max(jump, uint32_t(std::abs(int(chan(pn0, c)) - int(chan(pn1, c)))));
      ++checked;
    }
  }
  std::printf("[tex seams] %d channel samples: trilinear moves by at most %u LSB across a level; "
              "bilinear-mip-nearest jumps by up to %u at the half level\n",
              checked, worst, jump);
  EXPECT_GT(jump, 20u);  // the contrast is real: the point-mip filter has the seam
}

// rs_texture's TexModulate: round(t c / 255) exactly, for every pair of
// channels, against exact integer arithmetic (t c / 255 is never a tie: 255
// is odd), and its ends: 255 keeps the other, 0 gives 0.
TEST(TexFilter, ModulateEveryPairIsCorrectlyRounded) {
  for (uint32_t t = 0; t < 256; ++t)
    for (uint32_t c = 0; c < 256; ++c) {
      const uint32_t exact = (2 * t * c + 255) / 510;  // floor(t c / 255 + 1/2)
      ASSERT_EQ(rs_tex_modulate(t, c), exact) << t << " x " << c;
    }
  for (uint32_t c = 0; c < 256; ++c) {
    EXPECT_EQ(rs_tex_modulate(255, c), c);
    EXPECT_EQ(rs_tex_modulate(0, c), 0u);
  }
}

}  // namespace
}  // namespace rs
