// Model of rtl/rs_clipper.sv: outcodes, trivial accept and reject, and
// Sutherland-Hodgman clipping with a sequential divider for the crossings,
// plane by plane in the order of clip_plane_e (the W plane first).
#include "rs_clipper.hpp"
#include "rs_divider.hpp"

namespace rs {

namespace {

constexpr int DIV_QUO_W = fmt::CLIP_T_BITS + 1;

// A vertex as the clipper takes it: the slots of SrcViewport attributes and of
// the rows the draw disables are don't-care in, 0 out.
fmt::clip_vtx_t taken_vtx(fmt::clip_vtx_t v, const fmt::draw_state_t& st) {
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
    if (fmt::ATTR_SOURCE[k] != fmt::attr_source_e::SrcVertex || !attr_enabled(st, k)) v.attr[k] = 0;
  return v;
}

// The .def syntax has no shift: CLIP_W_MIN is written out, and held to its meaning here.
static_assert(fmt::CLIP_W_MIN == int64_t(1) << (fmt::CLIP_FRAC_BITS - 12), "CLIP_W_MIN is w = 2^-12");
static_assert(fmt::CLIP_PLANES == int(fmt::clip_plane_e::PlaneTop) + 1, "the planes are clip_plane_e's values");

}  // namespace

int64_t rs_clip_distance(fmt::clip_plane_e p, const fmt::clip_vtx_t& v) {
  using enum fmt::clip_plane_e;
  const int64_t g = fmt::CLIP_GUARD;
  switch (p) {
    case PlaneWMin: return v.w - fmt::CLIP_W_MIN;
    case PlaneNear: return v.z + v.w;
    case PlaneFar: return v.w - v.z;
    case PlaneLeft: return v.x + g * v.w;
    case PlaneRight: return g * v.w - v.x;
    case PlaneBottom: return v.y + g * v.w;
    case PlaneTop: return g * v.w - v.y;
  }
  return 0;  // not a plane (the RTL's default)
}

int64_t rs_view_distance(fmt::clip_plane_e p, const fmt::clip_vtx_t& v) {
  using enum fmt::clip_plane_e;
  switch (p) {
    case PlaneWMin: return v.w - fmt::CLIP_W_MIN;  // the same plane: nothing below it is drawn
    case PlaneNear: return v.z + v.w;
    case PlaneFar: return v.w - v.z;
    case PlaneLeft: return v.x + v.w;
    case PlaneRight: return v.w - v.x;
    case PlaneBottom: return v.y + v.w;
    case PlaneTop: return v.w - v.y;
  }
  return 0;
}

fmt::clip_vtx_t rs_clip_intersect(fmt::clip_plane_e p, const fmt::clip_vtx_t& in, const fmt::clip_vtx_t& out,
                                  const fmt::draw_state_t& st) {
  // t = d_in / (d_in - d_out) in [0, 1), CLIP_T_BITS fraction bits, from the
  // inside vertex: the same edge gives the same point whichever way it is stored.
  const int64_t di = rs_clip_distance(p, in), dout = rs_clip_distance(p, out);
  const DivResult t = rs_divider(i128(di) << fmt::CLIP_T_BITS, uint64_t(di - dout), DIV_QUO_W);
  auto lerp = [&](int64_t a, int64_t b) {
    return int64_t(a + ((i128(b - a) * t.quo + (i128(1) << (fmt::CLIP_T_BITS - 1))) >> fmt::CLIP_T_BITS));
  };
  fmt::clip_vtx_t r;
  r.x = lerp(in.x, out.x);
  r.y = lerp(in.y, out.y);
  r.z = lerp(in.z, out.z);
  r.w = lerp(in.w, out.w);
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)  // a disabled row is not interpolated
    r.attr[k] = fmt::ATTR_SOURCE[k] == fmt::attr_source_e::SrcVertex && attr_enabled(st, k)
                    ? uint64_t(lerp(int64_t(in.attr[k]), int64_t(out.attr[k])))
                    : 0;
  // The new vertex lies on the plane exactly: no drift to the wrong side.
  using enum fmt::clip_plane_e;
  const int64_t g = fmt::CLIP_GUARD;
  switch (p) {
    case PlaneWMin: r.w = fmt::CLIP_W_MIN; break;
    case PlaneNear: r.z = -r.w; break;
    case PlaneFar: r.z = r.w; break;
    case PlaneLeft: r.x = -g * r.w; break;
    case PlaneRight: r.x = g * r.w; break;
    case PlaneBottom: r.y = -g * r.w; break;
    case PlaneTop: r.y = g * r.w; break;
  }
  return r;
}

ClipOutcome rs_clipper(const fmt::clip_tri_t& in, const fmt::draw_state_t& st, bool trivial) {
  ClipOutcome o;
  fmt::clip_tri_t tri = in;
  for (auto& v : tri.v) v = taken_vtx(v, st);
  bool accept = true;
  for (int pi = 0; pi < fmt::CLIP_PLANES; ++pi) {
    const auto p = fmt::clip_plane_e(pi);
    bool all_out = true;
    for (const auto& v : tri.v) {
      if (rs_clip_distance(p, v) < 0) accept = false;
      if (rs_view_distance(p, v) >= 0) all_out = false;
    }
    if (all_out && trivial) {
      o.kind = ClipKind::Rejected;
      return o;
    }
  }
  if (accept && trivial) {
    o.kind = ClipKind::Accepted;
    o.tris.push_back(tri);
    return o;
  }
  o.kind = ClipKind::Clipped;
  std::vector<fmt::clip_vtx_t> poly(tri.v.begin(), tri.v.end()), next;
  for (int pi = 0; pi < fmt::CLIP_PLANES; ++pi) {
    const auto p = fmt::clip_plane_e(pi);
    bool any_out = false;
    for (const auto& v : poly) any_out = any_out || rs_clip_distance(p, v) < 0;
    if (!any_out) continue;
    next.clear();
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
      const fmt::clip_vtx_t& cur = poly[i];
      const fmt::clip_vtx_t& nxt = poly[(i + 1) % n];
      const bool cin = rs_clip_distance(p, cur) >= 0, nin = rs_clip_distance(p, nxt) >= 0;
      if (cin) next.push_back(cur);
      if (cin != nin) {
        next.push_back(cin ? rs_clip_intersect(p, cur, nxt, st) : rs_clip_intersect(p, nxt, cur, st));
        ++o.crossings;
      }
    }
    poly.swap(next);
    if (poly.size() < 3) return o;  // nothing left inside
  }
  for (size_t k = 1; k + 1 < poly.size(); ++k) {
    fmt::clip_tri_t t;
    t.tri_id = tri.tri_id;
    t.v = {poly[0], poly[k], poly[k + 1]};
    o.tris.push_back(t);
  }
  return o;
}

}  // namespace rs
