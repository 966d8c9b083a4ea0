// Geometry and tessellated parametric surfaces (SEED sections 2 and 9).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs {

// The most triangles one stream may hold (a scene's surfaces and meshes
// together), and what one costs on its way to the hardware: the surface's
// vertices, the clip-space stream, the hardware's input beats and what the
// model and the RTL keep of them (measured: `rastersim render --scene
// sphere:512x512 --engine both`, 524,288 triangles, peaks at 875 MB, 575 MB
// over the 300 MB of a run of 256 triangles: about 1.1 KB a triangle). At
// the limit a stream takes about 4.6 GB; a tessellation past it is refused
// before anything is made, instead of failing much later for memory.
inline constexpr uint64_t kMaxStreamTriangles = uint64_t(1) << 22;  // 4,194,304
inline constexpr double kBytesPerStreamTriangle = 1100.0;

// A tessellation or a scene that would make more triangles than a stream may
// hold: the message gives the count, the memory it would take and the limit.
struct TessellationError : std::length_error {
  using std::length_error::length_error;
};

// "N triangles, about X GB; the limit is L triangles (about Y GB)".
std::string triangle_estimate(uint64_t triangles);
// Throws TessellationError("`what` makes " + triangle_estimate(triangles))
// when triangles > kMaxStreamTriangles.
void check_stream_triangles(uint64_t triangles, const std::string& what);

// One vertex of the lecture's vertex array (array of structs).
struct VertexData {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit length, pointing outwards
  glm::vec2 texcoord{0.0f};            // (u, v) in [0, 1]
};

// The lecture's Geometry: a vertex array drawn as independent triangles
// (GL_TRIANGLES: vertices 3k, 3k+1, 3k+2 form triangle k).
class Geometry {
 public:
  virtual ~Geometry() = default;
  const std::vector<VertexData>& vertices() const { return vtx_; }
  std::size_t triangle_count() const { return vtx_.size() / 3; }

 protected:
  std::vector<VertexData> vtx_;
};

// A surface point r(u, v) with its normal.
struct SurfacePoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // any positive multiple of the outward normal
};

// The lecture's ParamSurface: r(u, v) for (u, v) in [0, 1]², tessellated on
// a regular N × M grid.
class ParamSurface : public Geometry {
 public:
  virtual SurfacePoint eval(float u, float v) const = 0;

  // Replaces the vertex array by N·M·6 vertices: for each cell (i, j), in the
  // order i = 0..N−1 (outer), j = 0..M−1 (inner), the triangles
  //   (i,j) (i+1,j) (i,j+1)   and   (i+1,j) (i+1,j+1) (i,j+1),
  // grid point (i, j) being eval(i/N, j/M).
  //
  // Winding: the rasterizer treats counter-clockwise (seen from the side the
  // normal points to) as front facing, like OpenGL's GL_CCW. The lecture's
  // order is CCW exactly when ∂r/∂u × ∂r/∂v agrees with the outward normal
  // (true for Flag, false for Sphere and Torus), so when a triangle's
  // geometric normal disagrees with its vertex normals, its last two vertices
  // are swapped. The first vertex and the vertex set stay the lecture's.
  // Throws std::invalid_argument unless N, M >= 1, and TessellationError
  // when the grid alone makes more than kMaxStreamTriangles.
  void Create(int N, int M);
};

// Unit-normal sphere: n = (cos 2πu · sin πv, sin 2πu · sin πv, cos πv),
// position = center + radius · n. The poles are at ±z.
class Sphere final : public ParamSurface {
 public:
  explicit Sphere(glm::vec3 center = glm::vec3(0.0f), float radius = 1.0f, int N = 16, int M = 8);
  SurfacePoint eval(float u, float v) const override;

  glm::vec3 center;
  float radius;
};

// Ellipsoid with semi-axes (a, b, c) along x, y, z, parameterised as the
// sphere above: with s = (cos 2πu · sin πv, sin 2πu · sin πv, cos πv),
//   r(u, v) = center + (a·s.x, b·s.y, c·s.z).
// The normal is the gradient of the implicit function
// f(p) = (px/a)² + (py/b)² + (pz/c)² − 1 (p = r − center), which points
// outwards and, unlike ∂r/∂u × ∂r/∂v, does not vanish at the poles:
//   ∇f / 2 = (s.x / a, s.y / b, s.z / c)   (returned as is: a positive multiple).
// ∂r/∂u × ∂r/∂v = −2π² sin πv · a·b·c · ∇f/2, so Create swaps the lecture's order,
// as for the sphere. Radii must be > 0. The snakes' heads and eyes.
class Ellipsoid final : public ParamSurface {
 public:
  explicit Ellipsoid(glm::vec3 center = glm::vec3(0.0f), glm::vec3 radii = glm::vec3(1.0f), int N = 24,
                     int M = 12);
  SurfacePoint eval(float u, float v) const override;

  glm::vec3 center;
  glm::vec3 radii;  // (a, b, c)
};

// Waving flag: r(u, v) = [u·W, v·H, sin(K·π·u + φ)·D],
// n = [−K·π·H·cos(K·π·u + φ)·D, 0, W·H] (normalised; +z side is the front).
class Flag final : public ParamSurface {
 public:
  explicit Flag(float W = 1.0f, float H = 0.7f, float D = 0.1f, float K = 3.0f, float phase = 0.0f,
                int N = 60, int M = 40);
  SurfacePoint eval(float u, float v) const override;

  float W, H, D, K, phase;
};

// Torus around the z axis: tube centre circle of radius R, tube radius r.
// Not in the lecture's list, but a second closed surface of genus 1 is useful
// for watertightness tests.
class Torus final : public ParamSurface {
 public:
  explicit Torus(float R = 1.0f, float r = 0.35f, int N = 48, int M = 24);
  SurfacePoint eval(float u, float v) const override;

  float R, r;
};

// sin(π·x) and cos(π·x), exact at multiples of 1/2 and periodic to the bit,
// so that closed surfaces close exactly: the seam u = 1 gives the same
// vertices as u = 0 and the sphere's poles are single points. Exposed for
// the tests.
double sin_pi(double x);
double cos_pi(double x);

}  // namespace rs
