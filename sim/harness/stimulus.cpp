// Stimulus (stimulus.hpp): the input stream onto tri_valid_i / tri_i.
#include "harness/stimulus.hpp"

#include "Vrs_core.h"
#include "harness/ports.hpp"

namespace rs {

// This clock's offer: gaps come only between beats.
void Stimulus::drive(DrawLoop& d) {
  if (!offer_) offer_ = d.taken < d.beats.size() && !(input_gap_ > 0 && dice_.roll() < input_gap_);
  d.core.tri_valid_i = offer_;
  if (offer_ && driven_ != d.taken) {
    port::put(d.core.tri_i, d.beats[d.taken]);
    driven_ = d.taken;
  }
}

// Taken in this clock's edge: the next beat is offered from the next clock on.
void Stimulus::settled(DrawLoop& d) {
  if (offer_ && d.core.tri_ready_o) {
    ++d.taken;
    offer_ = false;
  }
}

void Stimulus::end(DrawLoop& d) { d.core.tri_valid_i = 0; }

}  // namespace rs
