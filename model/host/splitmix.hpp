// SplitMix64 (Steele, Lea and Flood, 2014): a tiny seeded generator whose
// sequence is fixed by its definition, unlike the standard library's
// distributions, so procedural content (height fields, reaction-diffusion
// seeds) is the same for a seed on every platform.
#pragma once

#include <cstdint>

namespace rs {

struct SplitMix64 {
  uint64_t state;
  explicit SplitMix64(uint64_t seed) : state(seed) {}
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), the top 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

}  // namespace rs
