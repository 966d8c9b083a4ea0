// stats.json and other JSON outputs.
#pragma once

#include <filesystem>
#include <functional>
#include <set>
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

// Whether a file in an existing output folder is rastersim's, for
// OutputDir: one of `names` (what such a folder always may hold), or one
// listed in the "files" array of the folder's `manifest` JSON (what the run
// that made the folder wrote besides, e.g. a --wave file put into it). An
// unreadable manifest lists nothing.
std::function<bool(const std::string&)> files_of_earlier_run(const std::filesystem::path& dir,
                                                              const std::string& manifest,
                                                              std::set<std::string> names);

}  // namespace rs
