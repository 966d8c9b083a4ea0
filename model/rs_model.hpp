// The rastersim reference model: the bit-exact C++ mirror of rtl/.
//
// One function per RTL unit, same name, same integer arithmetic at the same
// widths (wider intermediates are __int128 where the RTL uses more than 64
// bits). The model is transaction-level: it says what each unit emits, not
// when; the RTL harness checks every stream against it in order.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "frame.hpp"
#include "rs_formats.hpp"
#include "tex_memory.hpp"

namespace rs {

using i128 = __int128;

// ---------------------------------------------------------------------------
// The attribute table (rtl/rs_formats.def, rows from rtl/attrs/*.def), as the
// host and the tests look rows up. The units loop over the rows; only the
// consumers name theirs (rs_depth ATTR_Z, rs_color_write ATTR_R .. ATTR_A).
//
// The row of group g and component comp, or -1 if the table has none.
constexpr int attr_row(fmt::attr_group_e g, int64_t comp) {
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
    if (fmt::ATTR_GROUP[k] == g && fmt::ATTR_COMP[k] == comp) return int(k);
  return -1;
}
// Whether row k comes with the clip-space vertex (SrcVertex) or from rs_viewport.
constexpr bool attr_from_vertex(size_t k) { return fmt::ATTR_SOURCE[k] == fmt::attr_source_e::SrcVertex; }
// The largest vertex value of row k that is in range: 1.0 = (2^out_bits - 1) 2^vtx_frac.
constexpr uint64_t attr_vtx_one(size_t k) {
  return ((uint64_t(1) << fmt::ATTR_OUT_BITS[k]) - 1) << fmt::ATTR_VTX_FRAC[k];
}
// The colour rows R, G, B, A: rs_color_write's.
inline constexpr std::array<size_t, 4> COLOR_ROWS = {size_t(fmt::ATTR_R), size_t(fmt::ATTR_G), size_t(fmt::ATTR_B),
                                                     size_t(fmt::ATTR_A)};

// The draw state every unit holds after reset, until the first token
// (rs_draw_pkg::DRAW_STATE_RESET, from the .def's DRAW_RESET_* constants).
inline fmt::draw_state_t draw_state_reset() {
  fmt::draw_state_t s;
  s.draw_id = 0;
  s.cull_mode = fmt::cull_mode_e(fmt::DRAW_RESET_CULL_MODE);
  s.depth_test = uint64_t(fmt::DRAW_RESET_DEPTH_TEST);
  s.depth_func = fmt::depth_func_e(fmt::DRAW_RESET_DEPTH_FUNC);
  s.depth_write = uint64_t(fmt::DRAW_RESET_DEPTH_WRITE);
  s.color_write = uint64_t(fmt::DRAW_RESET_COLOR_WRITE);
  s.attr_en = uint64_t(fmt::DRAW_RESET_ATTR_EN);
  s.tex_combine = fmt::tex_combine_e(fmt::DRAW_RESET_TEX_COMBINE);  // tex, sampler: every field 0
  s.blend.en = uint64_t(fmt::DRAW_RESET_BLEND_EN);                    // the factors: 0
  s.shade.mode = fmt::shade_mode_e(fmt::DRAW_RESET_SHADE_MODE);       // material and light: 0
  return s;
}
// Whether the draw shades per pixel (rs_shading's pipeline: Phong or toon).
inline bool shades_per_pixel(const fmt::draw_state_t& s) {
  return s.shade.mode == fmt::shade_mode_e::ShadePhong || s.shade.mode == fmt::shade_mode_e::ShadeToon;
}
// Whether the draw uses row k of the attribute table.
inline bool attr_enabled(const fmt::draw_state_t& s, size_t k) { return (s.attr_en >> k) & 1; }

// rs_divider: floor quotient and non-negative remainder of num / den (den > 0);
// ovf when |num| / den >= 2^quo_w (quo and rem then mean nothing).
struct DivResult {
  i128 quo = 0;
  uint64_t rem = 0;
  bool ovf = false;
};
DivResult rs_divider(i128 num, uint64_t den, int quo_w);

// rs_clipper: homogeneous clipping against w >= CLIP_W_MIN, near, far and the
// guard-band planes. A triangle inside every clipping plane passes unchanged
// (trivial accept); one with all vertices outside one view-volume plane is
// dropped (trivial reject); the rest is clipped plane by plane
// (Sutherland-Hodgman, in the order of clip_plane_e) and leaves as a fan
// keeping the parent's tri_id. Every vertex out has w >= CLIP_W_MIN. The
// rows the draw st disables leave as 0 and are not interpolated.
enum class ClipKind { Accepted, Rejected, Clipped };
struct ClipOutcome {
  ClipKind kind = ClipKind::Accepted;
  std::vector<fmt::clip_tri_t> tris;  // what leaves the clipper, in order
  int crossings = 0;                  // intersections computed (divider uses)
};
// With trivial false (cfg_t.no_trivial) every triangle goes through the engine.
ClipOutcome rs_clipper(const fmt::clip_tri_t& tri, const fmt::draw_state_t& st = draw_state_reset(),
                       bool trivial = true);
// Signed distance of v to clipping plane p (w - CLIP_W_MIN for PlaneWMin; the
// x, y planes at +-CLIP_GUARD w): inside when >= 0.
int64_t rs_clip_distance(fmt::clip_plane_e p, const fmt::clip_vtx_t& v);
// The same for the view-volume planes (x, y at +-w), used for trivial reject.
int64_t rs_view_distance(fmt::clip_plane_e p, const fmt::clip_vtx_t& v);
// The crossing of edge inside -> outside with plane p, exactly as the RTL computes it.
fmt::clip_vtx_t rs_clip_intersect(fmt::clip_plane_e p, const fmt::clip_vtx_t& in, const fmt::clip_vtx_t& out,
                                  const fmt::draw_state_t& st = draw_state_reset());

// rs_viewport: division, viewport, snapping, rhw = round(2^RHW_FRAC_BITS w_min / w)
// for the AttrRhw rows, and rs_viewport_persp() for the InterpPersp rows. nullopt:
// dropped (w <= 0 or out of range); a defensive check, as nothing from rs_clipper
// is ever dropped. affine (a draw whose tex.proj is TexAffine): the InterpPersp
// rows keep their vertex values, interpolated screen-linearly.
std::optional<fmt::screen_tri_t> rs_viewport(const fmt::cfg_t& cfg, const fmt::clip_tri_t& tri, bool affine = false);
// An InterpPersp row's vertex value out of rs_viewport: round(a rhw / 2^RHW_FRAC_BITS),
// half up, in a's format (a < 2^VTX_ATTR_BITS, rhw <= 2^RHW_FRAC_BITS).
uint64_t rs_viewport_persp(uint64_t a, uint64_t rhw);

// rs_cull: nullopt when culled (zero area, or a face the draw's cull_mode
// drops: BackFace counts back faces under CullBack and front faces under CullFront).
enum class CullResult { Kept, ZeroArea, BackFace };
std::optional<fmt::cull_tri_t> rs_cull(const fmt::draw_state_t& st, const fmt::screen_tri_t& tri,
                                       CullResult* why = nullptr);

// rs_setup: nullopt when no pixel centre of the box lies in the viewport.
// Rows whose bit in attr_en is 0 (the draw's attr_en) get no plane work and leave as 0.
std::optional<fmt::setup_tri_t> rs_setup(const fmt::cfg_t& cfg, const fmt::cull_tri_t& tri,
                                         uint64_t attr_en = ~uint64_t(0));
// Its submodules. rs_setup_box: the box of pixel centres clamped to the viewport.
struct SetupBox {
  int64_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool empty = false;  // no pixel centre in the viewport
};
SetupBox rs_setup_box(const fmt::cfg_t& cfg, const std::array<fmt::screen_vtx_t, 3>& v);
// rs_setup_edges: the three scanline walkers at row y0 (exact).
std::array<fmt::edge_t, 3> rs_setup_edges(const std::array<fmt::screen_vtx_t, 3>& v, int64_t y0);
// rs_setup_planes: every row's plane, gradients from one reciprocal of area2 (> 0),
// c at the centre of pixel (x0, y0).
std::array<fmt::plane_t, fmt::NUM_ATTRS> rs_setup_planes(const std::array<fmt::screen_vtx_t, 3>& v, int64_t area2,
                                                        int64_t x0, int64_t y0, uint64_t attr_en = ~uint64_t(0));

// rs_span: the spans of a set-up triangle, top row first; appends to out.
// Returns the number of rows walked (the clocks the RTL spends). The rows
// the draw st disables get start and gradient 0 and are not stepped.
uint64_t rs_span(const fmt::setup_tri_t& tri, std::vector<fmt::span_t>& out,
                 const fmt::draw_state_t& st = draw_state_reset());

// rs_interp: the fragments of a span, left to right; appends to out. The
// rows the draw st disables are 0 and are not evaluated. A draw that
// textures gives each fragment rs_texture's planes (interp_frag_t.tex:
// rs_tex_frag_value() of rows TEX_ROW_U, _V, _Q, the span's grad and tex_b
// of them); otherwise tex is 0.
void rs_interp(const fmt::span_t& span, std::vector<fmt::interp_frag_t>& out,
               const fmt::draw_state_t& st = draw_state_reset());
// The fragments alone (interp_frag_t.frag).
void rs_interp(const fmt::span_t& span, std::vector<fmt::frag_t>& out,
               const fmt::draw_state_t& st = draw_state_reset());
// The interpolator's output rounding: round to nearest, clamp to [0, 2^bits - 1].
uint32_t rs_interp_to_unorm(int64_t v, int bits);
// Whether rs_interp_to_unorm(v, bits) clamps: the rounded value lies outside [0, 2^bits - 1].
bool rs_interp_saturates(int64_t v, int bits);

// rs_tex_coord: per fragment, the perspective-correct texture coordinate and
// the level of detail (rtl/rs_tex_coord.sv; docs/texture.md, "Texture
// coordinates and level of detail"). u = U' / Q (affine: U') as s5.19, saturated; lambda from
// the planes' gradients by the quotient rule, + bias, clamped to [lod_min,
// lod_max] (lod_max last; rho = 0 gives lod_min).
struct TexCoordTrace {              // what the stages computed, for the tests
  uint64_t ub = 0, vb = 0;          // (u + 16) 2^19, (v + 16) 2^19, saturated
  uint64_t recip_r = 0;             // 1 / Q = recip_r 2^-recip_shift (1 + e)
  int recip_shift = 0;
  unsigned __int128 rho = 0;        // max(rho_x, rho_y) in N units (du/dx = 2^-31 N / Q)
  int64_t lambda16 = 0;             // log2 rho with 16 fraction bits, before rounding (rho > 0)
};
fmt::tex_coord_t rs_tex_coord(const fmt::tex_state_t& st, const fmt::tex_frag_t& f, TexCoordTrace* trace = nullptr);
// Clocks from taking a fragment to offering its result: the reciprocal's, plus three.
int tex_coord_latency();
// What rs_interp must deliver of a plane value P (2^-ATTR_FRAC_BITS vertex LSB) as a
// tex_frag_t's u, v or q: clamp(round(P / 2^(ATTR_FRAC_BITS - TEX_IN_FRAC_BITS)), 0, 2^TEX_IN_BITS - 1).
uint64_t rs_tex_frag_value(int64_t plane_value);
// rs_tex_coord's log2, x > 0: floor(log2 x) 2^16 plus the chord through the table TEX_LOG2
// over the mantissa; between log2(x) - 15 2^-16 and log2(x) + 2^-17 (0 for x = 0).
int64_t rs_tex_log2(unsigned __int128 x);

// The frame buffer memories, addressed y * MAX_FB_DIM + x as in the RTL, and
// beside each its flag memory (the fast clear): a "written since the clear"
// bit per pixel, bit tile_bit(a) of word tile_word(a), a word per tile of
// CLEAR_TILE_DIM x CLEAR_TILE_DIM pixels (rtl/rs_tile_pkg.sv). A pixel whose
// flag is 0 holds the clear value of the last clear, whatever its memory
// word has. A frame buffer never cleared has every flag set: it reads as its
// memories. The colour buffer has a flag per channel (COLOR_CHANNELS words
// per tile, channel c's at COLOR_CHANNELS tile_word(a) + c), so that a write
// of some channels leaves the others as they were.
struct FrameBuffer {
  static_assert(fmt::CLEAR_WORD_BITS <= 64, "a flag word is a uint64_t here");
  static constexpr size_t CH = size_t(fmt::COLOR_CHANNELS);
  static constexpr uint64_t ALL_FLAGS =
      fmt::CLEAR_WORD_BITS == 64 ? ~uint64_t(0) : (uint64_t(1) << fmt::CLEAR_WORD_BITS) - 1;

  std::vector<uint32_t> color;        // RGBA8, R in bits 7:0
  std::vector<uint32_t> depth;        // UNORM24
  std::vector<uint64_t> color_flags;  // COLOR_CHANNELS words per tile, channel c at CH tile_word + c
  std::vector<uint64_t> depth_flags;
  uint32_t clear_color = 0;           // rs_clear's values of the last clear
  uint32_t clear_depth = 0;

  FrameBuffer() : FrameBuffer(uint64_t(1) << fmt::FB_DIM_BITS) {}
  // Only the first rows rows (all a viewport of that height addresses), and their tiles.
  explicit FrameBuffer(uint64_t rows)
      : color(size_t(rows) << fmt::FB_DIM_BITS),
        depth(size_t(rows) << fmt::FB_DIM_BITS),
        color_flags((size_t(tile_rows(rows)) << fmt::CLEAR_TILE_DIM_BITS) * CH, ALL_FLAGS),
        depth_flags(size_t(tile_rows(rows)) << fmt::CLEAR_TILE_DIM_BITS, ALL_FLAGS) {}
  static size_t addr(uint64_t x, uint64_t y) { return size_t((y << fmt::FB_DIM_BITS) | x); }
  // Tiles covering n pixels along x or y: ceil(n / CLEAR_TILE_DIM).
  static uint64_t tile_rows(uint64_t n) { return (n + fmt::CLEAR_TILE_DIM - 1) >> fmt::CLEAR_TILE_BITS; }
  // The flag word of pixel address a, {y / DIM, x / DIM}, and the pixel's bit in it, {y % DIM, x % DIM}.
  static size_t tile_word(size_t a) {
    const size_t y = a >> fmt::FB_DIM_BITS, x = a & ((size_t(1) << fmt::FB_DIM_BITS) - 1);
    return ((y >> fmt::CLEAR_TILE_BITS) << fmt::CLEAR_TILE_DIM_BITS) | (x >> fmt::CLEAR_TILE_BITS);
  }
  static int tile_bit(size_t a) {
    const size_t in_tile = (size_t(1) << fmt::CLEAR_TILE_BITS) - 1;
    return int((((a >> fmt::FB_DIM_BITS) & in_tile) << fmt::CLEAR_TILE_BITS) | (a & in_tile));
  }
  bool depth_written(size_t a) const { return (depth_flags[tile_word(a)] >> tile_bit(a)) & 1; }
  bool color_written(size_t a, size_t c) const { return (color_flags[tile_word(a) * CH + c] >> tile_bit(a)) & 1; }
  // What the pixel holds: its memory word, or the clear value if not written since the clear.
  uint32_t depth_at(size_t a) const { return depth_written(a) ? depth[a] : clear_depth; }
  uint32_t color_at(size_t a) const {
    uint32_t v = 0;
    for (size_t c = 0; c < CH; ++c) {
      const uint32_t byte = uint32_t((1u << fmt::COLOR_BITS) - 1) << (c * fmt::COLOR_BITS);
      v |= (color_written(a, c) ? color[a] : clear_color) & byte;
    }
    return v;
  }
  // A write: the memory word, and the pixel's flag with it (a bit-write mask).
  void write_depth(size_t a, uint32_t d) {
    depth[a] = d;
    depth_flags[tile_word(a)] |= uint64_t(1) << tile_bit(a);
  }
  // The channels of mask (bit c: channel c) only, and their flags.
  void write_color(size_t a, uint32_t v, uint64_t mask = (1u << CH) - 1) {
    if (mask == (1u << CH) - 1) {  // every channel: the word and each channel's flag
      color[a] = v;
      for (size_t c = 0; c < CH; ++c) color_flags[tile_word(a) * CH + c] |= uint64_t(1) << tile_bit(a);
      return;
    }
    for (size_t c = 0; c < CH; ++c) {
      if (!((mask >> c) & 1)) continue;
      const uint32_t byte = uint32_t((1u << fmt::COLOR_BITS) - 1) << (c * fmt::COLOR_BITS);
      color[a] = (color[a] & ~byte) | (v & byte);
      color_flags[tile_word(a) * CH + c] |= uint64_t(1) << tile_bit(a);
    }
  }
};

// rs_depth: the draw's depth test (none: every fragment passes, no read);
// true when the fragment passes (its depth is then written if the draw writes depth).
bool rs_depth(const fmt::draw_state_t& st, const fmt::frag_t& frag, FrameBuffer& fb);
// The comparison of depth function f: fragment depth z against stored depth s.
bool rs_depth_compare(fmt::depth_func_e f, uint32_t z, uint32_t s);

// rs_color_write: writes the fragment's colour, the channels the draw enables.
void rs_color_write(const fmt::frag_t& frag, FrameBuffer& fb, const fmt::draw_state_t& st = draw_state_reset());
uint32_t pack_rgba8(const fmt::frag_t& frag);

// rs_clear: the fast clear. Zeroes both flag words of every tile the viewport
// touches and keeps cfg's clear values; the memories are not written.
// Returns the words written: the clocks the RTL spends, ceil(W / DIM) x ceil(H / DIM).
uint64_t rs_clear(const fmt::cfg_t& cfg, FrameBuffer& fb);

// ---------------------------------------------------------------------------
// rs_tex_sample: the texture sampler (rtl/rs_tex_sample.sv, whose header states
// the arithmetic). Its steps, as its submodules compute them: rs_tex_addr
// (rtl/rs_tex_addr.sv: level, texel-space coordinate, wraps, banks),
// rs_tex_mem (the banks: TexMemory, model/tex_memory.hpp) and rs_tex_filter
// (rtl/rs_tex_filter.sv: the bilinear sums, the blend, the rounding).
//
// rs_tex_wrap: texel index i wrapped to [0, 2^log2_side) (Vulkan's repeat,
// clamp to edge, mirrored repeat).
int64_t rs_tex_wrap(fmt::tex_wrap_e mode, int64_t i, int log2_side);
// One level's footprint: texels (x[i], y[j]), weights a (of x[1]) and b (of y[1]).
struct TexFootprint {
  int level = 0;
  std::array<int64_t, 2> x{}, y{};
  uint32_t a = 0, b = 0;
};
// rs_tex_addr: the level(s) and footprint(s) of a request. levels = 2 for a
// trilinear sample with a non-zero mip weight f (level fp[1] weighted f, fp[0]
// 256 - f); otherwise fp[0] alone.
struct TexAddr {
  std::array<TexFootprint, 2> fp{};
  int levels = 1;
  uint32_t f = 0;
};
TexAddr rs_tex_addr(const fmt::tex_desc_t& d, const fmt::tex_req_t& req);
// The banks a footprint reads (bit b: bank b): each bank once, whatever the footprint.
unsigned rs_tex_banks_read(const TexFootprint& fp);
// rs_tex_filter: a channel's exact bilinear sum S = sum of t_ij wx_i wy_j
// (t[i + 2 j]: t[0] = (x0, y0), t[1] = (x1, y0), t[2] = (x0, y1), t[3] = (x1, y1)).
uint32_t rs_tex_bilinear_sum(const std::array<uint32_t, 4>& t, uint32_t a, uint32_t b);
// The channel out of one level's sum (s1 unused) or two: (T + 2^23) >> 24 with
// T = 256 s0, or (256 - f) s0 + f s1.
uint32_t rs_tex_blend(uint32_t s0, uint32_t s1, uint32_t f, bool two);
// rs_tex_filter: the RGBA8 of the footprints' texels (texels[level][q], q as
// above) with the weights of ad, every channel through the two above.
uint32_t rs_tex_filter(const std::array<std::array<uint32_t, 4>, 2>& texels, const TexAddr& ad);
// The whole sample: the filtered RGBA8 (R in bits 7:0), the texels read out of
// the banks and the clocks the request holds the address stage (1 or 2).
struct TexSample {
  uint32_t rgba = 0;
  uint32_t texels = 0;
  uint32_t clocks = 1;
};
TexSample rs_tex_sample(const TexMemory& mem, const fmt::tex_req_t& req);

// rs_texture (rtl/rs_texture.sv): a draw that textures (tex_combine != TexOff)
// gets u, v and lambda from rs_tex_coord with its tex state, the texel from
// rs_tex_sample with its sampler, and its colour rows from the combine
// (TexReplace: the texel; TexModulate: rs_tex_modulate() per channel); the
// other rows pass unchanged. A draw that does not: the fragment as it came
// (sample untouched).
fmt::frag_t rs_texture(const fmt::draw_state_t& st, const fmt::interp_frag_t& in, const TexMemory& mem,
                       TexSample* sample = nullptr);
// round(t c / 255) of two UNORM8 channels, exactly: x = t c + 128, (x + (x >> 8)) >> 8.
uint32_t rs_tex_modulate(uint32_t t, uint32_t c);

// ---------------------------------------------------------------------------
// rs_blend: the blending ALU (rtl/rs_blend.sv, whose header states the
// arithmetic): c = s f_src + d f_dst per channel, R, G, B with st.src_rgb /
// dst_rgb, A with src_a / dst_a, each factor a UNORM8 f standing for f / 255.
// rs_blend_factor: f of a factor (a_s, a_d: the source's and destination's alpha).
uint32_t rs_blend_factor(fmt::blend_factor_e f, uint32_t a_s, uint32_t a_d);
// x / 255 correctly rounded to nearest (no ties: 255 is odd), clamped to 255,
// for x in [0, 2 * 255^2]: y = x + 128, (y + (y >> 8) + (y >> 16)) >> 8.
uint32_t rs_blend_round(uint32_t x);
// One channel: rs_blend_round(s fs + d fd) of UNORM8 s, d and factors fs, fd.
uint32_t rs_blend_channel(uint32_t s, uint32_t fs, uint32_t d, uint32_t fd);
// The blend of two RGBA8 colours (R in bits 7:0); st.en = 0: the source unchanged.
uint32_t rs_blend(const fmt::blend_state_t& st, uint32_t src_rgba, uint32_t dst_rgba);
// rs_rop (rtl/rs_rop.sv): a fragment of a draw that blends, its colour rows
// blended with its pixel's colour in fb (the clear colour's channels where not
// written since the clear); any other fragment unchanged.
fmt::frag_t rs_rop(const fmt::draw_state_t& st, const fmt::frag_t& f, const FrameBuffer& fb);
// A blend state from its factors' codes (blend_factor_e values; codes beyond them act as BlendZero).
inline fmt::blend_state_t blend_state(bool en, int src_rgb, int dst_rgb, int src_a, int dst_a) {
  fmt::blend_state_t st;
  st.en = en;
  st.src_rgb = fmt::blend_factor_e(src_rgb);
  st.dst_rgb = fmt::blend_factor_e(dst_rgb);
  st.src_a = fmt::blend_factor_e(src_a);
  st.dst_a = fmt::blend_factor_e(dst_a);
  return st;
}


// ---------------------------------------------------------------------------
// rs_shade: the fragment shading unit (rtl/rs_shade.sv, whose header states the
// arithmetic and its accuracy; the formats and constants: rtl/rs_formats.def,
// "Shading"). Its steps, as the RTL's stages compute them:
//
// 1 / sqrt(sq) of an integer sq >= 1: k = floor(floor(log2 sq) / 2), m = sq / 4^k in
// [1, 4) as Q2.SHADE_SQ_FRAC_BITS, y0 the SHADE_RSQ chord at m, y1 one Newton-Raphson
// step from it: 1 / sqrt(sq) = y1 2^-(SHADE_RSQ_FRAC_BITS + k) (1 + e), |e| < 2^-25.
struct ShadeRsqrt {
  uint64_t m = 0;
  int k = 0;
  uint64_t y0 = 0, y1 = 0;
};
ShadeRsqrt rs_shade_rsqrt(uint64_t sq);
// A vector normalized: components x, y, z in Q1.SHADE_VEC_FRAC_BITS, signed.
using ShadeVec = std::array<int64_t, 3>;
// a = 2 u - D per component, then a / |a| by rs_shade_rsqrt(|a|^2), rounded to nearest by magnitude.
ShadeVec rs_shade_normalize(const fmt::shade_vec_t& v);
// The exact dot products of the normalized vectors (SHADE_DOT_FRAC_BITS fraction bits):
// N.L, N.V, N.(L + V) = N.L + N.V and |L + V|^2.
struct ShadeDots {
  int64_t nl = 0, nv = 0, nh = 0;
  uint64_t hh = 0;
  bool operator==(const ShadeDots&) const = default;
};
ShadeDots rs_shade_dots(const ShadeVec& n, const ShadeVec& l, const ShadeVec& v);
// max(N.L, 0) rounded to nearest in Q1.SHADE_NL_FRAC_BITS, at most 1.0; |N.V| likewise.
uint32_t rs_shade_nl(int64_t nl);
uint32_t rs_shade_abs_nv(int64_t nv);
// log2 x of an integer x > 0 (below 2^SHADE_LOG_IN_BITS) in 2^-SHADE_LOG_FRAC_BITS units:
// floor(log2 x) plus the SHADE_LOG2 chord over its mantissa.
int64_t rs_shade_log2(uint64_t x);
// t = -log2 x of x = N.H = nh / sqrt(hh) (dot units), in 2^-(SHADE_LOG_FRAC_BITS + 1)
// units, clamped to [0, 2^SHADE_POW_T_BITS): log2 hh + 2 SHADE_VEC_FRAC_BITS - 2 log2 nh.
uint64_t rs_shade_pow_t(int64_t nh, uint64_t hh);
// 2^-u, u in 2^-(SHADE_LOG_FRAC_BITS + 1) units, in Q1.SHADE_POW_FRAC_BITS: the SHADE_EXP2
// chord at u's fraction shifted right by floor(u) and rounded; 0 from floor(u) > 17 on.
uint32_t rs_shade_exp2(uint64_t u);
// max(N.H, 0)^shine in Q1.SHADE_POW_FRAC_BITS: 0 where nh <= 0 or hh < SHADE_HH_MIN,
// else rs_shade_exp2(shine rs_shade_pow_t(nh, hh)).
uint32_t rs_shade_pow(int64_t nh, uint64_t hh, uint32_t shine);
// A Phong channel: round(ka La + (kd nl + ks p) Le / 255) clamped to 255, every colour a
// UNORM8, nl and p in Q1.SHADE_NL_FRAC_BITS (X = 255 2^16 times that, X / 255 by its series).
uint32_t rs_shade_phong_channel(uint32_t ambient, uint32_t kd, uint32_t ks, uint32_t le, uint32_t nl, uint32_t p);
// What rs_shade computed on the way (Phong and toon; p is 0 in toon).
struct ShadeTrace {
  ShadeVec n{}, l{}, v{};
  ShadeDots dots;
  uint32_t nl = 0, nv = 0, p = 0;
};
// The shaded RGBA8 of a fragment (R in bits 7:0; alpha: the base's). ShadeGouraud (and the
// code not yet defined): base unchanged, nothing evaluated. ShadePhong: every channel by
// rs_shade_phong_channel() with kd the base's channel (kd_from_base) or the state's.
// ShadeToon: 0 where |N.V| < SHADE_TOON_EDGE, else kd where N.L > SHADE_TOON_LIT, else
// (kd + 1) >> 1.
uint32_t rs_shade(const fmt::shade_state_t& st, const fmt::shade_vec_t& n, const fmt::shade_vec_t& l,
                  const fmt::shade_vec_t& v, uint32_t base, ShadeTrace* trace = nullptr);
// The normal, light and view directions of a fragment: its rows SHADE_ROW_*
// (the table must have them), as rs_shading hands them to rs_shade.
struct ShadeVectors {
  fmt::shade_vec_t n, l, v;
};
ShadeVectors shade_vectors(const fmt::frag_t& f);
// rs_shading (rtl/rs_shading.sv): a fragment of a draw that shades per pixel
// (Phong, toon) with its colour rows R, G, B replaced by rs_shade's colour of
// its direction rows (SHADE_ROW_*) and colour rows; any other fragment unchanged.
fmt::frag_t rs_shading(const fmt::draw_state_t& st, const fmt::frag_t& f);
// A shading state from its fields (colours as RGB8 words, R in the LSBs, as rgba8_t without A).
inline fmt::shade_state_t shade_state(fmt::shade_mode_e mode, bool kd_from_base, uint32_t shine, uint32_t ambient,
                                      uint32_t kd, uint32_t ks, uint32_t le) {
  auto rgb = [](uint32_t c) {
    constexpr int cb = int(fmt::COLOR_BITS);
    constexpr uint32_t m = (1u << cb) - 1;
    fmt::shade_rgb_t t;
    t.r = c & m;
    t.g = (c >> cb) & m;
    t.b = (c >> (2 * cb)) & m;
    return t;
  };
  fmt::shade_state_t st;
  st.mode = mode;
  st.kd_from_base = kd_from_base;
  st.shine = shine;
  st.ambient = rgb(ambient);
  st.kd = rgb(kd);
  st.ks = rgb(ks);
  st.le = rgb(le);
  return st;
}

}  // namespace rs
