// A one-line progress display for long simulation runs.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace rs {

// Rewrites a status line on stderr such as
//   [rtl] 12345/67890 fragments  18%  1.2 Mcycles/s  42 s left
// It stays silent when stderr is not a terminal (logs and CI output should
// not fill with carriage returns) and prints at most five times a second, so
// update() can be called from a hot loop: when nothing is due it is a clock
// read and a compare. Runs shorter than 0.2 s print nothing at all.
class Progress {
 public:
  // `total` is the count done counts up to (0 if unknown: no percentage);
  // `unit` names what is counted.
  Progress(std::string label, uint64_t total, std::string unit = "fragments");
  ~Progress();  // finish()

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Reports `done` units finished. With `cycles` (simulated clock cycles so
  // far) the rate shown is cycles/s, the figure that compares simulator
  // speed across scenes; without it, units/s.
  void update(uint64_t done, uint64_t cycles = 0);

  // Names what is being run now (a sweep's point), from the next line on.
  void set_label(std::string label);

  // Prints a line of its own on stderr (a finished point's figures) above
  // the status line, which is then redrawn; on a non-terminal, just the line.
  void note(const std::string& line);

  // Prints the final state and ends the line, if anything was printed.
  // Later updates are ignored. Called by the destructor.
  void finish();

  bool enabled() const { return enabled_; }

  // The status text for the given state, without the leading '\r'.
  // `rate` is per second, in `rate_unit`s; negative leaves the rate out, as
  // a negative `seconds_left` leaves out the time left.
  static std::string format_line(const std::string& label, uint64_t done, uint64_t total,
                                 const std::string& unit, double rate, const std::string& rate_unit,
                                 double seconds_left = -1.0);

 private:
  using Clock = std::chrono::steady_clock;

  void print();

  std::string label_;
  std::string unit_;
  uint64_t total_;
  bool enabled_;
  bool finished_ = false;
  bool printed_ = false;
  uint64_t done_ = 0;
  uint64_t cycles_ = 0;
  size_t last_len_ = 0;  // to blank out the tail of a longer previous line
  Clock::time_point start_;
  Clock::time_point last_print_;
};

}  // namespace rs
