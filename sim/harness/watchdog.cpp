// Watchdog (watchdog.hpp): the check after every edge of a draw.
#include "harness/watchdog.hpp"

#include <string>

#include "core_sim.hpp"

namespace rs {

void Watchdog::clocked(DrawLoop& d) {
  const uint64_t cycle = d.sim.cycle();
  if (cycle - d.sim.last_activity() <= CoreSim::WATCHDOG_CYCLES) return;
  throw WatchdogError("watchdog: no stream moved for " + std::to_string(CoreSim::WATCHDOG_CYCLES) + " cycles (cycle " +
                          std::to_string(cycle) + ", " + std::to_string(d.taken) + " of " +
                          std::to_string(d.beats.size()) + " triangles taken)",
                      cycle);
}

}  // namespace rs
