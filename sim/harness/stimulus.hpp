// Stimulus: feeds a draw's input stream to rs_core's triangle port, one beat
// at a time (valid/ready: a beat offered stays offered until taken), with
// the StallPlan's random gaps between beats.
#pragma once

#include <cstddef>
#include <cstdint>

#include "clock_hook.hpp"
#include "harness/stall_dice.hpp"

namespace rs {

class Stimulus final : public ClockHook {
 public:
  // input_gap: the chance per clock of a gap before the next beat is offered.
  Stimulus(StallDice& dice, double input_gap) : dice_(dice), input_gap_(input_gap) {}

  unsigned phases() const override { return Drive | Settled | End; }
  void drive(DrawLoop& d) override;
  void settled(DrawLoop& d) override;
  void end(DrawLoop& d) override;

 private:
  StallDice& dice_;
  double input_gap_;
  size_t driven_ = SIZE_MAX;  // the beat on tri_i (packing it is not free)
  bool offer_ = false;        // a beat offered stays offered until taken
};

}  // namespace rs
