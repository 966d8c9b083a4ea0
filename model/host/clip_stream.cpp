#include "host/clip_stream.hpp"

#include <cmath>

static_assert(sizeof(rs::ClipVertex) == sizeof(glm::dvec4) + sizeof(float) * (4 + 2 + 3 + 3 + 3 + 3),
              "ClipVertex has no padding: streams compare bit for bit");

namespace rs {

void derive_surface_values(ClipVertex& v) {
  const glm::dvec3 q = v.pos.w != 0.0 ? glm::dvec3(v.pos) / v.pos.w : glm::dvec3(v.pos);
  const glm::vec3 p = glm::vec3(glm::clamp(q, glm::dvec3(-1.0), glm::dvec3(1.0)));
  v.uv = 0.5f * (glm::vec2(p) + 1.0f);
  v.normal = glm::normalize(glm::vec3(p.x, p.y, 1.0f));
  v.generic = glm::vec3(0.5f * (p.z + 1.0f), 0.5f * (p.x + 1.0f), 0.5f * (p.y + 1.0f));
}

}  // namespace rs
