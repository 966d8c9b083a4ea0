// The Gray-Scott reaction-diffusion texture (reaction_diffusion.hpp).
#include "host/reaction_diffusion.hpp"

#include "host/splitmix.hpp"
#include "host/stop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace rs::host {

GrayScottParams gray_scott_spots(uint64_t seed, int steps) {
  GrayScottParams p;
  p.feed = 0.0367f;
  p.kill = 0.0649f;
  p.seed = seed;
  p.steps = steps;
  return p;
}

GrayScottParams gray_scott_stripes(uint64_t seed, int steps) {
  GrayScottParams p;
  p.feed = 0.0545f;
  p.kill = 0.062f;
  p.seed = seed;
  p.steps = steps;
  return p;
}

GrayScottParams gray_scott_maze(uint64_t seed, int steps) {
  GrayScottParams p;
  p.feed = 0.029f;
  p.kill = 0.057f;
  p.seed = seed;
  p.steps = steps;
  return p;
}

GrayScottField gray_scott_seed(int w, int h, uint64_t seed) {
  if (w < 1 || h < 1)
    throw std::invalid_argument("gray_scott_seed: grid of " + std::to_string(w) + " x " + std::to_string(h));
  GrayScottField f;
  f.w = w;
  f.h = h;
  f.a.assign(std::size_t(w) * std::size_t(h), 1.0f);
  f.b.assign(std::size_t(w) * std::size_t(h), 0.0f);
  SplitMix64 rng(seed);
  const long patches = std::max(1L, long(w) * long(h) / 400);
  for (long n = 0; n < patches; ++n) {
    const int x0 = int(rng.next() % uint64_t(w)), y0 = int(rng.next() % uint64_t(h));
    const int side = 6 + int(rng.next() % 5);
    for (int dy = 0; dy < side; ++dy)
      for (int dx = 0; dx < side; ++dx) {
        f.A((x0 + dx) % w, (y0 + dy) % h) = 0.5f;
        f.B((x0 + dx) % w, (y0 + dy) % h) = 0.25f;
      }
  }
  return f;
}

void gray_scott_run(GrayScottField& field, const GrayScottParams& p, int steps) {
  const int w = field.w, h = field.h;
  if (w < 1 || h < 1 || field.a.size() != std::size_t(w) * std::size_t(h) || field.b.size() != field.a.size())
    throw std::invalid_argument("gray_scott_run: malformed field");
  // Padded grids with a one-cell border of ghost cells, refreshed from the
  // opposite side before each step: the inner loop is then the same for
  // every cell (no wrap tests, vectorisable), and the torus exact.
  const int s = w + 2;
  const std::size_t cells = std::size_t(s) * std::size_t(h + 2);
  std::vector<float> a(cells), b(cells), a2(cells), b2(cells);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      a[std::size_t(y + 1) * s + std::size_t(x + 1)] = field.A(x, y);
      b[std::size_t(y + 1) * s + std::size_t(x + 1)] = field.B(x, y);
    }
  auto wrap = [&](std::vector<float>& g) {
    for (int y = 1; y <= h; ++y) {
      float* row = &g[std::size_t(y) * s];
      row[0] = row[w];
      row[w + 1] = row[1];
    }
    std::copy_n(&g[std::size_t(h) * s], s, &g[0]);
    std::copy_n(&g[std::size_t(1) * s], s, &g[std::size_t(h + 1) * s]);
  };
  const float da = p.diffusion_a * p.dt, db = p.diffusion_b * p.dt, fdt = p.feed * p.dt,
              kfdt = (p.kill + p.feed) * p.dt, dt = p.dt;
  for (int n = 0; n < steps; ++n) {
    // A step of a 2048 x 2048 grid takes some milliseconds: a stop request
    // is seen at once, and progress shown as it goes.
    throw_if_interrupted();
    report_host_progress("gray_scott", uint64_t(n), uint64_t(steps));
    wrap(a);
    wrap(b);
    for (int y = 1; y <= h; ++y) {
      const float* __restrict au = &a[std::size_t(y - 1) * s];
      const float* __restrict ac = &a[std::size_t(y) * s];
      const float* __restrict ad = &a[std::size_t(y + 1) * s];
      const float* __restrict bu = &b[std::size_t(y - 1) * s];
      const float* __restrict bc = &b[std::size_t(y) * s];
      const float* __restrict bd = &b[std::size_t(y + 1) * s];
      float* __restrict ao = &a2[std::size_t(y) * s];
      float* __restrict bo = &b2[std::size_t(y) * s];
      for (int x = 1; x <= w; ++x) {
        const float la = 0.2f * (ac[x - 1] + ac[x + 1] + au[x] + ad[x]) +
                         0.05f * (au[x - 1] + au[x + 1] + ad[x - 1] + ad[x + 1]) - ac[x];
        const float lb = 0.2f * (bc[x - 1] + bc[x + 1] + bu[x] + bd[x]) +
                         0.05f * (bu[x - 1] + bu[x + 1] + bd[x - 1] + bd[x + 1]) - bc[x];
        const float A = ac[x], B = bc[x], abb = A * B * B * dt;
        ao[x] = A + da * la - abb + fdt * (1.0f - A);
        bo[x] = B + db * lb + abb - kfdt * B;
      }
    }
    a.swap(a2);
    b.swap(b2);
  }
  report_host_progress("gray_scott", uint64_t(steps), uint64_t(steps));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      field.A(x, y) = a[std::size_t(y + 1) * s + std::size_t(x + 1)];
      field.B(x, y) = b[std::size_t(y + 1) * s + std::size_t(x + 1)];
    }
}

std::vector<uint32_t> gray_scott_colours(const GrayScottField& field, uint32_t c0, uint32_t c1) {
  const auto [lo_it, hi_it] = std::minmax_element(field.b.begin(), field.b.end());
  const float lo = field.b.empty() ? 0.0f : *lo_it, hi = field.b.empty() ? 0.0f : *hi_it;
  const float range = hi - lo;
  std::vector<uint32_t> out(field.b.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float t = range > 0.0f ? (field.b[i] - lo) / range : 0.0f;
    uint32_t px = 0;
    for (int c = 0; c < 4; ++c) {
      const float x0 = float((c0 >> (8 * c)) & 0xFFu), x1 = float((c1 >> (8 * c)) & 0xFFu);
      const long v = std::lround(x0 + t * (x1 - x0));
      px |= uint32_t(std::clamp(v, 0L, 255L)) << (8 * c);
    }
    out[i] = px;
  }
  return out;
}

Texture gray_scott_texture(int log2_size, const GrayScottParams& p, uint32_t c0, uint32_t c1, int levels) {
  // What a triangle file's texture line says to make it again (floats as %.9g: each reads back exactly).
  char words[256];
  std::snprintf(words, sizeof words, "gray_scott %d %.9g %.9g %.9g %.9g %.9g %d %llu %08x %08x", log2_size,
                double(p.feed), double(p.kill), double(p.diffusion_a), double(p.diffusion_b), double(p.dt), p.steps,
                (unsigned long long)p.seed, unsigned(c0), unsigned(c1));
  const uint64_t side = log2_size >= 0 && log2_size < 31 ? uint64_t(1) << log2_size : 0,
                 work = side * side * uint64_t(std::max(p.steps, 0));
  if (work > kGrayScottMaxTexelSteps)
    throw TextureError("gray_scott of " + std::to_string(side) + " x " + std::to_string(side) + " texels and " +
                       std::to_string(p.steps) + " steps is " + std::to_string(work) +
                       " texel steps, more than the " + std::to_string(kGrayScottMaxTexelSteps) +
                       " (2^31) a texture may take: fewer steps or a smaller size");
  // The words name every input, so they key a cache of the textures made
  // so far: an animation makes its skins once, not once a frame.
  const std::string key = std::string(words) + " " + std::to_string(levels);
  static std::mutex mutex;
  static std::map<std::string, Texture> made;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (auto it = made.find(key); it != made.end()) return it->second;
  }
  Texture t = procedural_texture(
      log2_size, log2_size,
      [&](int w, int h) {
        GrayScottField f = gray_scott_seed(w, h, p.seed);
        gray_scott_run(f, p, p.steps);
        return gray_scott_colours(f, c0, c1);
      },
      levels);
  t.source = words;
  const size_t full = size_t(log2_size + 1);
  if (t.levels.size() < full) t.source += " levels=" + std::to_string(t.levels.size());
  const std::lock_guard<std::mutex> lock(mutex);
  return made.emplace(key, std::move(t)).first->second;
}

}  // namespace rs::host
