// The clip-space triangle stream that the host stage hands to the hardware:
// OpenGL conventions (x, y, z in [-w, w] inside the view volume; the
// hardware clipper takes the rest, w <= 0 included),
// per-vertex RGBA in [0, 1] and the other values an attribute set may take
// (texture coordinates, a normal, generic values), triangles in draw order.
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace rs {

struct ClipVertex {
  // Clip space (x, y, z, w), in double: a float's step is coarser than the
  // hardware's 2^-20 input step beyond |x| = 8, and the input range reaches
  // 2^18, so a float could not carry every input value exactly.
  glm::dvec4 pos{0.0, 0.0, 0.0, 1.0};
  glm::vec4 rgba{1.0f, 1.0f, 1.0f, 1.0f};  // colour in [0, 1]
  // What the rows of other groups of the attribute table take (rtl/attrs/*.def),
  // component ATTR_COMP of each; to_hardware() feeds only the rows the build has.
  glm::vec2 uv{0.0f, 0.0f};            // texture coordinates (u, v) in [0, 1]
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit normal, components in [-1, 1] (fed biased: (n + 1) / 2)
  glm::vec3 generic{0.0f};             // generic values in [0, 1]
};  // no padding: streams compare bit for bit (memcmp)

// Gives a vertex without surface data (a triangle file, a scene not built from
// a surface) texture coordinates, a normal and generic values that are a fixed
// function of its clip-space position, different at different vertices. With
// p = (x, y, z) / w (or (x, y, z) where w = 0), each clamped to [-1, 1]:
//   uv = (p.xy + 1) / 2,  normal = normalize(p.x, p.y, 1),
//   generic = ((p.z + 1) / 2, (p.x + 1) / 2, (p.y + 1) / 2).
void derive_surface_values(ClipVertex& v);

struct ClipTriangle {
  ClipVertex v[3];
};

// Render state the stream carries with it.
struct ClipStream {
  int width = 640;   // viewport in pixels
  int height = 480;
  bool cull_back = false;  // drop back faces (front = counter-clockwise in NDC, as GL_CCW)
  std::vector<ClipTriangle> tris;
};

}  // namespace rs
