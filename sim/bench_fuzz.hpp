// rastersim bench's fuzzer figures: the rate of a campaign (`rastersim fuzz`), and of the
// model alone on the same streams.
#pragma once

#include <nlohmann/json.hpp>

namespace rs {

// Runs the first `streams` streams of the mixed campaign of seed 1 and the first `streams` / 4
// (at least one) of the front-end one (the CI's campaigns' shapes), each with its stall plan,
// as `rastersim fuzz` does: the RTL checked against the model at every stream boundary. Prints
// the triangles and fragments a second of the whole check, and of the model alone (ModelCore
// drawing each stream, no RTL), and appends an entry per profile to out. Returns 0, or 1 if a
// stream failed (its failure printed).
int bench_fuzz(int streams, nlohmann::json& out);

}  // namespace rs
