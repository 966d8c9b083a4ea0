// The rastersim reference model: the bit-exact C++ mirror of rtl/.
//
// One function per RTL unit, same name, same integer arithmetic at the same
// widths (wider intermediates are __int128 where the RTL uses more than 64
// bits). The model is transaction-level: it says what each unit emits, not
// when; the RTL harness checks every stream against it in order.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "frame.hpp"
#include "rs_formats.hpp"

namespace rs {

using i128 = __int128;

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
// keeping the parent's tri_id. Every vertex out has w >= CLIP_W_MIN.
enum class ClipKind { Accepted, Rejected, Clipped };
struct ClipOutcome {
  ClipKind kind = ClipKind::Accepted;
  std::vector<fmt::clip_tri_t> tris;  // what leaves the clipper, in order
  int crossings = 0;                  // intersections computed (divider uses)
};
ClipOutcome rs_clipper(const fmt::clip_tri_t& tri);
// Signed distance of v to clipping plane p (w - CLIP_W_MIN for PlaneWMin; the
// x, y planes at +-CLIP_GUARD w): inside when >= 0.
int64_t rs_clip_distance(fmt::clip_plane_e p, const fmt::clip_vtx_t& v);
// The same for the view-volume planes (x, y at +-w), used for trivial reject.
int64_t rs_view_distance(fmt::clip_plane_e p, const fmt::clip_vtx_t& v);
// The crossing of edge inside -> outside with plane p, exactly as the RTL computes it.
fmt::clip_vtx_t rs_clip_intersect(fmt::clip_plane_e p, const fmt::clip_vtx_t& in, const fmt::clip_vtx_t& out);

// rs_viewport: division, viewport, snapping. nullopt: dropped (w <= 0 or out of
// range); a defensive check, as nothing from rs_clipper is ever dropped.
std::optional<fmt::screen_tri_t> rs_viewport(const fmt::cfg_t& cfg, const fmt::clip_tri_t& tri);

// rs_cull: nullopt when culled (zero area, or back face with cfg.cull_back).
enum class CullResult { Kept, ZeroArea, BackFace };
std::optional<fmt::cull_tri_t> rs_cull(const fmt::cfg_t& cfg, const fmt::screen_tri_t& tri,
                                       CullResult* why = nullptr);

// rs_setup: nullopt when no pixel centre of the box lies in the viewport.
std::optional<fmt::setup_tri_t> rs_setup(const fmt::cfg_t& cfg, const fmt::cull_tri_t& tri);

// rs_span: the spans of a set-up triangle, top row first; appends to out.
// Returns the number of rows walked (the clocks the RTL spends).
uint64_t rs_span(const fmt::setup_tri_t& tri, std::vector<fmt::span_t>& out);

// rs_interp: the fragments of a span, left to right; appends to out.
void rs_interp(const fmt::span_t& span, std::vector<fmt::frag_t>& out);
// The interpolator's output rounding: round to nearest, clamp to [0, 2^bits - 1].
uint32_t rs_interp_to_unorm(int64_t v, int bits);

// The frame buffer memories, addressed y * MAX_FB_DIM + x as in the RTL.
struct FrameBuffer {
  std::vector<uint32_t> color;  // RGBA8, R in bits 7:0
  std::vector<uint32_t> depth;  // UNORM24
  FrameBuffer() : FrameBuffer(uint64_t(1) << fmt::FB_DIM_BITS) {}
  // Only the first rows rows (all a viewport of that height addresses).
  explicit FrameBuffer(uint64_t rows)
      : color(size_t(rows) << fmt::FB_DIM_BITS), depth(size_t(rows) << fmt::FB_DIM_BITS) {}
  static size_t addr(uint64_t x, uint64_t y) { return size_t((y << fmt::FB_DIM_BITS) | x); }
};

// rs_depth: the depth test; true when the fragment passes (and its depth is written).
bool rs_depth(const fmt::cfg_t& cfg, const fmt::frag_t& frag, FrameBuffer& fb);

// rs_color_write: writes the fragment's colour.
void rs_color_write(const fmt::frag_t& frag, FrameBuffer& fb);
uint32_t pack_rgba8(const fmt::frag_t& frag);

// rs_clear: fills both buffers over the viewport.
void rs_clear(const fmt::cfg_t& cfg, FrameBuffer& fb);

}  // namespace rs
