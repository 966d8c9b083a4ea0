// Watchdog (watchdog.hpp): the check after every edge of a draw.
#include "harness/watchdog.hpp"

#include <string>

#include "core_sim.hpp"

namespace rs {

void Watchdog::clocked(DrawLoop& d) {
  if (d.sim.cycle() - d.sim.last_activity() > CoreSim::WATCHDOG_CYCLES) [[unlikely]]
    fire(d);
}

// Apart from the check, so that the check of every clock stays a few instructions.
void Watchdog::fire(const DrawLoop& d) {
  const uint64_t cycle = d.sim.cycle();
  throw WatchdogError("watchdog: no stream moved for " + std::to_string(CoreSim::WATCHDOG_CYCLES) + " cycles (cycle " +
                          std::to_string(cycle) + ", " + std::to_string(d.taken) + " of " +
                          std::to_string(d.beats.size()) + " triangles taken)",
                      cycle);
}

}  // namespace rs
