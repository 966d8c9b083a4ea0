// The stream assertions inside rs_core are live in the simulations the frame
// tests and the CLI run, and a firing one ends the run: Verilator prints the
// assertion's message and CoreSim throws AssertionError at the clock edge
// where it fired, so a frame test in which one fires fails, and rastersim
// ends with its own exit code and its outputs in order (it does not print
// and go on, nor abort). Every other frame test passing is the other half: no
// assertion fires on legal traffic, with and without stalls.
#include <gtest/gtest.h>

#include <string>

#include "frames_common.hpp"

namespace rs::test {
namespace {

TEST(FramesAssertions, BrokenHandshakeInTheCoreEndsTheRun) {
  const Input in = scene_input("sphere", 160, 120);
  CoreSim sim(in.cfg);
  sim.clear();
  sim.force_stall(true);  // the colour write holds the depth unit's beat waiting ...
  sim.upset_waiting_pass_beat();  // ... and the beat changes while it waits
  ::testing::internal::CaptureStdout();  // Verilator prints the assertion's message on stdout
  uint64_t fired_at = 0;
  try {
    sim.draw(in.beats);
    ADD_FAILURE() << "no assertion fired; the draw finished";
  } catch (const AssertionError& e) {
    fired_at = e.cycle;
  } catch (const WatchdogError& e) {
    ADD_FAILURE() << "no assertion fired; the watchdog ended the run: " << e.what();
  }
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_GT(fired_at, 0u);
  EXPECT_LT(fired_at, CoreSim::WATCHDOG_CYCLES) << "it fires when the beat changes, long before the watchdog";
  EXPECT_NE(out.find("Assertion failed in rs_core.rs_core.u_taps.u_check_pass: data changed while its beat waited for ready"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace rs::test
