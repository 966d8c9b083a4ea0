// The ideal renderer: the ground truth that rastersim's errors are measured
// against. It ray-casts the analytic surfaces a scene's geometry stands for
// (not their tessellation) in double precision, with the scene's camera,
// light and materials, shades every sample per pixel with the lecture's
// Blinn-Phong formula (host/shading.hpp), and supersamples coverage.
//
// Host code only: nothing here is mirrored in the RTL or the bit-exact model.
//
// What a pixel of the ideal frame holds, for a viewport of W x H pixels:
// * the centre sample, at the pixel centre (x + 1/2, y + 1/2) with row 0 at
//   the top: the rasterizer's own sample point. Whether a surface is hit
//   there, the hit's depth in depth-buffer LSBs (unrounded: (z_ndc + 1) / 2 *
//   (2^DEPTH_BITS - 1)), its colour, and which object it belongs to;
// * coverage: the fraction of an S x S grid of samples (at ((i + 1/2) / S,
//   (j + 1/2) / S) inside the pixel) that hit a surface;
// * the supersampled colour: the mean over that grid of the shaded colour,
//   the background where no surface is hit.
// A hit counts only between the near and the far plane (-1 <= z_ndc <= 1),
// as clipping keeps, and with back faces skipped when the scene culls them,
// so the ideal frame is what the rasterizer should show.
#pragma once

#include "host/object.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <span>
#include <vector>

namespace rs {

// ---------------------------------------------------------------------------
// Real roots of polynomials
// ---------------------------------------------------------------------------

// The real roots in [lo, hi] of c[0] + c[1] t + ... + c[n] t^n (c[n] != 0,
// n <= 8), ascending. Each root is isolated between consecutive roots of the
// derivative (found the same way, recursively), where the polynomial is
// monotone, and refined by safeguarded Newton-bisection to the last bits of
// a double. A root of even multiplicity (a tangent ray) is found where the
// polynomial is exactly zero at a root of the derivative; roots closer than
// the refinement's resolution may merge.
std::vector<double> real_roots(std::span<const double> c, double lo, double hi);

// ---------------------------------------------------------------------------
// Analytic surfaces, in their own (object) coordinates
// ---------------------------------------------------------------------------

struct Ray {
  glm::dvec3 o{0.0};  // origin
  glm::dvec3 d{0.0, 0.0, -1.0};  // direction, any non-zero length; points are o + t d
};

struct SurfaceHit {
  double t = 0.0;         // ray parameter (in units of the ray's d)
  glm::dvec3 n{0.0};      // outward normal at the hit, unit length
};

class AnalyticSurface {
 public:
  virtual ~AnalyticSurface() = default;
  // Every crossing of the ray with the surface for t in [t_min, t_max], ascending.
  virtual std::vector<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const = 0;
};

// |p - center| = radius.
class AnalyticSphere final : public AnalyticSurface {
 public:
  AnalyticSphere(glm::dvec3 center, double radius);
  std::vector<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const override;

 private:
  glm::dvec3 center_;
  double radius_;
};

// sum_k ((p_k - center_k) / radii_k)^2 = 1, axis-aligned (an object's
// rotation orients it).
class AnalyticEllipsoid final : public AnalyticSurface {
 public:
  AnalyticEllipsoid(glm::dvec3 center, glm::dvec3 radii);
  std::vector<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const override;

 private:
  glm::dvec3 center_, radii_;
};

// The parallelogram origin + a e1 + b e2, 0 <= a, b <= 1, with outward normal
// along e1 x e2 (its front face; a ray from behind hits its back face, whose
// normal points away from the ray's origin side as for any surface).
class AnalyticPlane final : public AnalyticSurface {
 public:
  AnalyticPlane(glm::dvec3 origin, glm::dvec3 e1, glm::dvec3 e2);
  std::vector<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const override;

 private:
  glm::dvec3 origin_, e1_, e2_, n_;
};

// The torus of host/param_surface.hpp's Torus: around the z axis, tube
// centre circle of radius R in the plane z = 0, tube radius r < R:
//   (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2),
// a quartic in t, solved by real_roots from the entry into the bounding
// sphere |p| = R + r (moving the origin there keeps the coefficients small).
class AnalyticTorus final : public AnalyticSurface {
 public:
  AnalyticTorus(double R, double r);
  std::vector<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const override;

 private:
  double R_, r_;
};

// The lecture's waving flag of host/param_surface.hpp's Flag, a surface
// without a closed-form intersection: the height field
//   z = D sin(K pi x / W + phase),  0 <= x <= W, 0 <= y <= H.
// Along the ray, f(t) = o_z + t d_z - D sin(theta(t)) with theta linear in
// t; between consecutive zeros of sin(theta), f'' = D theta'^2 sin(theta)
// keeps its sign, so f' is monotone there and f has at most two roots,
// one on each side of f's extremum: the extremum is bracketed and bisected
// (as a root of f'), each root then by safeguarded Newton-bisection to the
// last bits of a double. Every root is found, tangent ones included when f
// is exactly 0 at the extremum. With D = 0 it is the rectangle z = 0.
class AnalyticFlag final : public AnalyticSurface {
 public:
  AnalyticFlag(double W, double H, double D, double K, double phase);
  std::vector<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const override;

 private:
  double W_, H_, D_, K_, phase_;
};

// The analytic surface a tessellated geometry stands for: Sphere, Torus
// and Flag of host/param_surface.hpp. Throws std::invalid_argument, naming
// the geometry, for one without an analytic form here (polygon meshes).
std::unique_ptr<AnalyticSurface> analytic_surface(const Geometry& geometry);

// ---------------------------------------------------------------------------
// The ideal frame
// ---------------------------------------------------------------------------

struct IdealOptions {
  int samples_per_axis = 4;              // S: S x S coverage samples per pixel (16)
  glm::dvec3 background{0.0, 0.0, 0.0};  // colour where nothing is hit (the clear colour)
  int threads = 0;                       // 0: as many as the machine has
};

struct IdealFrame {
  int width = 0, height = 0;
  int samples_per_axis = 0;
  // Per pixel, index y * width + x (row 0 at the top):
  std::vector<uint8_t> centre_hit;        // 1 when the centre sample hits a surface
  std::vector<double> centre_depth;       // depth-buffer (UNORM24) LSBs, unrounded (valid where centre_hit)
  std::vector<glm::dvec3> centre_color;   // shaded colour in [0, 1] (background where not hit)
  std::vector<int> centre_object;         // index into Scene::objects, -1 where not hit
  std::vector<double> coverage;           // hit samples / S^2
  std::vector<glm::dvec3> color;          // supersampled colour in [0, 1]
};

// A frame of width x height pixels where nothing is hit (background colour 0).
IdealFrame empty_ideal_frame(int width, int height, int samples_per_axis);

// Renders the scene's objects (every one must have an analytic surface) for
// a width x height viewport with the scene's camera as it is (its aspect
// ratio included). Throws std::invalid_argument for a bad viewport, sample
// count, or geometry without a closed form.
IdealFrame render_ideal(const Scene& scene, int width, int height, const IdealOptions& options = {});

// The ideal picture of a textured scene of planes: each object a Flag with
// D = 0 (a planar W x H rectangle) drawn with TexReplace. Per pixel, the mean
// over an S x S grid of samples of the level-0 texel each sample's ray
// hits (the exact (u, v) of the hit times the object's uv_scale, the texel
// floor(u 2^log2_w) wrapped as the draw's wrap modes say, likewise v), the
// nearest hit between the near and the far plane; background where none.
// Colours in [0, 1], RGB, row-major. This is the box-filtered texture the
// sampler's filters approximate, for the error-against-run-time report.
// Throws std::invalid_argument for any other kind of object.
std::vector<glm::dvec3> render_ideal_textured_planes(const Scene& scene, int width, int height, int samples_per_axis,
                                                     glm::dvec3 background = glm::dvec3(0.0));

// The world-space ray through the point (px, py) of the viewport (pixel
// units, row 0 at the top; the centre of pixel (x, y) is (x + 1/2, y + 1/2)):
// from the eye through that point of the near plane, d of unit length.
Ray camera_ray(const Camera& camera, int width, int height, double px, double py);

}  // namespace rs
