// What a long host step looks at: the request to stop the run (SIGINT,
// SIGTERM or SIGHUP) and where to report its progress.
//
// The command-line program's handler (sim/interrupt.hpp) only records the
// signal here; every loop that can take more than a moment, on the host side
// (texture synthesis, image reading, tessellation, the ideal renderer) as on
// the simulation side, looks at the record and throws Interrupted. The
// exception unwinds like any failure, so that whatever the run staged is
// removed by its destructors. Code that turns failures into messages
// (std::exception caught and re-thrown with a file or key) lets Interrupted
// through: a stop is not an error of the input.
#pragma once

#include <csignal>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rs {

// The signal that asked the run to stop, 0 while none has.
inline volatile std::sig_atomic_t stop_signal = 0;

struct Interrupted : std::runtime_error {
  int signal;
  explicit Interrupted(int s) : std::runtime_error("stopped by signal " + std::to_string(s)), signal(s) {}
};

inline bool stop_requested() { return stop_signal != 0; }

inline void throw_if_interrupted() {
  if (stop_signal != 0) throw Interrupted(int(stop_signal));
}

// The progress of a long host step, for a display: `what` is being made
// (a name such as "gray_scott"), `done` of `total` units. Set by the program
// (the command line shows it on a terminal); nothing by default, and then a
// report costs a test of a pointer.
using HostProgressHook = void (*)(const char* what, uint64_t done, uint64_t total);
inline HostProgressHook host_progress = nullptr;

inline void report_host_progress(const char* what, uint64_t done, uint64_t total) {
  if (host_progress) host_progress(what, done, total);
}

}  // namespace rs
