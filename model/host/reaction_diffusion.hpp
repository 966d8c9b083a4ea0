// Reaction-diffusion textures on the host (SEED section 10): the two-species
// Gray-Scott system, as in Karl Sims' reaction-diffusion tutorial, on a
// periodic grid, so the texture tiles.
//
// Species A (the feed) and B (the pattern), each cell per step:
//   A' = A + (Da ∇²A − A B² + f (1 − A)) Δt
//   B' = B + (Db ∇²B + A B² − (k + f) B) Δt
// f: the feed rate, k: the kill rate. ∇² is the 3 x 3 stencil of weight −1 at
// the centre, 0.2 at the four edge neighbours and 0.05 at the four corners,
// wrapped at the borders (a torus). Start: A = 1, B = 0, with Pearson's
// perturbation A = 0.5, B = 0.25 in square patches placed by the seed
// (SplitMix64: the same texture for a seed on every platform, and run to
// run: the arithmetic is single precision in a fixed order). With Sims' Da = 1, Db = 0.5, Δt = 1 the explicit scheme is
// stable; f and k pick the pattern (gray_scott_spots, _stripes, _maze).
//
// The texture maps B to a colour ramp: t = (B − min B) / (max B − min B) over
// the grid, each RGBA8 channel c0 + t (c1 − c0) rounded, c0 where B is low.
#pragma once

#include "host/texture.hpp"

#include <cstdint>
#include <vector>

namespace rs::host {

struct GrayScottParams {
  float feed = 0.0545f;       // f
  float kill = 0.062f;        // k
  float diffusion_a = 1.0f;   // Da
  float diffusion_b = 0.5f;   // Db
  float dt = 1.0f;            // Δt
  int steps = 4000;
  uint64_t seed = 1;
};

// Parameter sets of Sims' tutorial: spots that divide (f 0.0367, k 0.0649),
// coral-like stripes (f 0.0545, k 0.062) and a maze of worms (f 0.029,
// k 0.057), all with Da 1, Db 0.5, Δt 1.
GrayScottParams gray_scott_spots(uint64_t seed = 1, int steps = 4000);
GrayScottParams gray_scott_stripes(uint64_t seed = 1, int steps = 4000);
GrayScottParams gray_scott_maze(uint64_t seed = 1, int steps = 4000);

// The concentrations, row-major w x h.
struct GrayScottField {
  int w = 0, h = 0;
  std::vector<float> a, b;
  float& A(int x, int y) { return a[std::size_t(y) * std::size_t(w) + std::size_t(x)]; }
  float& B(int x, int y) { return b[std::size_t(y) * std::size_t(w) + std::size_t(x)]; }
};

// The start: A = 1, B = 0, and A = 0.5, B = 0.25 in about w h / 400 patches
// of 6 to 10 cells square (at least one), placed from the seed, wrapping at
// the borders. (Smaller patches of B = 1 die out: B diffuses away faster
// than it grows.)
GrayScottField gray_scott_seed(int w, int h, uint64_t seed);
// `steps` steps of the system above on the periodic grid (w, h >= 1). A stop
// request (host/stop.hpp) throws Interrupted between two steps; the steps
// done are reported to host_progress.
void gray_scott_run(GrayScottField& field, const GrayScottParams& p, int steps);
// The colour ramp over B (above), row-major RGBA8.
std::vector<uint32_t> gray_scott_colours(const GrayScottField& field, uint32_t c0, uint32_t c1);

// The most work one texture may take, in texel steps (texels x steps): 2^31,
// e.g. 512 x 512 texels for 8192 steps, 1024 x 1024 for 2048 or 2048 x 2048
// for 512, about 2.6 s of one core (1.2 ns a texel step, docs/files.md). A texture
// asking for more is refused before any step is run, so that a file cannot
// hold the host for hours.
inline constexpr uint64_t kGrayScottMaxTexelSteps = uint64_t(1) << 31;

// A 2^log2_size square texture: seed from p.seed, p.steps steps, the ramp
// from c0 to c1; `levels` as make_texture. Its source is the triangle
// file's "gray_scott ..." words that make it again. Made once per process
// for given inputs (a cache keyed by those words): the frames of an
// animation share their skins. Refuses (TextureError) more than
// kGrayScottMaxTexelSteps of work.
Texture gray_scott_texture(int log2_size, const GrayScottParams& p, uint32_t c0, uint32_t c1, int levels = 0);

}  // namespace rs::host
