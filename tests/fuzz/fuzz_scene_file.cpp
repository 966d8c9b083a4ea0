// Fuzz target: the scene loader (load_scene_file), then what a render does
// with a scene that loads: instantiate it (textures made or read, meshes read,
// surfaces tessellated) and draw it into a small viewport's clip stream.
//
// Guards (fuzz_common.hpp), on the loaded SceneDesc, before instantiate:
// - texture and mesh files name a file of the private folder (no '/': t.ppm,
//   m.obj), not one elsewhere on the machine;
// - Gray-Scott textures within kGrayScottBudget (the loader takes up to 2^31
//   texel steps: seconds an input);
// - the surfaces' grids within kGridBudget vertices in all (the loader takes
//   up to 2^22 triangles, refusing more up front: seconds and gigabytes).
// Both work guards only keep each input to milliseconds.
#include "fuzz_common.hpp"

#include "host/scene_file.hpp"

#include <algorithm>

namespace {

// Grid vertices, over every object, a fuzz input may ask for.
constexpr double kGridBudget = 1 << 16;
constexpr int kWidth = 40, kHeight = 30;

bool plain_name(const std::string& file) { return file.find('/') == std::string::npos; }

bool too_much(const rs::SceneDesc& d) {
  for (const rs::TextureDesc& t : d.textures) {
    if (t.kind == rs::TextureDesc::Kind::File && !plain_name(t.file)) return true;
    if (t.kind == rs::TextureDesc::Kind::GrayScott) {
      const double cells = double(1ll << std::clamp(2 * t.gray_scott.log2_size, 0, 62));
      if (cells * double(t.gray_scott.steps) > rs::fuzz::kGrayScottBudget) return true;
    }
  }
  double vertices = 0.0;
  for (const rs::ObjectDesc& o : d.objects) {
    using K = rs::GeometryDesc::Kind;
    if (o.geometry.kind == K::Mesh) {
      if (!plain_name(o.geometry.mesh.file)) return true;
      continue;
    }
    const double n = o.tessellation_auto ? double(d.auto_tessellation.max) : double(o.tessellation[0]);
    const double m = o.tessellation_auto ? double(d.auto_tessellation.max) : double(o.tessellation[1]);
    vertices += (n + 1.0) * (m + 1.0);
  }
  return vertices > kGridBudget;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rs::fuzz::put_named_files();
  const std::string path = rs::fuzz::write_file("in.json", data, size);
  rs::SceneDesc desc;
  try {
    desc = rs::load_scene_file(path);
  } catch (const rs::SceneFileError&) {
    return 0;  // refused with a message
  }
  if (too_much(desc)) return -1;
  try {
    const rs::Scene scene = rs::instantiate(desc, 0.0, kWidth, kHeight, path);
    (void)scene.Render(kWidth, kHeight);
  } catch (const rs::SceneFileError&) {
    return 0;  // a texture or mesh file refused, with the key path
  }
  return 0;
}
