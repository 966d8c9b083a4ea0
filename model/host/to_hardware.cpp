// The host's stream converted into the hardware's input (to_hardware.hpp).
#include "host/to_hardware.hpp"

#include <cctype>
#include <cmath>
#include <sstream>
#include <string>

#include "rs_blend.hpp"
#include "rs_common.hpp"
#include "rs_shade.hpp"

namespace rs {

fmt::cfg_t make_cfg(const ClipStream& s) {
  if (s.width < 1 || s.width > fmt::MAX_FB_DIM || s.height < 1 || s.height > fmt::MAX_FB_DIM)
    throw InputRangeError("viewport " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                          " is outside 1.." + std::to_string(fmt::MAX_FB_DIM) + " in width or height");
  fmt::cfg_t c;
  c.fb_w = uint64_t(s.width);
  c.fb_h = uint64_t(s.height);
  c.clear_color = 0xFF000000u;  // opaque black
  c.clear_depth = (uint64_t(1) << fmt::DEPTH_BITS) - 1;
  return c;
}

namespace {

// The nearest multiple of 2^-CLIP_FRAC_BITS, ties rounded up (towards +inf)
// as every rounding in the pipeline is. Exactly: a = |v| 2^CLIP_FRAC_BITS only
// shifts the exponent, and a - floor(a) is exact for a >= 0 (floor(a) is
// within a factor of two of a, or 0). (floor(a + 0.5) is not: it rounds
// 0.5 - 2^-54 up to 1.)
int64_t round_to_step(double v) {
  const double a = std::ldexp(std::fabs(v), fmt::CLIP_FRAC_BITS);
  const double r = std::floor(a);
  const double f = a - r;
  const int64_t k = int64_t(r);
  return v >= 0 ? k + (f >= 0.5 ? 1 : 0) : -(k + (f > 0.5 ? 1 : 0));
}

int64_t to_clip_fixed(double v, size_t tri, int vtx, const char* coord) {
  // Two bits of headroom: the clipper forms x + CLIP_GUARD w and puts x = CLIP_GUARD w.
  const double limit = CLIP_INPUT_LIMIT;
  if (!std::isfinite(v)) {
    std::ostringstream m;
    m << "triangle " << tri << ", vertex " << vtx << ": " << coord << " is " << v;
    throw InputRangeError(m.str());
  }
  const int64_t fixed = std::fabs(v) < limit ? round_to_step(v) : 0;
  const int64_t fixed_limit = int64_t(std::ldexp(limit, fmt::CLIP_FRAC_BITS));
  if (std::fabs(v) >= limit || fixed >= fixed_limit || fixed <= -fixed_limit) {
    std::ostringstream m;
    m.precision(17);
    m << "triangle " << tri << ", vertex " << vtx << ": " << coord << " = " << v
      << (std::fabs(v) < limit ? " rounds to the end of" : " is outside") << " the clip-space input range (-"
      << limit << ", " << limit << ") at its step of 2^-" << fmt::CLIP_FRAC_BITS;
    throw InputRangeError(m.str());
  }
  return fixed;
}

}  // namespace

namespace {

// What the host feeds the rows of each group of the attribute table from: a
// vertex's value at component ATTR_COMP[k] of the group, in [0, 1] (a direction
// biased to (n + 1) / 2). A group the host feeds is one line here (and, for
// data a vertex does not carry yet, a member of ClipVertex); a group missing
// here (depth, 1/w: rs_viewport makes them) is fed nothing.
using fmt::attr_group_e;
struct GroupFeed {
  attr_group_e group;
  const char* what;  // for messages
  int comps;         // the components ATTR_COMP may name, 0 .. comps - 1
  float (*value)(const ClipVertex& v, glm::length_t c);
};
constexpr GroupFeed kGroupFeeds[] = {
    {attr_group_e::AttrColor, "colour", 4, [](const ClipVertex& v, glm::length_t c) { return v.rgba[c]; }},
    {attr_group_e::AttrTexcoord, "texture coordinate", 2,
     [](const ClipVertex& v, glm::length_t c) { return v.uv[c]; }},
    {attr_group_e::AttrNormal, "normal", 3,
     [](const ClipVertex& v, glm::length_t c) { return 0.5f * (v.normal[c] + 1.0f); }},
    {attr_group_e::AttrLight, "light direction", 3,
     [](const ClipVertex& v, glm::length_t c) { return 0.5f * (v.light[c] + 1.0f); }},
    {attr_group_e::AttrView, "view direction", 3,
     [](const ClipVertex& v, glm::length_t c) { return 0.5f * (v.view[c] + 1.0f); }},
    {attr_group_e::AttrGeneric, "generic value", 3, [](const ClipVertex& v, glm::length_t c) { return v.generic[c]; }},
};

// The feed of row k, nullptr if the host feeds none.
constexpr const GroupFeed* feed_of(size_t k) {
  for (const GroupFeed& f : kGroupFeeds)
    if (f.group == fmt::ATTR_GROUP[k] && fmt::ATTR_COMP[k] >= 0 && fmt::ATTR_COMP[k] < f.comps) return &f;
  return nullptr;
}
constexpr bool host_feeds_every_vertex_row() {
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
    if (attr_from_vertex(k) && feed_of(k) == nullptr) return false;
  return true;
}
static_assert(host_feeds_every_vertex_row(),
              "every SrcVertex row of the attribute table is a component the host feeds (kGroupFeeds: colour "
              "0..3, texture coordinate 0..1, normal, light or view direction 0..2, generic 0..2)");

float host_value(const ClipVertex& v, size_t k, const char*& what) {
  const GroupFeed& f = *feed_of(k);  // every SrcVertex row has one (above)
  what = f.what;
  return f.value(v, glm::length_t(fmt::ATTR_COMP[k]));
}

// The host's name of a group: AttrDepth -> depth.
std::string group_name(fmt::attr_group_e g) {
  std::string n = fmt::to_string(g);
  n = n.substr(4);  // drop "Attr"
  for (char& c : n) c = char(std::tolower(static_cast<unsigned char>(c)));
  return n;
}

}  // namespace

uint64_t texcoord_to_vertex(double u) {
  static_assert(fmt::TEXCOORD_BITS == fmt::TEX_COORD_INT_BITS + fmt::TEX_COORD_FRAC_BITS,
                "a texture coordinate row holds u + 16 in TEX_COORD_INT_BITS.TEX_COORD_FRAC_BITS");
  const double top = double((int64_t(1) << fmt::TEXCOORD_BITS) - 1);
  const double v = std::nearbyint(std::ldexp(u, int(fmt::TEX_COORD_FRAC_BITS))) + double(fmt::TEX_COORD_BIAS);
  return uint64_t(std::fmin(std::fmax(v, 0.0), top));
}

uint64_t attr_rows(const DrawState& s) {
  if (s.attrs.empty()) return (uint64_t(1) << fmt::NUM_ATTRS) - 1;
  uint64_t m = 0;
  for (const std::string& a : s.attrs)
    for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
      if (a == fmt::ATTR_NAME[k] || a == group_name(fmt::ATTR_GROUP[k])) m |= uint64_t(1) << k;
  return m;
}

namespace {

// A level-of-detail value in levels as the draw state's signed 8.8.
int64_t lod_fixed(double v, uint64_t draw_id, const char* what) {
  const double lim = double(int64_t(1) << (fmt::LOD_BITS - 1 - fmt::LOD_FRAC_BITS));
  const double f = std::nearbyint(std::ldexp(v, int(fmt::LOD_FRAC_BITS)));
  const double top = double((int64_t(1) << (fmt::LOD_BITS - 1)) - 1);
  if (!std::isfinite(v) || f < -double(int64_t(1) << (fmt::LOD_BITS - 1)) || f > top) {
    std::ostringstream m;
    m << "draw " << draw_id << ": " << what << " " << v << " is outside the 8.8 range [-" << lim << ", "
      << std::ldexp(top, -int(fmt::LOD_FRAC_BITS)) << "]";
    throw InputRangeError(m.str());
  }
  return int64_t(f);
}

}  // namespace

fmt::draw_state_t to_draw_state(const DrawState& s, uint64_t draw_id,
                                const std::vector<std::shared_ptr<const host::Texture>>& textures) {
  if (draw_id >= (uint64_t(1) << fmt::DRAW_ID_BITS))
    throw InputRangeError("draw " + std::to_string(draw_id) + ": more draws than " + std::to_string(fmt::DRAW_ID_BITS) +
                          "-bit draw ids can name");
  if (s.color_write >= (1u << fmt::COLOR_CHANNELS))
    throw InputRangeError("draw " + std::to_string(draw_id) + ": colour write mask " + std::to_string(s.color_write) +
                          " has bits beyond the " + std::to_string(fmt::COLOR_CHANNELS) + " channels");
  fmt::draw_state_t d;
  d.draw_id = draw_id;
  d.cull_mode = s.cull;
  d.depth_test = s.depth_test ? 1 : 0;
  // With the test off no unit reads the function: sent as the default (LESS),
  // so that the token does not depend on it (a triangle file's depth=off carries none).
  d.depth_func = s.depth_test ? s.depth_func : DrawState{}.depth_func;
  d.depth_write = s.depth_write ? 1 : 0;
  d.color_write = s.color_write;
  d.attr_en = attr_rows(s);
  d.tex_combine = s.tex.combine;
  if (s.tex.combine != fmt::tex_combine_e::TexOff) {
    if (fmt::TEX_ROW_U < 0 || fmt::TEX_ROW_V < 0 || fmt::TEX_ROW_Q < 0)
      throw InputRangeError("draw " + std::to_string(draw_id) +
                            ": textures, but the build's attribute table has no rows U, V and RHW");
    if (s.tex.texture >= textures.size() || !textures[s.tex.texture])
      throw InputRangeError("draw " + std::to_string(draw_id) + ": texture " + std::to_string(s.tex.texture) +
                            ", but the stream has " + std::to_string(textures.size()) + " textures");
    // The rows rs_texture reads.
    d.attr_en |= uint64_t(1) << fmt::TEX_ROW_U | uint64_t(1) << fmt::TEX_ROW_V | uint64_t(1) << fmt::TEX_ROW_Q;
    const host::Texture& t = *textures[s.tex.texture];
    d.tex.log2_w = uint64_t(t.log2_w);
    d.tex.log2_h = uint64_t(t.log2_h);
    d.sampler.tex = s.tex.texture;
  }
  // The projection applies to every perspective-correct row, textured or not.
  d.tex.proj = s.tex.affine ? fmt::tex_proj_e::TexAffine : fmt::tex_proj_e::TexPersp;
  d.tex.lod_bias = lod_fixed(s.tex.lod_bias, draw_id, "LOD bias");
  d.tex.lod_min = lod_fixed(s.tex.lod_min, draw_id, "LOD minimum");
  d.tex.lod_max = lod_fixed(s.tex.lod_max, draw_id, "LOD maximum");
  d.sampler.filter = s.tex.filter;
  d.sampler.wrap_u = s.tex.wrap_u;
  d.sampler.wrap_v = s.tex.wrap_v;
  if (s.shade.mode != fmt::shade_mode_e::ShadeGouraud) {
    const std::string what = "draw " + std::to_string(draw_id) + ": ";
    if (s.shade.mode != fmt::shade_mode_e::ShadePhong && s.shade.mode != fmt::shade_mode_e::ShadeToon)
      throw InputRangeError(what + "shading mode " + std::to_string(int(s.shade.mode)) + " is none of Gouraud, Phong, toon");
    const int64_t rows[] = {fmt::SHADE_ROW_NX, fmt::SHADE_ROW_NY, fmt::SHADE_ROW_NZ, fmt::SHADE_ROW_LX, fmt::SHADE_ROW_LY,
                            fmt::SHADE_ROW_LZ, fmt::SHADE_ROW_VX, fmt::SHADE_ROW_VY, fmt::SHADE_ROW_VZ};
    for (const int64_t k : rows) {
      if (k < 0)
        throw InputRangeError(what + "shades per pixel, but the build's attribute table has no rows NX .. VZ");
      d.attr_en |= uint64_t(1) << k;  // the rows rs_shading reads
    }
    if (s.shade.shine < 0 || s.shade.shine >= (1 << fmt::SHADE_SHINE_BITS))
      throw InputRangeError(what + "shine " + std::to_string(s.shade.shine) + " outside 0.." +
                            std::to_string((1 << fmt::SHADE_SHINE_BITS) - 1));
    auto unorm8 = [&](const glm::vec3& c, const char* name) {
      uint32_t w = 0;
      for (int k = 0; k < 3; ++k) {
        if (!(c[k] >= 0.0f && c[k] <= 1.0f))
          throw InputRangeError(what + name + " component " + std::to_string(c[k]) + " outside [0, 1]");
        w |= uint32_t(std::lround(double(c[k]) * fmt::BLEND_ONE)) << (k * fmt::COLOR_BITS);
      }
      return w;
    };
    // kd from the base colour: the constant kd is unused and sent as 0, so that
    // a draw's token does not depend on a value no unit reads (a triangle
    // file's kd=base carries none).
    const glm::vec3 kd = s.shade.kd_from_base ? glm::vec3(0.0f) : s.shade.kd;
    d.shade = shade_state(s.shade.mode, s.shade.kd_from_base, uint32_t(s.shade.shine), unorm8(s.shade.ambient, "ambient"),
                          unorm8(kd, "kd"), unorm8(s.shade.ks, "ks"), unorm8(s.shade.le, "le"));
  }
  if (s.blend.en)  // off: every field 0, as after reset
    d.blend = blend_state(true, int(s.blend.src_rgb), int(s.blend.dst_rgb), int(s.blend.src_a), int(s.blend.dst_a));
  return d;
}

host::TexPacking texture_packing(const ClipStream& s) {
  std::vector<host::Texture> t;
  t.reserve(s.textures.size());
  for (size_t i = 0; i < s.textures.size(); ++i) {
    if (!s.textures[i]) throw InputRangeError("texture " + std::to_string(i) + " is missing");
    t.push_back(*s.textures[i]);
  }
  try {
    return host::pack_textures(t);
  } catch (const std::exception& e) {
    throw InputRangeError(std::string("textures: ") + e.what());
  }
}

namespace {

fmt::clip_tri_t to_hardware_tri(const ClipStream& s, size_t t) {
  {
    fmt::clip_tri_t h;
    h.tri_id = t;
    for (int i = 0; i < 3; ++i) {
      const ClipVertex& v = s.tris[t].v[i];
      fmt::clip_vtx_t& o = h.v[i];
      o.x = to_clip_fixed(v.pos.x, t, i, "x");
      o.y = to_clip_fixed(v.pos.y, t, i, "y");
      o.z = to_clip_fixed(v.pos.z, t, i, "z");
      o.w = to_clip_fixed(v.pos.w, t, i, "w");
      for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
        o.attr[k] = 0;  // SrcViewport rows: rs_viewport's
        if (!attr_from_vertex(k)) continue;
        const char* what = "";
        float a = host_value(v, k, what);
        if (!std::isfinite(a))
          throw InputRangeError("triangle " + std::to_string(t) + ", vertex " + std::to_string(i) + ": " + what +
                                " is not finite");
        if (fmt::ATTR_GROUP[k] == attr_group_e::AttrTexcoord) {
          o.attr[k] = texcoord_to_vertex(a);
          continue;
        }
        a = std::fmin(std::fmax(a, 0.0f), 1.0f);
        // 1.0 is (2^out_bits - 1) 2^vtx_frac: round to nearest.
        const double scale = double((int64_t(1) << fmt::ATTR_OUT_BITS[k]) - 1) *
                             double(int64_t(1) << fmt::ATTR_VTX_FRAC[k]);
        o.attr[k] = uint64_t(std::nearbyint(double(a) * scale));
      }
    }
    return h;
  }
}

}  // namespace

std::vector<fmt::clip_beat_t> to_hardware(const ClipStream& s, const fmt::cfg_t&) {
  std::vector<fmt::clip_beat_t> out;
  const std::vector<Draw> draws = s.draw_list();
  out.reserve(s.tris.size() + draws.size());
  for (size_t d = 0; d < draws.size(); ++d) {
    const auto [begin, end] = s.draw_range(draws, d);
    if (begin > end || end > s.tris.size() || (d == 0 && begin != 0))
      throw InputRangeError("draw " + std::to_string(d) + ": its triangles [" + std::to_string(begin) + ", " +
                            std::to_string(end) + ") are not the stream's next (" + std::to_string(s.tris.size()) +
                            " triangles)");
    out.push_back(fmt::clip_beat_t::from_state(to_draw_state(draws[d].state, d, s.textures)));
    for (size_t t = begin; t < end; ++t) out.push_back(fmt::clip_beat_t::from_prim(to_hardware_tri(s, t)));
  }
  return out;
}

}  // namespace rs
