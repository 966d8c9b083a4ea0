// rastersim bench's memory figures: the peak resident memory of a render of
// one full-screen triangle, per engine, each engine in a process of its own
// (a process's peak is a high-water mark: one process cannot measure two
// runs apart).
#pragma once

#include <nlohmann/json.hpp>

namespace rs {

// Renders one triangle covering a size x size viewport with each engine
// (`rastersim render --engine rtl|model|both`, this program run again),
// prints each child's peak resident memory and wall time, the ratio of
// `both` to `rtl`, and the checker's most queued beats, and appends an entry
// per engine to out. Returns 0, or 1 if a render failed (its message
// printed).
int bench_memory(int size, nlohmann::json& out);

}  // namespace rs
