// The clip-space triangle stream that the host stage hands to the hardware:
// OpenGL conventions (x, y, z in [-w, w] inside the view volume; the
// hardware clipper takes the rest, w <= 0 included),
// per-vertex RGBA in [0, 1] and the other values an attribute set may take
// (texture coordinates, a normal, generic values), triangles in draw order,
// grouped into draws that each carry their render state.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "host/texture.hpp"
#include "rs_formats.hpp"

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
  // Per-pixel shading's directions (world space, unit length, components in
  // [-1, 1], fed biased as normals are): towards the light and towards the eye.
  // A vertex not shaded per pixel keeps the defaults (a file's triangle too,
  // unless it gives them).
  glm::vec3 light{0.0f, 0.0f, 1.0f};
  glm::vec3 view{0.0f, 0.0f, 1.0f};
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

// A draw's texturing on the host side: rs_texture's combine, the texture (an
// index into ClipStream::textures) and its sampler, the level-of-detail bias
// and clamp in levels (to_hardware() rounds them to 8.8), and the projection.
struct TexDraw {
  fmt::tex_combine_e combine = fmt::tex_combine_e::TexOff;  // off: no texturing
  size_t texture = 0;
  fmt::tex_filter_e filter = fmt::tex_filter_e::TexTrilinear;
  fmt::tex_wrap_e wrap_u = fmt::tex_wrap_e::WrapRepeat;
  fmt::tex_wrap_e wrap_v = fmt::tex_wrap_e::WrapRepeat;
  bool affine = false;    // u, v (and every perspective-correct row) interpolated screen-linearly
  double lod_bias = 0.0;  // added to lambda, in levels
  double lod_min = -128.0;  // lambda clamped to [lod_min, lod_max], in levels (8.8: -128 .. 127.99609375)
  double lod_max = 127.99609375;
  bool operator==(const TexDraw&) const = default;
};

// A draw's blending on the host side: rs_rop's blend state. Off: the
// fragment's colour is written as it is (no destination read). On:
// c = s f_src + d f_dst per channel, R, G, B with src_rgb / dst_rgb, A with
// src_a / dst_a (rtl/rs_blend.sv).
struct BlendDraw {
  bool en = false;
  fmt::blend_factor_e src_rgb = fmt::blend_factor_e::BlendOne;
  fmt::blend_factor_e dst_rgb = fmt::blend_factor_e::BlendZero;
  fmt::blend_factor_e src_a = fmt::blend_factor_e::BlendOne;
  fmt::blend_factor_e dst_a = fmt::blend_factor_e::BlendZero;
  // The lecture's transparency: SRC_ALPHA, ONE_MINUS_SRC_ALPHA, alpha too.
  static BlendDraw alpha() {
    using enum fmt::blend_factor_e;
    return {true, BlendSrcAlpha, BlendOneMinusSrcAlpha, BlendSrcAlpha, BlendOneMinusSrcAlpha};
  }
  // Additive: ONE, ONE.
  static BlendDraw additive() {
    using enum fmt::blend_factor_e;
    return {true, BlendOne, BlendOne, BlendOne, BlendOne};
  }
  bool operator==(const BlendDraw&) const = default;
};

// A draw's shading on the host side: rs_shading's state. Gouraud: the
// interpolated (or textured) colour as it is, nothing evaluated. Phong and toon:
// per pixel from the interpolated normal, light and view directions, with
// this material and light (colours in [0, 1], rounded to UNORM8 by
// to_draw_state(); kd the fragment's colour when kd_from_base, the constant kd then unused and sent as 0).
struct ShadeDraw {
  fmt::shade_mode_e mode = fmt::shade_mode_e::ShadeGouraud;
  bool kd_from_base = false;
  glm::vec3 ambient{0.0f};  // ka La
  glm::vec3 kd{0.0f};
  glm::vec3 ks{0.0f};
  glm::vec3 le{0.0f};       // the light's Le
  int shine = 0;            // 0 .. 255
  bool operator==(const ShadeDraw&) const = default;
};

// A draw's render state on the host side (to_hardware() turns it into the
// draw_state_t of its token).
struct DrawState {
  fmt::cull_mode_e cull = fmt::cull_mode_e::CullNone;  // front = counter-clockwise in NDC, as GL_CCW
  bool depth_test = true;
  fmt::depth_func_e depth_func = fmt::depth_func_e::DepthLess;
  bool depth_write = true;
  unsigned color_write = (1u << fmt::COLOR_CHANNELS) - 1;  // a bit per channel, bit 0 R .. bit 3 A
  // The attributes the draw uses, each a group (depth, rhw, color, texcoord,
  // normal, generic: every row of the group) or a row of the build's table
  // by name (Z, R, U, ...); empty: every row. Names the build's table does
  // not have select nothing (a file stays valid under either attribute set).
  std::vector<std::string> attrs;
  // Texturing: a draw that textures also uses the rows U, V and RHW, whatever attrs says.
  TexDraw tex;
  BlendDraw blend;
  // Shading: a draw that shades per pixel also uses the rows of the normal,
  // light and view directions, whatever attrs says.
  ShadeDraw shade;
  bool operator==(const DrawState&) const = default;
};

// A draw: its state, and its triangles, tris[first] up to the next draw's first.
struct Draw {
  DrawState state;
  size_t first = 0;
  bool operator==(const Draw&) const = default;
};

// The stream: viewport, triangles in order, and the draws they form.
struct ClipStream {
  int width = 640;   // viewport in pixels
  int height = 480;
  // The draws in order, draws[0].first == 0, firsts not decreasing. None: one
  // draw of every triangle in the default state.
  std::vector<Draw> draws;
  std::vector<ClipTriangle> tris;
  // The textures the draws name (TexDraw::texture), at most TEX_DESCS: loaded
  // into texel memory before the stream is drawn, texture i as descriptor i.
  std::vector<std::shared_ptr<const host::Texture>> textures;
  // What the host left out, not sent: objects wholly outside the view
  // (Scene::leave_out_unseen) with their triangles, and textures no draw
  // uses (leave_out_unused_textures) with their texels, one load clock each.
  size_t objects_left_out = 0;
  size_t triangles_left_out = 0;
  size_t textures_left_out = 0;
  size_t texels_left_out = 0;

  // The state of the first draw (made if there is none): the whole stream's
  // state for a stream of one draw.
  DrawState& first_state() {
    if (draws.empty()) draws.push_back({});
    return draws.front().state;
  }
  DrawState first_state() const { return draws.empty() ? DrawState{} : draws.front().state; }
  // Opens a new draw: the triangles added from now on are its.
  void begin_draw(const DrawState& s) { draws.push_back({s, tris.size()}); }
  // The draws, one of every triangle if there is none.
  std::vector<Draw> draw_list() const { return draws.empty() ? std::vector<Draw>{Draw{}} : draws; }
  // The triangles of draw k of draw_list(): [begin, end).
  std::pair<size_t, size_t> draw_range(const std::vector<Draw>& list, size_t k) const {
    return {list[k].first, k + 1 < list.size() ? list[k + 1].first : tris.size()};
  }
};

}  // namespace rs
