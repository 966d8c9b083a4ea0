#include "output/progress.hpp"

#include <cstdio>
#include <unistd.h>
#include <utility>

namespace rs {

namespace {

// At most five lines a second: fast enough to look live, slow enough that
// terminal output never costs simulation time.
constexpr auto kInterval = std::chrono::milliseconds(200);

// "1.2 M", "950 ", "3.4 G": an SI-prefixed rate, short enough for one line.
std::string si(double v) {
  const char* prefix = "";
  for (const char* p : {"k", "M", "G", "T"}) {
    if (v < 1000.0) break;
    v /= 1000.0;
    prefix = p;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, *prefix ? "%.1f %s" : "%.0f %s", v, prefix);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, uint64_t total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(::isatty(STDERR_FILENO) == 1),
      start_(Clock::now()),
      last_print_(start_) {}

Progress::~Progress() { finish(); }

std::string Progress::format_line(const std::string& label, uint64_t done, uint64_t total,
                                  const std::string& unit, double rate, const std::string& rate_unit,
                                  double seconds_left) {
  // Built by appending, which is also what keeps GCC 12's false -Wrestrict
  // warning for chained operator+ on strings away.
  std::string line = "[";
  line += label;
  line += "] ";
  line += std::to_string(done);
  if (total != 0) {
    line += '/';
    line += std::to_string(total);
  }
  line += ' ';
  line += unit;
  if (total != 0) {
    // Clamped: a caller whose estimate of the total was low should not see
    // 130%.
    const uint64_t pct = done >= total ? 100 : uint64_t(double(done) * 100.0 / double(total));
    line += "  ";
    line += std::to_string(pct);
    line += '%';
  }
  if (rate >= 0.0) {
    line += "  ";
    line += si(rate);
    line += rate_unit;
    line += "/s";
  }
  if (seconds_left >= 0.0) {
    // "42 s left", "3:07 left", "1:02:03 left"
    const uint64_t t = uint64_t(seconds_left + 0.5);
    char buf[48];
    if (t < 60)
      std::snprintf(buf, sizeof buf, "  %llu s left", (unsigned long long)t);
    else if (t < 3600)
      std::snprintf(buf, sizeof buf, "  %llu:%02llu left", (unsigned long long)(t / 60), (unsigned long long)(t % 60));
    else
      std::snprintf(buf, sizeof buf, "  %llu:%02llu:%02llu left", (unsigned long long)(t / 3600),
                    (unsigned long long)(t / 60 % 60), (unsigned long long)(t % 60));
    line += buf;
  }
  return line;
}

void Progress::set_label(std::string label) { label_ = std::move(label); }

void Progress::note(const std::string& line) {
  if (enabled_ && printed_ && !finished_) {
    std::fprintf(stderr, "\r%-*s\r%s\n", int(last_len_), "", line.c_str());
    last_len_ = 0;
    print();
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void Progress::update(uint64_t done, uint64_t cycles) {
  if (!enabled_ || finished_) return;
  done_ = done;
  cycles_ = cycles;
  const Clock::time_point now = Clock::now();
  if (now - last_print_ < kInterval) return;
  last_print_ = now;
  print();
}

void Progress::print() {
  const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  const bool by_cycles = cycles_ != 0;
  const double count = double(by_cycles ? cycles_ : done_);
  const double rate = seconds > 0.0 ? count / seconds : -1.0;
  // Time left, from the pace so far, once something is done and something is left.
  const double left = total_ != 0 && done_ > 0 && done_ < total_
                          ? seconds * double(total_ - done_) / double(done_)
                          : -1.0;
  std::string line = format_line(label_, done_, total_, unit_, rate, by_cycles ? "cycles" : unit_, left);
  const size_t len = line.size();
  if (len < last_len_) line.append(last_len_ - len, ' ');
  last_len_ = len;
  std::fprintf(stderr, "\r%s", line.c_str());
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_ || !printed_) return;
  print();
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace rs
