// One stream of the fuzzer through the RTL and the model, compared at every
// stream boundary (StageChecker) and frame for frame; and the shrinker that
// reduces a failing stream to a small one that still fails.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core_sim.hpp"
#include "host/clip_stream.hpp"

namespace rs::fuzz {

// Alters what the checker's model takes (the fuzzer's --self-check: a
// deliberate difference between the model and the RTL, which the fuzzer must
// find and shrink). Empty: the model takes the RTL's input as it is.
using ModelInput = std::function<fmt::clip_beat_t(const fmt::clip_beat_t&)>;

struct Outcome {
  // Empty if RTL and model agreed on every beat of every stream and on the
  // frame; else what differed first (the stream, the beat, the triangle),
  // or the assertion or watchdog that stopped the RTL.
  std::optional<std::string> failure;
  uint64_t triangles = 0;  // into the core
  uint64_t fragments = 0;  // out of the span interpolator
  uint64_t cycles = 0;     // the draw's, the texture load and the clear not counted
  uint64_t beats = 0;      // beats compared with the model's
};

// Runs `s` with `stalls` on the core's input and colour write, on a core
// built for it. Throws InputRangeError (to_hardware()) for a stream the
// hardware cannot take.
Outcome run_stream(const ClipStream& s, const StallPlan& stalls, const ModelInput& model_input = {});

// The same on one core for many streams, restarted for each (CoreSim::restart):
// building the verilated model costs more than a small stream's run.
class StreamRunner {
 public:
  Outcome run(const ClipStream& s, const StallPlan& stalls, const ModelInput& model_input = {});

 private:
  std::unique_ptr<CoreSim> sim_;
};

// Stream i's stalls, from its seed: a third without, the rest with random input gaps and
// colour-write back-pressure, half of those with stalls on every stream inside the pipeline too.
StallPlan stream_stalls(uint64_t seed);

// The self-check's deliberate difference: every triangle of a blending draw
// whose first vertex has x > 0 reaches the model with that vertex's red one
// step of its vertex format higher.
ModelInput self_check_mutation();

// What the shrinker did, for its report.
struct ShrinkLog {
  size_t runs = 0;                 // streams tried
  size_t draws_before = 0, draws_after = 0;
  size_t triangles_before = 0, triangles_after = 0;
};

// Reduces `s`, for which fails(s) holds, to a smaller stream for which it
// still holds: drops draws, then triangles (halves, quarters, ... one at a
// time), then sets each draw's state to its defaults field by field, then
// each vertex's values to the defaults and its position to fewer bits, and
// drops the textures no draw uses; each step kept only if the stream still
// fails, repeated until nothing changes. `progress` is told of each kept step.
ClipStream shrink(ClipStream s, const std::function<bool(const ClipStream&)>& fails, ShrinkLog& log,
                  const std::function<void(const std::string&)>& progress = {});

}  // namespace rs::fuzz
