// The model of rtl/rs_clipper.sv: homogeneous clipping (outcodes, trivial
// accept and reject, Sutherland-Hodgman plane by plane).
#pragma once

#include <cstdint>
#include <vector>

#include "rs_common.hpp"

namespace rs {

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

}  // namespace rs
