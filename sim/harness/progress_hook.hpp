// ProgressHook: calls a draw's progress callback every 65536 clocks with
// the fragments drawn so far (CoreSim::draw's progress argument).
#pragma once

#include <cstdint>
#include <functional>

#include "clock_hook.hpp"
#include "core_sim.hpp"

namespace rs {

class ProgressHook final : public ClockHook {
 public:
  explicit ProgressHook(const std::function<void(uint64_t)>& report) : report_(report) {}

  unsigned phases() const override { return Clocked; }
  void clocked(DrawLoop& d) override {
    if ((d.sim.cycle() & 0xFFFF) == 0) report_(d.sim.counts().fragments);
  }

 private:
  const std::function<void(uint64_t)>& report_;
};

}  // namespace rs
