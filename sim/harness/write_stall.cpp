// WriteStall (write_stall.hpp): wr_stall_i, clock by clock.
#include "harness/write_stall.hpp"

#include "Vrs_core.h"
#include "core_sim.hpp"

namespace rs {

// A forced or frozen write draws no random number (the dice stay as they were).
void WriteStall::drive(DrawLoop& d) {
  d.core.wr_stall_i = force_ || d.sim.cycle() - d.start >= freeze_after_ ||
                      (output_stall_ > 0 && dice_.roll() < output_stall_);
}

void WriteStall::begin(DrawLoop& d) { d.core.wr_stall_i = 0; }

void WriteStall::end(DrawLoop& d) { d.core.wr_stall_i = 0; }

}  // namespace rs
