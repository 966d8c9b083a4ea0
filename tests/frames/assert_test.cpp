// The stream assertions inside rs_core are live in the simulations the frame
// tests and the CLI run, and a firing one ends the run: Verilator prints the
// assertion's message and, with the context's default fatalOnError, aborts
// the process. A frame test in which one fires therefore fails (CTest runs
// each test in its own process and reports it aborted); it does not print
// and go on. Every other frame test passing is the other half: no assertion
// fires on legal traffic, with and without stalls.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>

#include <unistd.h>  // dup2

#include "frames_common.hpp"

namespace rs::test {
namespace {

// The depth unit's beat changes while the stalled colour write holds it off.
void draw_with_upset_beat(const Input& in) {
  dup2(STDERR_FILENO, STDOUT_FILENO);  // Verilator prints on stdout; a death test reads stderr
  CoreSim sim(in.cfg);
  sim.clear();
  sim.force_stall(true);
  sim.upset_waiting_pass_beat();
  try {
    sim.draw(in.tris);
  } catch (const WatchdogError& e) {
    std::fprintf(stderr, "no assertion fired; the watchdog ended the run: %s\n", e.what());
    std::exit(1);
  }
  std::fprintf(stderr, "no assertion fired; the draw finished\n");
  std::exit(1);
}

TEST(FramesAssertions, BrokenHandshakeInTheCoreAbortsTheRun) {
  const Input in = scene_input("sphere", 160, 120);
  EXPECT_EXIT(draw_with_upset_beat(in), ::testing::KilledBySignal(SIGABRT),
              "Assertion failed in rs_core\\.rs_core\\.u_check_pass: data changed while its beat waited for ready");
}

}  // namespace
}  // namespace rs::test
