// FaultInjection: upsets the RTL on purpose, to show that the checks catch it.
//
// * The StallPlan's fault (--fault-span TRI:Y): in the clock in which the
//   first fragment of triangle fault_tri on row fault_y that has another after
//   it in its span leaves rs_interp, it raises rs_core's fault_i.interp_red, which
//   flips one bit of the interpolator's red register at that edge (rs_interp:
//   an upset in one flop), so that the next pixel and the rest of the span
//   come out wrong. Where it struck (the next pixel's x) goes to
//   CoreSim::fault_upset_x. It watches rs_core's streams by their names
//   (interp_valid, interp_ready, interp_beat, fifo_ready), not rs_interp's
//   insides.
// * CoreSim::upset_waiting_pass_beat: in the first clock in which the depth
//   unit's beat waits on the colour write, it raises fault_i.pass_beat, which
//   flips one bit of that beat (red's LSB, in rs_depth's output register) at
//   that edge, once: a beat that changes while it waits, which rs_core's
//   check of that stream must catch.
// Both use the port fault_i (fault_t of rs_formats.def), each bit for one
// clock; neither reads or writes a unit's insides.
#pragma once

#include <cstdint>
#include <optional>

#include "clock_hook.hpp"
#include "rs_formats.hpp"

namespace rs {

struct StallPlan;

class FaultInjection final : public ClockHook {
 public:
  // upset_pass: CoreSim's request, cleared once done. upset_x: CoreSim's
  // record of where the StallPlan's fault struck, reset here.
  FaultInjection(const StallPlan& plan, bool& upset_pass, std::optional<uint64_t>& upset_x);
  ~FaultInjection() override;

  // Whether there is anything to inject in this draw.
  bool armed() const { return tri_.has_value() || upset_pass_; }

  unsigned phases() const override { return Settled | Clocked; }
  void settled(DrawLoop& d) override;
  void clocked(DrawLoop& d) override;

 private:
  std::optional<uint64_t> tri_;
  uint64_t y_;
  bool& upset_pass_;
  std::optional<uint64_t>& upset_x_;
  Vrs_core* raised_ = nullptr;  // the core whose fault_i is raised, until its edge is done

  void raise(Vrs_core& core, const fmt::fault_t& f);
};

}  // namespace rs
