// The clipper's trivial accept and reject, inside and outside the guard band.
#include <gtest/gtest.h>

#include "clip_common.hpp"

namespace rs {
namespace {

using namespace clip_test;
using enum fmt::clip_plane_e;

// Trivial accept, trivial reject and the guard band.
TEST(Clip, TrivialAcceptPassesUnchanged) {
  Tri t = tri(vu(0.1, 0.2, 0.3, 1), vu(-0.5, 0.4, -0.2, 2), vu(0.3, -0.7, 0.9, 1));
  for (size_t c = 0; c < 4; ++c) t.v[1].attr[COLOR_ROWS[c]] = c + 1;
  const ClipOutcome o = clip_checked(t);
  EXPECT_EQ(o.kind, ClipKind::Accepted);
  ASSERT_EQ(o.tris.size(), 1u);
  EXPECT_EQ(o.tris[0], t);
  EXPECT_EQ(o.crossings, 0);
}

TEST(Clip, TrivialRejectBeyondAViewPlaneInsideTheGuardBand) {
  // All three at 1 < x/w <= 2: inside the guard band, outside the right view
  // plane: nothing of it is in view, so reject wins over accept (in the RTL
  // too: tests/rtl/clipper_test.cpp, RejectWinsInsideTheGuardBand).
  for (ClipPlane p : {PlaneLeft, PlaneRight, PlaneBottom, PlaneTop}) {
    Tri t;
    const double q[3][2] = {{1.5, 0}, {1.9, 0.5}, {1.2, -0.8}};
    for (int i = 0; i < 3; ++i) {
      const double e = (p == PlaneRight || p == PlaneTop ? 1 : -1) * q[i][0], o = q[i][1];
      t.v[size_t(i)] = p == PlaneLeft || p == PlaneRight ? vu(e, o, 0.1, 1) : vu(o, e, 0.1, 1);
    }
    for (const Vtx& v : t.v) {
      ASSERT_LT(rs_view_distance(p, v), 0);
      for (ClipPlane k : kAllPlanes) ASSERT_GE(d(k, v), 0) << "inside the guard band";
    }
    const ClipOutcome o = clip_checked(t);
    EXPECT_EQ(o.kind, ClipKind::Rejected) << name(p);
  }
  // Outside near (or far) with all three: rejected, whatever x and y.
  EXPECT_EQ(clip_checked(tri(vu(0, 0, -2, 1), vu(9, 0, -3, 2), vu(0, -9, -1.5, 1))).kind, ClipKind::Rejected);
  EXPECT_EQ(clip_checked(tri(vu(0, 0, 2, 1), vu(9, 0, 3, 2), vu(0, -9, 1.5, 1))).kind, ClipKind::Rejected);
  // Outside different view planes (left, right, top): not rejected.
  EXPECT_NE(clip_checked(tri(vu(-1.5, 0, 0, 1), vu(1.5, 0, 0, 1), vu(0, 1.5, 0, 1))).kind, ClipKind::Rejected);
}

TEST(Clip, PartlyOutsideTheViewInsideTheGuardBandIsAccepted) {
  // Corners beyond the screen (|x/w|, |y/w| up to 2) but inside the guard band.
  const Tri t = tri(vu(-2, -2, 0, 1), vu(3.9, -0.5, 0.5, 2), vu(0.2, 1.95, -0.9, 1));
  const ClipOutcome o = clip_checked(t);
  EXPECT_EQ(o.kind, ClipKind::Accepted);
  EXPECT_EQ(o.crossings, 0);
  // One LSB further out is clipped.
  Tri u = t;
  u.v[0].x -= 1;
  EXPECT_EQ(clip_checked(u).kind, ClipKind::Clipped);
}

}  // namespace
}  // namespace rs
