// The host's long steps on the terminal (host_progress.hpp).
#include "output/host_progress.hpp"

#include "host/stop.hpp"
#include "output/progress.hpp"

#include <memory>
#include <mutex>
#include <string>

namespace rs {
namespace {

std::mutex mutex;
std::unique_ptr<Progress> line;  // the step shown now, if any
std::string line_what;

void on_host_progress(const char* what, uint64_t done, uint64_t total) {
  const std::lock_guard<std::mutex> lock(mutex);
  // A step starts at 0: a new line (the last one, if unfinished, is ended).
  if (!line || done == 0 || line_what != what) {
    line = std::make_unique<Progress>(what, total, "steps");
    line_what = what;
  }
  line->update(done);
  if (done >= total) line.reset();  // finish() ends the line
}

}  // namespace

void show_host_progress() { host_progress = on_host_progress; }

}  // namespace rs
