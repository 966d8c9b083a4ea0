// TapStall (tap_stall.hpp): tap_stall_i, clock by clock.
#include "harness/tap_stall.hpp"

#include "Vrs_core.h"
#include "core_sim.hpp"

namespace rs {

// A bit a tap, from the one list rs_pkg's NUM_TAPS and fmt::NUM_TAPS both come from.
static_assert(fmt::NUM_TAPS <= 32 && fmt::NUM_TAPS <= int(8 * sizeof(Vrs_core::tap_stall_i)),
              "tap_stall_i holds a bit per tap");

void TapStall::drive(DrawLoop& d) {
  uint32_t bits = 0;
  for (int k = 0; k < fmt::NUM_TAPS; ++k)
    if (u_(rng_) < chance_) bits |= 1u << k;
  d.core.tap_stall_i = bits;
}

void TapStall::end(DrawLoop& d) { d.core.tap_stall_i = 0; }

}  // namespace rs
