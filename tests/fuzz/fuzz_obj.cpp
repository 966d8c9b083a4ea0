// Fuzz target: the OBJ loader (PolygonMesh through tinyobjloader). (A mesh's
// way into a draw is fuzzed by fuzz_scene_file, with m.obj.)
//
// Guard (fuzz_common.hpp): an mtllib line holds no '/', so that tinyobjloader
// reads material files only from the private folder (it would read any path,
// /dev/zero included, for ever).
#include "fuzz_common.hpp"

#include "host/polygon_mesh.hpp"

namespace {

// Whether some line (tinyobjloader ends lines at '\n' or '\r') names a
// material library with a '/' in it.
bool reads_elsewhere(std::string_view text) {
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find_first_of("\r\n", at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    if (line.find("mtllib") != std::string_view::npos && line.find('/') != std::string_view::npos) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (reads_elsewhere(text)) return -1;
  const std::string path = rs::fuzz::write_file("in.obj", text);
  rs::PolygonMesh mesh;
  try {
    mesh.Load(path);
  } catch (const rs::MeshError&) {
    return 0;  // refused with a message
  }
  return 0;
}
