// TapStall: the StallPlan's stalls inside the pipeline, on rs_core's
// tap_stall_i: each clock, each stream of the tap list is held back with the
// plan's chance tap_stall (rs_core_stalls lets a beat already offered through,
// so every stream keeps the valid/ready rule). Its own generator, seeded from
// the plan's seed, so the input gaps and colour-write stalls of a seed are
// what they were without it. A plan without tap stalls adds no hook.
#pragma once

#include <cstdint>
#include <random>

#include "clock_hook.hpp"

namespace rs {

class TapStall final : public ClockHook {
 public:
  TapStall(uint32_t seed, double chance) : rng_(seed ^ 0x7A9D5u), chance_(chance) {}

  unsigned phases() const override { return Drive | End; }
  void drive(DrawLoop& d) override;
  void end(DrawLoop& d) override;

 private:
  std::mt19937 rng_;
  std::uniform_real_distribution<double> u_{0.0, 1.0};
  double chance_;
};

}  // namespace rs
