#include "host/object.hpp"
#include "host/stop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rs {

void Object::Draw(RenderState state, ClipStream& out) const {
  if (!geometry) return;
  state.M = transform.M();
  state.Minv = transform.Minv();
  state.material = material;
  auto emit = [&](const auto& shader) {
    const std::vector<VertexData>& vtx = geometry->vertices();
    for (std::size_t k = 0; k + 2 < vtx.size(); k += 3) {
      if (k % (3 << 16) == 0) throw_if_interrupted();  // millions of triangles take seconds
      ClipTriangle tri;
      for (int c = 0; c < 3; ++c) {
        tri.v[c] = shader.Vertex(vtx[k + c]);
        tri.v[c].uv *= uv_scale;
      }
      out.tris.push_back(tri);
    }
  };
  if (shading == fmt::shade_mode_e::ShadeGouraud) {
    GouraudShader shader;
    shader.Bind(state);
    emit(shader);
  } else {
    PhongShader shader;
    shader.Bind(state);
    emit(shader);
  }
}

ShadeDraw shade_draw(const Object& obj, const Light& light) {
  ShadeDraw d;
  if (obj.shading == fmt::shade_mode_e::ShadeGouraud) return d;
  const Material& m = obj.material;
  d.mode = obj.shading;
  d.kd_from_base = obj.texture.combine != fmt::tex_combine_e::TexOff;
  if (!d.kd_from_base) d.kd = glm::clamp(m.kd, 0.0f, 1.0f);
  d.ks = glm::clamp(m.ks, 0.0f, 1.0f);
  d.ambient = glm::clamp(m.ka * light.La, 0.0f, 1.0f);
  d.le = glm::clamp(light.Le, 0.0f, 1.0f);
  d.shine = int(std::clamp(std::lround(m.shine), 0L, long((1 << fmt::SHADE_SHINE_BITS) - 1)));
  return d;
}

bool sphere_outside_view(const glm::dmat4& PV, const glm::dvec3& centre, double radius) {
  // The planes w + x >= 0, w - x >= 0, ... as rows of PV (Gribb and Hartmann's extraction).
  const glm::dmat4 T = glm::transpose(PV);  // T[i] is row i of PV
  const glm::dvec4 c(centre, 1.0);
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      const glm::dvec4 plane = T[3] + sign * T[axis];
      const double len = glm::length(glm::dvec3(plane));
      if (len > 0.0 && glm::dot(plane, c) / len < -radius) return true;
    }
  return false;
}

ClipStream Scene::Render(int width, int height) const {
  ClipStream out;
  out.width = width;
  out.height = height;
  out.first_state().cull = cull_back ? fmt::cull_mode_e::CullBack : fmt::cull_mode_e::CullNone;
  out.first_state().attrs = attrs;
  out.textures = textures;
  const DrawState base = out.first_state();
  RenderState state;
  state.wEye = camera.wEye;
  state.V = camera.V();
  state.P = camera.P();
  state.light = light;
  const glm::dmat4 PV = camera.Pd() * camera.Vd();
  for (const Object& obj : objects) {
    if (leave_out_unseen && obj.geometry && !obj.geometry->vertices().empty()) {
      // The bounding sphere of the object's vertices in world space: the box's centre, the farthest vertex.
      const glm::dmat4 M = obj.transform.Md();
      glm::dvec3 lo(INFINITY), hi(-INFINITY);
      std::vector<glm::dvec3> world;
      for (const VertexData& v : obj.geometry->vertices()) {
        world.push_back(glm::dvec3(M * glm::dvec4(glm::dvec3(v.position), 1.0)));
        lo = glm::min(lo, world.back());
        hi = glm::max(hi, world.back());
      }
      const glm::dvec3 c = 0.5 * (lo + hi);
      double r = 0.0;
      for (const glm::dvec3& p : world) r = std::max(r, glm::length(p - c));
      if (sphere_outside_view(PV, c, r)) {
        ++out.objects_left_out;
        out.triangles_left_out += obj.geometry->triangle_count();
        continue;
      }
    }
    // The object's draw: the one open if its state is the same, else a new one
    // (or the open one, re-stated, if nothing is in it yet).
    DrawState ds = base;
    ds.tex = obj.texture;
    ds.blend = obj.blend;
    ds.depth_write = obj.depth_write;
    if (obj.cull) ds.cull = *obj.cull;
    ds.shade = shade_draw(obj, light);
    if (!(out.draws.back().state == ds)) {
      if (out.draws.back().first == out.tris.size()) out.draws.back().state = ds;
      else out.begin_draw(ds);
    }
    obj.Draw(state, out);
  }
  leave_out_unused_textures(out);
  return out;
}

void leave_out_unused_textures(ClipStream& s) {
  std::vector<bool> used(s.textures.size(), false);
  for (const Draw& d : s.draws)
    if (d.state.tex.combine != fmt::tex_combine_e::TexOff && d.state.tex.texture < used.size())
      used[d.state.tex.texture] = true;
  std::vector<size_t> index(s.textures.size());
  std::vector<std::shared_ptr<const host::Texture>> kept;
  for (size_t i = 0; i < s.textures.size(); ++i) {
    index[i] = kept.size();
    if (used[i]) {
      kept.push_back(s.textures[i]);
    } else {
      ++s.textures_left_out;
      if (s.textures[i])
        for (const host::TexLevel& l : s.textures[i]->levels) s.texels_left_out += size_t(l.w) * size_t(l.h);
    }
  }
  for (Draw& d : s.draws)
    if (d.state.tex.combine != fmt::tex_combine_e::TexOff && d.state.tex.texture < used.size())
      d.state.tex.texture = index[d.state.tex.texture];
  s.textures = std::move(kept);
}

float fitting_fov(const Scene& scene, float margin) {
  const glm::mat4 V = scene.camera.V();
  float need = 0.0f;  // required tan(fov/2)
  for (const Object& obj : scene.objects) {
    const glm::mat4 VM = V * obj.transform.M();
    for (const VertexData& vtx : obj.geometry->vertices()) {
      const glm::vec4 c = VM * glm::vec4(vtx.position, 1.0f);
      const float h = -c.z;
      if (!(h > 0.0f)) return std::numeric_limits<float>::quiet_NaN();  // at or behind the eye
      need = std::max({need, std::abs(c.y) / h, std::abs(c.x) / (h * scene.camera.asp)});
    }
  }
  return 2.0f * std::atan(need / margin);
}

}  // namespace rs
