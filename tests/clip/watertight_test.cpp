// Crack freedom: shared edges clipped to identical points, a clipped grid
// and a clipped mesh watertight at pixel level.
#include <gtest/gtest.h>

#include "clip_common.hpp"

namespace rs {
namespace {

using namespace clip_test;
using enum fmt::clip_plane_e;

// Crack freedom: two triangles sharing an edge, each stored in either
// direction and in every rotation, clip that edge to the same two points,
// bit for bit, and both outputs hold that edge.
TEST(Clip, SharedEdgeClipsToIdenticalPoints) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> U(-1, 1);
  std::uniform_int_distribution<uint64_t> C(0, kColorOne);
  const Persp cam(1.2, 1.5, 0.05, 30);
  size_t checked = 0, cut = 0;
  for (int it = 0; it < 4000; ++it) {
    auto point = [&] {
      // Camera space, from behind the eye to beyond the far plane, wide.
      return cam.clip(10 * U(rng), 10 * U(rng), -25 * (U(rng) + 0.9), {C(rng), C(rng), C(rng), C(rng)});
    };
    const Vtx A = point(), B = point(), P = point(), Q = point();
    const auto seg = clip_segment(A, B);
    std::vector<ClipOutcome> outs;
    for (const Tri& base : {tri(A, B, P), tri(B, A, Q), tri(A, P, B), tri(B, Q, A)})
      for (int rot = 0; rot < 3; ++rot) {
        Tri t = base;
        std::rotate(t.v.begin(), t.v.begin() + rot, t.v.end());
        outs.push_back(clip_checked(t));
      }
    if (!seg || same_pos(seg->first, seg->second)) continue;
    auto k = [](const Vtx& v) {
      return std::vector<int64_t>{v.x, v.y, v.z, v.w, int64_t(v.attr[fmt::ATTR_R]), int64_t(v.attr[fmt::ATTR_G]), int64_t(v.attr[fmt::ATTR_B]),
                                  int64_t(v.attr[fmt::ATTR_A])};
    };
    auto e = std::pair{k(seg->first), k(seg->second)};
    if (e.second < e.first) std::swap(e.first, e.second);
    cut += !(same_pos(seg->first, A) && same_pos(seg->second, B));
    for (const ClipOutcome& o : outs) {
      if (o.kind == ClipKind::Rejected) continue;  // the whole triangle is off screen
      ++checked;
      ASSERT_TRUE(edges(o).count(e)) << "iteration " << it << ": shared edge not in the output";
    }
  }
  EXPECT_GT(checked, 5000u);
  EXPECT_GT(cut, 1000u) << "the shared edges were clipped";
  std::cout << "shared edges: " << checked << " outputs checked, " << cut << " edges cut\n";
}

// A flat tessellated grid that spans the screen and reaches behind the eye,
// drawn by the model with culling off: every pixel is covered at most once,
// and every pixel whose centre sees the visible part of the plane (more than
// two pixels from the near-plane cut) exactly once.
// The pixel at (x, y) and its neighbours two pixels away, seen through
// hit(px, py, depth, u, v) (the ray through a screen point meets the grid's
// plane at `depth` along the view axis, at grid coordinates u, v): how many
// see the grid between fp and bp, how many do not, and how many see it in
// front of the near plane.
struct PixelView {
  int vis = 0, hidden = 0, behind_near = 0;
};
template <typename Hit>
PixelView classify_pixel(const Hit& hit, int x, int y, double fp, double bp, double u0, double u1, double v0,
                         double v1) {
  PixelView p;
  for (int dy = -2; dy <= 2; dy += 2)
    for (int dx = -2; dx <= 2; dx += 2) {
      double depth, gu, gv;
      const bool h = hit(x + 0.5 + dx, y + 0.5 + dy, depth, gu, gv);
      const bool on_grid = h && depth > 0 && gu > u0 && gu < u1 && gv > v0 && gv < v1;
      const bool in = on_grid && depth >= fp && depth <= bp;
      (in ? p.vis : p.hidden)++;
      p.behind_near += on_grid && depth < fp;
    }
  return p;
}

TEST(Clip, ClippedGridIsWatertight) {
  const int W = 320, H = 240;
  const double fp = 0.5, bp = 400, fov = 1.2, asp = double(W) / H;
  const Persp cam(fov, asp, fp, bp);
  fmt::cfg_t cfg;
  cfg.fb_w = W;
  cfg.fb_h = H;
  cfg.clear_depth = (1u << fmt::DEPTH_BITS) - 1;
  struct Plane {
    glm::dvec3 o, u, v;  // origin and the two grid directions, camera space
  };
  // Tilted planes whose near-plane cut crosses the screen; the grids run
  // 30 behind the eye to 120 in front and 80 to each side.
  const Plane planes[] = {
      // A floor a little below the view axis at the near distance.
      {{0, -0.15, -0.5}, glm::normalize(glm::dvec3(1, 0.1, 0.2)), glm::normalize(glm::dvec3(0, 0.05, -1))},
      // A slanted wall on the right, a ceiling rolled to the left.
      {{0.12, 0.05, -0.5}, glm::normalize(glm::dvec3(0.3, 1, 0.1)), glm::normalize(glm::dvec3(0.6, -0.1, -1))},
      {{-0.05, 0.1, -0.5}, glm::normalize(glm::dvec3(1, 0.4, -0.3)), glm::normalize(glm::dvec3(-0.2, 0.3, -1))},
  };
  for (size_t pi = 0; pi < std::size(planes); ++pi) {
    SCOPED_TRACE("plane " + std::to_string(pi));
    const Plane& pl = planes[pi];
    const glm::dvec3 u = pl.u, v = glm::normalize(pl.v - glm::dot(pl.v, u) * u);  // orthonormal
    // Graded: cells of about 0.1 around the plane's origin (at the near
    // distance on the view axis), growing geometrically to 80 at the sides,
    // 30 behind the eye and 120 in front, so that many triangles cross the
    // near plane on screen and the far ones are large.
    const int N = 32;
    const double u0 = -80, u1 = 80, v0 = -30, v1 = 120;
    auto graded = [&](int i, double lo, double hi) {
      const double t = 2.0 * i / N - 1, k = 6;
      return (t < 0 ? lo : hi) * std::expm1(k * std::fabs(t)) / std::expm1(k);
    };
    auto grid = [&](int i, int j) {
      const glm::dvec3 p = pl.o + graded(i, u0, u1) * u + graded(j, v0, v1) * v;
      return cam.clip(p.x, p.y, p.z, {uint64_t(i) << 18, uint64_t(j) << 18, 0, kColorOne});
    };
    ModelCore m(cfg);
    m.clear();
    uint64_t id = 0;
    size_t with_w_le_0 = 0;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        const Vtx a = grid(i, j), b = grid(i + 1, j), c = grid(i + 1, j + 1), e = grid(i, j + 1);
        // Alternate the diagonal and the vertex order, so shared edges are
        // stored both ways round and start anywhere.
        Tri t1 = (i + j) % 2 ? tri(a, b, c, id++) : tri(a, b, e, id++);
        Tri t2 = (i + j) % 2 ? tri(c, e, a, id++) : tri(e, b, c, id++);
        std::rotate(t1.v.begin(), t1.v.begin() + (i % 3), t1.v.end());
        std::rotate(t2.v.begin(), t2.v.begin() + (j % 3), t2.v.end());
        for (const Tri& t : {t1, t2}) {
          for (const Vtx& x : t.v) with_w_le_0 += x.w <= 0;
          m.draw(t);
        }
      }
    ASSERT_GT(with_w_le_0, 20u) << "the grid does not reach behind the eye";
    EXPECT_GT(m.counts().clip_clipped, 10u);
    EXPECT_EQ(m.counts().dropped_range, 0u);
    const Frame f = m.frame();

    // Where the ray through pixel centre (x, y) meets the plane: depth s along
    // the view axis (camera z = -s) and the grid coordinates, or nothing.
    const glm::dvec3 n = glm::cross(u, v);
    auto hit = [&](double px, double py, double& s, double& gu, double& gv) {
      const glm::dvec3 dir((2 * px / W - 1) * std::tan(fov / 2) * asp, (1 - 2 * py / H) * std::tan(fov / 2), -1);
      const double den = glm::dot(n, dir);
      if (std::fabs(den) < 1e-12) return false;
      s = glm::dot(n, pl.o) / den;
      const glm::dvec3 q = s * dir - pl.o;
      gu = glm::dot(q, u);
      gv = glm::dot(q, v);
      return true;
    };
    size_t interior = 0, outside = 0, cut = 0, over = 0, holes = 0, covered = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const uint32_t od = f.overdraw[size_t(f.index(x, y))];
        covered += od > 0;
        if (od > 1) ++over;
        // Classify by the pixel centre and its neighbours two pixels away.
        const auto [vis, hidden, behind_near] = classify_pixel(hit, x, y, fp, bp, u0, u1, v0, v1);
        cut += behind_near == 9;
        if (vis == 9) {
          ++interior;
          if (od != 1) ++holes;
        } else if (hidden == 9) {
          ++outside;
          EXPECT_EQ(od, 0u) << "pixel " << x << "," << y << " drawn where the plane is not visible";
        }
      }
    EXPECT_EQ(over, 0u) << "pixels drawn twice";
    EXPECT_EQ(holes, 0u) << "holes in the interior";
    EXPECT_GT(interior, size_t(W * H / 20));
    EXPECT_GT(cut, size_t(W * H / 20)) << "the near plane does not cut the plane on screen";
    std::cout << "grid " << pi << ": " << m.counts().clip_clipped << " clipped, " << with_w_le_0
              << " vertices with w <= 0; " << covered << " pixels covered, " << interior
              << " interior all covered once, " << outside << " empty where the plane is not visible (" << cut
              << " of them cut away by the near plane)\n";
  }
}

// A consistently oriented mesh (every triangle counter-clockwise, so each
// shared edge is stored one way round in one triangle and the other way in
// its neighbour, and Sutherland-Hodgman walks it inside-to-outside in one
// and outside-to-inside in the other) whose shared edges cross the W plane,
// the near plane and a guard-band plane, drawn by the model with culling
// off. ClippedGridIsWatertight's planes, 512 times smaller about the eye
// (the near plane at 2^-10, four times CLIP_W_MIN), as 64 long thin columns
// from a row 20000 behind the eye to 0.23 in front of it. Where a clipped
// edge ends depends on the direction it is clipped in only through t's
// floor to 32 fraction bits (2^-32 of the edge, along it) and rounding
// ties, which vanish on short edges and after the snapping to 1/256 pixel
// (ClippedGridIsWatertight cannot see them). Here they cannot hide: over
// the edges from the far row (2^34 LSB) that slide is several LSB at the W
// plane's crossing, which rounds across the edge differently, and the near
// crossing at w of about 1024 LSB turns one LSB across the edge into 0.15
// pixel on screen. Checked: each interior shared edge is in both
// neighbours' output clipped to the same two points, bit for bit; no pixel
// is covered twice; and every pixel whose centre and its neighbours two
// pixels away see the visible part of the plane is covered exactly once.
TEST(Clip, ClippedMeshOppositeEdgesIsWatertight) {
  const int W = 320, H = 240;
  const double s = 1.0 / 512;  // the scale of the scene against ClippedGridIsWatertight's
  const double fp = 0.5 * s, bp = 400 * s, fov = 1.2, asp = double(W) / H;
  ASSERT_GE(std::llround(fp * ONE), 4 * kWMin);
  const Persp cam(fov, asp, fp, bp);
  const fmt::cfg_t cfg = core_cfg(W, H);
  struct Plane {
    glm::dvec3 o, u, v;  // origin and the two grid directions, camera space
  };
  const Plane planes[] = {
      {{0, -0.15 * s, -0.5 * s}, glm::normalize(glm::dvec3(1, 0.1, 0.2)), glm::normalize(glm::dvec3(0, 0.05, -1))},
      {{0.12 * s, 0.05 * s, -0.5 * s}, glm::normalize(glm::dvec3(0.3, 1, 0.1)),
       glm::normalize(glm::dvec3(0.6, -0.1, -1))},
      {{-0.05 * s, 0.1 * s, -0.5 * s}, glm::normalize(glm::dvec3(1, 0.4, -0.3)),
       glm::normalize(glm::dvec3(-0.2, 0.3, -1))},
  };
  for (size_t pi = 0; pi < std::size(planes); ++pi) {
    SCOPED_TRACE("plane " + std::to_string(pi));
    const Plane& pl = planes[pi];
    const glm::dvec3 u = pl.u, v = glm::normalize(pl.v - glm::dot(pl.v, u) * u);  // orthonormal
    // Columns across u, rows along v: the first far behind the eye, the
    // second in front of the near plane, the rest ahead of it.
    const int N = 64;
    const double rows[] = {-20000, 6 * s, 12 * s, 24 * s, 48 * s, 96 * s, 120 * s};
    const int M = int(std::size(rows)) - 1;
    const double u0 = -8 * s, u1 = 8 * s, v0 = rows[0], v1 = rows[M];
    std::vector<Vtx> vert;
    for (int j = 0; j <= M; ++j)
      for (int i = 0; i <= N; ++i) {
        const glm::dvec3 p = pl.o + (u0 + (u1 - u0) * i / N) * u + rows[j] * v;
        vert.push_back(cam.clip(p.x, p.y, p.z, {uint64_t(i) << 17, uint64_t(j) << 20, 0, kColorOne}));
      }
    auto at = [&](int i, int j) { return j * (N + 1) + i; };
    // Two counter-clockwise triangles a quad (in u, v; the diagonal
    // alternates), each starting at another vertex.
    std::vector<std::array<int, 3>> mesh;
    for (int j = 0; j < M; ++j)
      for (int i = 0; i < N; ++i) {
        const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), e = at(i, j + 1);
        std::array<int, 3> t1 = (i + j) % 2 ? std::array{a, b, c} : std::array{a, b, e};
        std::array<int, 3> t2 = (i + j) % 2 ? std::array{a, c, e} : std::array{b, c, e};
        std::rotate(t1.begin(), t1.begin() + (i + 2 * j) % 3, t1.end());
        std::rotate(t2.begin(), t2.begin() + (2 * i + j + 1) % 3, t2.end());
        mesh.push_back(t1);
        mesh.push_back(t2);
      }
    // Every interior edge: once each way round.
    std::map<std::pair<int, int>, std::vector<size_t>> stored;  // directed edge -> triangles
    for (size_t k = 0; k < mesh.size(); ++k)
      for (int e = 0; e < 3; ++e) stored[{mesh[k][size_t(e)], mesh[k][size_t((e + 1) % 3)]}].push_back(k);
    ModelCore m(cfg);
    m.clear();
    std::vector<ClipOutcome> out;
    for (size_t k = 0; k < mesh.size(); ++k) {
      const Tri t = tri(vert[size_t(mesh[k][0])], vert[size_t(mesh[k][1])], vert[size_t(mesh[k][2])], k);
      out.push_back(rs_clipper(t));
      m.draw(t);
    }
    EXPECT_EQ(m.counts().dropped_range, 0u);
    size_t shared = 0, w_near_guard = 0, checked = 0, split = 0;
    for (const auto& [edge, tris] : stored) {
      ASSERT_EQ(tris.size(), 1u) << "a directed edge twice: not consistently oriented";
      if (edge.first > edge.second) continue;
      const auto back = stored.find({edge.second, edge.first});
      if (back == stored.end()) continue;  // the mesh's border
      ++shared;
      const size_t ta = tris[0], tb = back->second[0];
      if (out[ta].kind == ClipKind::Rejected && out[tb].kind == ClipKind::Rejected) continue;
      std::array<bool, kPlanes> cut{};
      const Vtx &A = vert[size_t(edge.first)], &B = vert[size_t(edge.second)];
      const auto seg = clip_segment(A, B, &cut);
      if (!seg || same_pos(seg->first, seg->second)) continue;
      const bool guard = cut[size_t(PlaneLeft)] || cut[size_t(PlaneRight)] || cut[size_t(PlaneBottom)] ||
                         cut[size_t(PlaneTop)];
      w_near_guard += cut[size_t(PlaneWMin)] && cut[size_t(PlaneNear)] && guard;
      // The one triangle stores it A -> B, the other B -> A; with one end
      // inside a plane and the other outside, one walks it in to out, the other out to in.
      const bool crossed = std::find(cut.begin(), cut.end(), true) != cut.end();
      auto k = [](const Vtx& x) {
        return std::vector<int64_t>{x.x, x.y, x.z, x.w, int64_t(x.attr[fmt::ATTR_R]), int64_t(x.attr[fmt::ATTR_G]), int64_t(x.attr[fmt::ATTR_B]),
                                    int64_t(x.attr[fmt::ATTR_A])};
      };
      auto e = std::pair{k(seg->first), k(seg->second)};
      if (e.second < e.first) std::swap(e.first, e.second);
      for (size_t t : {ta, tb}) {
        if (out[t].kind == ClipKind::Rejected) continue;
        checked += crossed;
        if (!edges(out[t]).count(e)) ++split;
      }
    }
    EXPECT_EQ(split, 0u) << "shared edges clipped to different points by the two neighbours";
    EXPECT_GT(w_near_guard, 40u) << "too few shared edges cross the W, near and guard-band planes";
    EXPECT_GT(checked, 100u);
    const Frame f = m.frame();

    const glm::dvec3 n = glm::cross(u, v);
    auto hit = [&](double px, double py, double& depth, double& gu, double& gv) {
      const glm::dvec3 dir((2 * px / W - 1) * std::tan(fov / 2) * asp, (1 - 2 * py / H) * std::tan(fov / 2), -1);
      const double den = glm::dot(n, dir);
      if (std::fabs(den) < 1e-12) return false;
      depth = glm::dot(n, pl.o) / den;
      const glm::dvec3 q = depth * dir - pl.o;
      gu = glm::dot(q, u);
      gv = glm::dot(q, v);
      return true;
    };
    size_t interior = 0, cut_away = 0, over = 0, holes = 0, drawn_outside = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const uint32_t od = f.overdraw[f.index(x, y)];
        over += od > 1;
        const auto [vis, hidden, behind_near] = classify_pixel(hit, x, y, fp, bp, u0, u1, v0, v1);
        cut_away += behind_near == 9;
        if (vis == 9) {
          ++interior;
          holes += od != 1;
        } else if (hidden == 9) {
          drawn_outside += od != 0;
        }
      }
    EXPECT_EQ(over, 0u) << "pixels drawn twice";
    EXPECT_EQ(holes, 0u) << "holes in the interior";
    EXPECT_EQ(drawn_outside, 0u) << "pixels drawn where the plane is not visible";
    EXPECT_GT(interior, size_t(W * H / 20));
    EXPECT_GT(cut_away, size_t(W * H / 20)) << "the near plane does not cut the plane on screen";
    std::cout << "mesh " << pi << ": " << shared << " shared edges, " << w_near_guard
              << " of them cut by the W, near and a guard-band plane; " << m.counts().clip_clipped
              << " triangles clipped; " << interior << " interior pixels covered once, " << over
              << " covered twice, " << holes << " holes\n";
  }
}

}  // namespace
}  // namespace rs
