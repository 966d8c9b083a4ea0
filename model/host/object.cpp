#include "host/object.hpp"

namespace rs {

void Object::Draw(RenderState state, ClipStream& out) const {
  if (!geometry) return;
  state.M = transform.M();
  state.Minv = transform.Minv();
  state.material = material;
  GouraudShader shader;
  shader.Bind(state);
  const std::vector<VertexData>& vtx = geometry->vertices();
  for (std::size_t k = 0; k + 2 < vtx.size(); k += 3) {
    ClipTriangle tri;
    for (int c = 0; c < 3; ++c) tri.v[c] = shader.Vertex(vtx[k + c]);
    out.tris.push_back(tri);
  }
}

ClipStream Scene::Render(int width, int height) const {
  ClipStream out;
  out.width = width;
  out.height = height;
  out.first_state().cull = cull_back ? fmt::cull_mode_e::CullBack : fmt::cull_mode_e::CullNone;
  RenderState state;
  state.wEye = camera.wEye;
  state.V = camera.V();
  state.P = camera.P();
  state.light = light;
  for (const Object& obj : objects) obj.Draw(state, out);
  return out;
}

}  // namespace rs
