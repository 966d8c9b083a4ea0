// Fuzz target: the OBJ loader (PolygonMesh through tinyobjloader). (A mesh's
// way into a draw is fuzzed by fuzz_scene_file, with m.obj.)
//
// No guard: the loader reads the file through the bounded input reader and
// never opens what an mtllib line names.
#include "fuzz_common.hpp"

#include "host/polygon_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = rs::fuzz::write_file("in.obj", text);
  rs::PolygonMesh mesh;
  try {
    mesh.Load(path);
  } catch (const rs::MeshError&) {
    return 0;  // refused with a message
  }
  return 0;
}
