// Model of rtl/rs_setup.sv: triangle setup, a culled triangle through its
// submodules as the RTL chains them: rs_setup_box (the box of pixel centres),
// rs_setup_edges (the edge walkers at its top row) and rs_setup_planes (the
// attribute planes), each with a model of its own.
#include "rs_setup.hpp"

#include "rs_setup_box.hpp"
#include "rs_setup_edges.hpp"
#include "rs_setup_planes.hpp"

namespace rs {

std::optional<fmt::setup_tri_t> rs_setup(const fmt::cfg_t& cfg, const fmt::cull_tri_t& tri, uint64_t attr_en) {
  using namespace fmt;
  const SetupBox box = rs_setup_box(cfg, tri.v);
  if (box.empty) return std::nullopt;
  setup_tri_t out;
  out.tri_id = tri.tri_id;
  out.x0 = uint64_t(box.x0);
  out.x1 = uint64_t(box.x1);
  out.y0 = uint64_t(box.y0);
  out.y1 = uint64_t(box.y1);
  const auto edges = rs_setup_edges(tri.v, box.y0);
  for (size_t e = 0; e < 3; ++e) out.edges[e] = edges[e];
  const auto planes = rs_setup_planes(tri.v, tri.area2, box.x0, box.y0, attr_en);
  for (size_t k = 0; k < size_t(NUM_ATTRS); ++k) out.plane[k] = planes[k];
  return out;
}

}  // namespace rs
