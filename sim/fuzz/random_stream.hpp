// Random streams for the fuzzer (rastersim fuzz): several draws, each with a
// random render state, over geometry chosen to be stiff.
//
// A stream is a ClipStream, the host's form (the triangle file's), so that a
// failing one can be written as a triangle file and read back as it was: the
// positions are doubles on the hardware's 2^-CLIP_FRAC_BITS input grid, the
// colours and directions floats. Everything comes from SplitMix64 (whose
// sequence is fixed by its definition), never from the standard library's
// distributions (which are not), so a seed gives the same stream on every
// platform and build.
//
// What a stream may hold:
// * a viewport from 1 x 1 to 4096 wide (a 4096-pixel span) or tall;
// * up to three textures from 1 x 1 to 2048 x 2048 (checkerboards, some with
//   fewer levels than the full pyramid), each draw with its own filter,
//   wraps, LOD bias and clamp (lod_min > lod_max too), affine or perspective,
//   replace or modulate;
// * per draw: every cull mode, every depth function and the test off, depth
//   and colour write masks, attribute masks, every blend factor pair,
//   Gouraud, Phong and toon with a random material;
// * triangles of several kinds (RandomStream::Kind): inside the view, slivers
//   of up to 1:10^4, sub-pixel ones, vertices beyond every clip plane and
//   corner, w near the W plane (2^-12) and behind the eye, coordinates near
//   the input limit of 2^18, rows as wide as the viewport, one-pixel
//   triangles back to back on one pixel, and texture coordinates at the ends
//   of their range [-16, 16).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "host/clip_stream.hpp"

namespace rs::fuzz {

// Which kinds of triangle a stream holds how often (the fuzzer's --profile).
enum class Profile {
  Mixed,    // every kind: most fragments come from triangles inside the view and long rows
  FrontEnd  // mostly small, clipped and rejected triangles: the clipper and setup at their rate
};

// How large the streams are: the fuzzer's --draws, --triangles, --max-side and --profile.
struct StreamShape {
  Profile profile = Profile::Mixed;
  int max_draws = 6;       // 1 .. max_draws draws a stream
  int max_triangles = 48;  // 1 .. max_triangles triangles a draw
  int max_side = 4096;     // the viewport's largest side (the hardware's: 4096)
};

// The stream of `seed`.
ClipStream random_stream(uint64_t seed, const StreamShape& shape = {});

// Stream `index` of the campaign `seed`: its own seed, a fixed function of
// both (so a campaign split into shards, or rerun from one stream, draws the
// same streams).
uint64_t stream_seed(uint64_t campaign_seed, uint64_t index);

// Shard k of n (1 <= k <= n) of a campaign of `streams`: the indices
// i < streams with i mod n = k - 1, in order, given to fn one by one (none
// held in memory: a campaign may have 2^40 streams). The n shards hold every
// index exactly once between them. shard_size() counts them.
void for_each_in_shard(uint64_t streams, uint64_t k, uint64_t n, const std::function<void(uint64_t)>& fn);
uint64_t shard_size(uint64_t streams, uint64_t k, uint64_t n);

}  // namespace rs::fuzz
