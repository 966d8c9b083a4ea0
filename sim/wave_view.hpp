// GTKWave save files for the traces rastersim writes: the span interpolator
// (rs_interp, the lecture's Z-interpolation hardware) with one row per
// attribute by the name the attribute table gives it, plane values shown as
// signed fixed point in output LSBs, and for a --wave-span trace the view
// zoomed on the span with markers at its first and last fragment.
//
// The signal list is read from the trace itself (packed structs are traced
// field by field, Verilator's --trace-structs), so the save file names only
// signals the trace has.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rs {

// Every variable of an FST file, full hierarchical name as GTKWave spells it
// (scope.scope.name[msb:lsb]), in the file's order. Throws
// std::runtime_error naming the file if it cannot be read.
std::vector<std::string> fst_signal_names(const std::string& fst_path);

// Start and end time of an FST file.
std::pair<uint64_t, uint64_t> fst_time_range(const std::string& fst_path);

struct WaveView {
  std::string dump_file;                  // the trace the save file opens
  uint64_t t_start = 0, t_end = 0;        // the time range to show
  std::optional<uint64_t> first_fragment;  // marker A (time)
  std::optional<uint64_t> last_fragment;   // marker B (time)
};

// The save file's text for a trace holding `signals` (fst_signal_names).
std::string span_save_file(const std::vector<std::string>& signals, const WaveView& view);

// The time at which a trace shows the beat of `cycle` (CoreSim traces a
// clock as 10 time units: the beat's values at 10 cycle + 5, before the
// rising edge that takes it).
constexpr uint64_t wave_time_of_cycle(uint64_t cycle) { return 10 * cycle + 5; }

}  // namespace rs
