// WriteStall: back-pressure on rs_core's colour write (wr_stall_i): the
// StallPlan's random stalls, its freeze (held off for good from freeze_after
// clocks into the draw on, the fault that the watchdog must end) and
// CoreSim::force_stall. A draw with none of them is not stalled, and costs
// no call per clock: the write is let through once as the draw begins.
#pragma once

#include <cstdint>

#include "clock_hook.hpp"
#include "harness/stall_dice.hpp"

namespace rs {

class WriteStall final : public ClockHook {
 public:
  // output_stall: the chance per clock of holding the write off; force: as the draw begins.
  WriteStall(StallDice& dice, double output_stall, uint64_t freeze_after, bool force)
      : dice_(dice), output_stall_(output_stall), freeze_after_(freeze_after), force_(force) {}

  unsigned phases() const override {
    return force_ || output_stall_ > 0 || freeze_after_ != UINT64_MAX ? Drive | End : Begin;
  }
  void begin(DrawLoop& d) override;
  void drive(DrawLoop& d) override;
  void end(DrawLoop& d) override;

 private:
  StallDice& dice_;
  double output_stall_;
  uint64_t freeze_after_;
  bool force_;
};

}  // namespace rs
