// The clip-space triangle stream that the host stage hands to the hardware:
// OpenGL conventions (x, y, z in [-w, w] inside the view volume; the
// hardware clipper takes the rest, w <= 0 included),
// per-vertex RGBA in [0, 1], triangles in draw order.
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
};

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
