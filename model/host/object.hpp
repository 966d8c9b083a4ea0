// The lecture's Object and Scene (SEED section 9), reduced to what a
// fixed-function rasterizer front end needs: every object is drawn with the
// Gouraud shader into a clip-space triangle stream.
#pragma once

#include "host/camera.hpp"
#include "host/clip_stream.hpp"
#include "host/param_surface.hpp"
#include "host/shading.hpp"
#include "host/transform.hpp"

#include <memory>
#include <vector>

namespace rs {

struct Object {
  std::shared_ptr<const Geometry> geometry;
  Material material;
  ModelTransform transform;  // scale, pos, rotAxis, rotAngle

  // Computes M and Minv, puts the material in the (copied) state, binds the
  // shader and appends the geometry's triangles, lit and projected, to `out`.
  void Draw(RenderState state, ClipStream& out) const;
};

struct Scene {
  Camera camera;
  Light light;
  std::vector<Object> objects;
  bool cull_back = true;

  // Fills the render state (wEye, V, P, light) and draws every object, in
  // order, into a stream for a width × height viewport. The camera's aspect
  // ratio is taken as it is; set camera.asp = width / height beforehand.
  ClipStream Render(int width, int height) const;
};

}  // namespace rs
