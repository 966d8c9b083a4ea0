// The lecture's PolygonMesh (SEED section 9): a Geometry loaded from a
// Wavefront OBJ file through tinyobjloader.
//
// Every face is triangulated (tinyobjloader's fan), in the file's vertex
// order: OBJ faces are counter-clockwise seen from outside, which is also the
// rasterizer's front face (ParamSurface::Create's rule). A corner takes the
// normal the face names for it (normalised), else the triangle's face normal
// normalize((b − a) × (c − a)) ((0, 0, 1) for a triangle of zero area);
// likewise its texture coordinate, else (0, 0). Texture coordinates are as
// in the file (v = 0 at the bottom of the image in OBJ's convention).
// Materials, groups, lines and points are ignored (tinyobjloader's warnings,
// a missing .mtl for one, are kept in warnings()).
#pragma once

#include "host/param_surface.hpp"

#include <stdexcept>
#include <string>

namespace rs {

// A file that cannot be a mesh: missing or unreadable, rejected by
// tinyobjloader's parser, a face index outside the file's lists, or no
// face with three corners, a vertex value that is not a finite number
// within +-kMeshCoordMax, an index out of int's range. The message starts
// with the file's path, then ":LINE" where the line is known.
struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A vertex value (position, normal, texture coordinate) must be finite and
// within +-kMeshCoordMax (a scene file's bound, kSceneCoordMax); a face
// index within int's range. A value past either is refused with the line.
inline constexpr double kMeshCoordMax = 1e6;

class PolygonMesh final : public Geometry {
 public:
  PolygonMesh() = default;
  explicit PolygonMesh(const std::string& path) { Load(path); }

  // Replaces the vertex array by the file's triangles; throws MeshError
  // (the vertex array is then left as it was).
  void Load(const std::string& path);

  const std::string& warnings() const { return warnings_; }

 private:
  std::string warnings_;
};

}  // namespace rs
