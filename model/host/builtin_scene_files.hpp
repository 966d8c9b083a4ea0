// The scene files of scenes/, embedded at build time: model/CMakeLists.txt
// writes builtin_scene_files.cpp (from builtin_scene_files.cpp.in) with each
// file's text as a raw string literal, regenerated when a file changes.
// Read them through builtin_scene_file() (scenes.hpp).
#pragma once

#include <cstddef>

namespace rs::detail {

struct BuiltinSceneFile {
  const char* name;  // the file's name without .json
  const char* text;
};
extern const BuiltinSceneFile kBuiltinSceneFiles[];
extern const std::size_t kBuiltinSceneFileCount;

}  // namespace rs::detail
