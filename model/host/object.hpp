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
#include <optional>
#include <string>
#include <vector>

namespace rs {

struct Object {
  std::shared_ptr<const Geometry> geometry;
  Material material;
  ModelTransform transform;  // scale, pos, rotAxis, rotAngle
  // Texturing (TexDraw::texture indexes Scene::textures); off by default. An
  // object whose texturing differs from the object before it opens a new draw.
  TexDraw texture;
  glm::vec2 uv_scale{1.0f, 1.0f};  // the surface's (u, v) in [0, 1] times this: repeats of the texture
  // Blending (off by default) and depth writes; like texturing, an object
  // whose state differs from the object before it opens a new draw. A
  // transparent object: blending on (BlendDraw::alpha()), material.alpha < 1,
  // depth writes off, drawn after the opaque ones, back to front.
  BlendDraw blend;
  bool depth_write = true;
  // Face culling of this object's draw; empty: the scene's (Scene::cull_back).
  std::optional<fmt::cull_mode_e> cull;
  // Shading: Gouraud (the lecture's GouraudShader: lit per vertex), or per
  // pixel, Phong or toon (the PhongShader hands N, L and V on; the hardware's
  // shading unit lights each fragment with the material and the scene's
  // light). A textured object shaded per pixel takes kd from the texture.
  fmt::shade_mode_e shading = fmt::shade_mode_e::ShadeGouraud;

  // Computes M and Minv, puts the material in the (copied) state, binds the
  // shader and appends the geometry's triangles, lit and projected, to `out`.
  void Draw(RenderState state, ClipStream& out) const;
};

// What a Gouraud-shaded draw uses: depth and the interpolated colour.
inline std::vector<std::string> gouraud_attrs() { return {"depth", "color"}; }
// The draw state of an object's shading under a light (Gouraud: the default).
ShadeDraw shade_draw(const Object& obj, const Light& light);

struct Scene {
  Camera camera;
  Light light;
  std::vector<Object> objects;
  bool cull_back = true;
  // Leave out what the view does not need: an object whose bounding sphere
  // (of its vertices, in world space) lies wholly outside one plane of the
  // view volume is not sent to the hardware (ClipStream counts it). Off by
  // default: the stress scenes send such objects on purpose, for the clipper.
  bool leave_out_unseen = false;
  // The attributes the scene's draw uses (DrawState::attrs): the depth and
  // the Gouraud colour its shading gives. The rows it does not use (1/w,
  // texture coordinates, normals, ...) get no work in the hardware and none
  // in the simulation. Empty: every row of the build's table.
  std::vector<std::string> attrs = gouraud_attrs();
  // The textures the objects name (Object::texture.texture indexes them); the
  // stream takes those a draw of it uses (leave_out_unused_textures). An
  // entry may be empty where no object names it (a scene file's texture is
  // then never made).
  std::vector<std::shared_ptr<const host::Texture>> textures;

  // Fills the render state (wEye, V, P, light) and draws every object, in
  // order, into a stream for a width × height viewport. The camera's aspect
  // ratio is taken as it is; set camera.asp = width / height beforehand.
  ClipStream Render(int width, int height) const;
};

// Leaves out of the stream the textures none of its draws uses (objects
// left out by leave_out_unseen, or textures no object names): they are not
// loaded into texel memory. The kept ones keep their order and the draws'
// indices follow them; ClipStream counts what was left out (an empty entry,
// a texture never made, counts as a texture but adds no texels).
void leave_out_unused_textures(ClipStream& s);

// Whether the sphere (centre, radius, world space) lies wholly outside one
// plane of the view volume of the projection-view matrix PV (x, y, z in
// [-w, w]), the planes' normals taken to unit length.
bool sphere_outside_view(const glm::dmat4& PV, const glm::dvec3& centre, double radius);

// Smallest vertical field of view (radians) at which every vertex of the
// scene is in the central `margin` fraction of the screen in both x and y,
// for the scene's camera (its aspect set). NDC x and y scale with
// 1/tan(fov/2), and the camera-space positions do not depend on the fov, so
// this is exact. Not finite or not in (0, pi) if a vertex lies behind the eye
// or the scene has none.
float fitting_fov(const Scene& scene, float margin);

}  // namespace rs
