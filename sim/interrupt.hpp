// Stopping a run cleanly on SIGINT, SIGTERM or SIGHUP.
//
// A signal handler may do almost nothing safely, so it only records the
// signal (in stop_signal, host/stop.hpp); the loops that take time (every
// simulated clock, every triangle of the model, the host's texture synthesis,
// image reading, tessellation, ideal renderer and the reports' sweeps) look
// at the record and throw Interrupted. The exception unwinds like any
// failure: the staging folder and files of the outputs are removed by their
// destructors, and the program then ends by the same signal (so a shell sees
// 130 for Ctrl-C, 143 for SIGTERM). A second signal more than a
// second after the first ends the program at once (a second within the
// second is taken as the same request: `timeout` and a terminal send one
// signal both to the process and to its process group).
#pragma once

#include "output/output_dir.hpp"  // remove_staging_now

#include <csignal>
#include <ctime>

#include <unistd.h>

#include "host/stop.hpp"

namespace rs {

namespace detail {
inline volatile std::sig_atomic_t stop_seconds = 0;  // CLOCK_MONOTONIC seconds of the first signal
inline void record_stop_signal(int sig) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe, as are _exit and the assignments
  if (stop_signal == 0) {
    stop_signal = sig;
    stop_seconds = std::sig_atomic_t(now.tv_sec);
  } else if (now.tv_sec > stop_seconds + 1) {
    // The run did not stop in time (a step that does not look at the
    // record, or one that hangs), so it ends here, but first its staging
    // folders and files go: remove_staging_now uses system calls alone,
    // and publishing holds these signals off, so nothing is half published.
    remove_staging_now();
    _exit(128 + sig);
  }
}
}  // namespace detail

// Installs the handler for SIGINT, SIGTERM and SIGHUP, except where the
// signal is ignored already (nohup, a shell's background job): that stays so.
inline void install_stop_handlers() {
  for (int s : {SIGINT, SIGTERM, SIGHUP})
    if (std::signal(s, detail::record_stop_signal) == SIG_IGN) std::signal(s, SIG_IGN);
}

// After an Interrupted has unwound: ends the program by that signal.
[[noreturn]] inline void die_by_signal(int sig) {
  std::signal(sig, SIG_DFL);
  std::raise(sig);
  std::_Exit(128 + sig);
}

}  // namespace rs
