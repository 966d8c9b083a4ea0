// Model of rtl/rs_cull.sv: face and zero-area culling.
#include "rs_cull.hpp"

#include <utility>

namespace rs {

std::optional<fmt::cull_tri_t> rs_cull(const fmt::draw_state_t& st, const fmt::screen_tri_t& tri, CullResult* why) {
  const int64_t dx1 = tri.v[1].x - tri.v[0].x, dy1 = tri.v[1].y - tri.v[0].y;
  const int64_t dx2 = tri.v[2].x - tri.v[0].x, dy2 = tri.v[2].y - tri.v[0].y;
  const int64_t area2 = dx1 * dy2 - dx2 * dy1;  // |area2| < 2^47 within the guard band
  CullResult r = CullResult::Kept;
  if (area2 == 0) r = CullResult::ZeroArea;
  // area2 > 0: a back face; area2 < 0: a front face.
  else if ((area2 > 0 && st.cull_mode == fmt::cull_mode_e::CullBack) ||
           (area2 < 0 && st.cull_mode == fmt::cull_mode_e::CullFront))
    r = CullResult::BackFace;
  if (why) *why = r;
  if (r != CullResult::Kept) return std::nullopt;
  fmt::cull_tri_t out;
  out.tri_id = tri.tri_id;
  out.v = tri.v;
  out.area2 = area2;
  if (area2 < 0) {  // a front face (counter-clockwise in NDC): one orientation for setup
    std::swap(out.v[1], out.v[2]);
    out.area2 = -area2;
  }
  return out;
}

}  // namespace rs
