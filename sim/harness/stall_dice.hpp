// StallDice: the random source of a draw's StallPlan, shared by the
// stimulus (input gaps) and the colour write's stalls. One generator for
// both, drawn in the order of the hooks (the stimulus first), so that a
// seed gives the same stalls as it always has.
#pragma once

#include <cstdint>
#include <random>

namespace rs {

class StallDice {
 public:
  explicit StallDice(uint32_t seed) : rng_(seed) {}
  // A uniform draw in [0, 1).
  double roll() { return u_(rng_); }

 private:
  std::mt19937 rng_;
  std::uniform_real_distribution<double> u_{0.0, 1.0};
};

}  // namespace rs
