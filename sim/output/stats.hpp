// stats.json and other JSON outputs.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "output/images.hpp"

namespace rs {

// Writes `value` to `path` pretty-printed (`indent` spaces per level) with a
// trailing newline. This is a plain write: all-or-nothing publication is
// OutputDir's job, so write into its staging directory. On failure, a
// partially written file is removed and std::runtime_error names the path
// and the errno text. Strings that are not valid UTF-8 are written with
// U+FFFD in place of the bad bytes rather than failing the whole run.
void write_json(const std::string& path, const nlohmann::json& value, int indent = 2);

// Lets a DiffSummary be put straight into stats.json: `json j = summary;`.
// Found by argument-dependent lookup, as nlohmann_json expects.
void to_json(nlohmann::json& j, const DiffSummary& s);

}  // namespace rs
