// Tests 4 and 6: the top-left rule and coverage exactness.
//
// Reference: RefTri (prec_util.hpp), exact integer edge functions evaluated at
// every pixel centre of the box with the Direct3D 11 top-left rule written
// from its definition (third-vertex side tests), independently of rs_setup's
// bias-and-walker formulation. Directed cases also carry a hand-derived
// expected pixel set, so that the reference itself is checked.
#include "prec_util.hpp"

#include <map>
#include <set>

namespace rs::prec {
namespace {

std::string pixels_str(const std::vector<Pixel>& v, size_t max = 40) {
  std::string s;
  char buf[64];
  for (size_t i = 0; i < v.size() && i < max; ++i) {
    std::snprintf(buf, sizeof buf, "(%lld,%lld)", (long long)v[i].x, (long long)v[i].y);
    s += buf;
  }
  if (v.size() > max) s += "...";
  return s;
}

// The model's fragments must come top row first, left to right, once each,
// and equal the reference set.
size_t expect_coverage_exact(const cfg_t& cfg, const screen_tri_t& t, const std::string& what) {
  const std::vector<Pixel> m = model_coverage(cfg, t);
  for (size_t i = 1; i < m.size(); ++i) {
    EXPECT_TRUE(m[i - 1] < m[i]) << "fragment order/duplicate, " << what;
    if (!(m[i - 1] < m[i])) return 0;
  }
  const std::vector<Pixel> r = ref_coverage(cfg, t);
  if (m != r) {
    std::vector<Pixel> extra, missing;
    std::set_difference(m.begin(), m.end(), r.begin(), r.end(), std::back_inserter(extra));
    std::set_difference(r.begin(), r.end(), m.begin(), m.end(), std::back_inserter(missing));
    ADD_FAILURE() << what << "\n  " << t.describe() << "\n  model has " << m.size() << ", reference " << r.size()
                  << "; extra " << pixels_str(extra) << "; missing " << pixels_str(missing);
  }
  return m.size();
}

// All 6 orders of the vertices.
std::vector<screen_tri_t> permutations(const screen_tri_t& t) {
  std::vector<screen_tri_t> out;
  int p[3] = {0, 1, 2};
  do {
    screen_tri_t u = t;
    for (int i = 0; i < 3; ++i) u.v[i] = t.v[p[i]];
    out.push_back(u);
  } while (std::next_permutation(p, p + 3));
  return out;
}

// Checks a directed case: for every vertex order, model == reference == expected predicate.
void expect_directed(const cfg_t& cfg, const screen_tri_t& t, const std::function<bool(int64_t, int64_t)>& expected,
                     size_t expected_count, const std::string& name) {
  std::vector<Pixel> want;
  for (int64_t y = 0; y < int64_t(cfg.fb_h); ++y)
    for (int64_t x = 0; x < int64_t(cfg.fb_w); ++x)
      if (expected(x, y)) want.push_back({x, y});
  ASSERT_EQ(want.size(), expected_count) << name << ": hand-derived predicate";
  int k = 0;
  for (const screen_tri_t& u : permutations(t)) {
    const std::string what = name + " order " + std::to_string(k++);
    EXPECT_EQ(ref_coverage(cfg, u), want) << what << " (reference) " << pixels_str(ref_coverage(cfg, u));
    EXPECT_EQ(model_coverage(cfg, u), want) << what << " (model) " << pixels_str(model_coverage(cfg, u));
  }
}

int64_t P(int64_t pixel) { return centre(pixel); }  // a pixel centre, subpixels

TEST(PrecTopLeft, CentresOnTopAndLeftEdgesAreIn) {
  const cfg_t cfg = make_test_cfg(16, 16);
  // Right triangle (0.5,0.5) (4.5,0.5) (0.5,4.5): top edge y = 0.5 and left edge
  // x = 0.5 are in, the hypotenuse x + y = 5 (a right edge) is out. Vertex
  // (0,0) is on the top and the left edge: in; (4,0) and (0,4) are on the
  // right edge: out.
  expect_directed(cfg, stri(svtx(P(0), P(0)), svtx(P(4), P(0)), svtx(P(0), P(4))),
                  [](int64_t x, int64_t y) { return x + y < 4; }, 10, "top+left");
}

TEST(PrecTopLeft, CentresOnBottomAndRightEdgesAreOut) {
  const cfg_t cfg = make_test_cfg(16, 16);
  // (0.5,4.5) (4.5,4.5) (4.5,0.5): bottom edge y = 4.5 out, right edge x = 4.5
  // out, the hypotenuse (a left edge) in.
  expect_directed(cfg, stri(svtx(P(0), P(4)), svtx(P(4), P(4)), svtx(P(4), P(0))),
                  [](int64_t x, int64_t y) { return x + y >= 4 && x < 4 && y < 4; }, 6, "bottom+right");
}

TEST(PrecTopLeft, HorizontalTopAndBottomEdgesThroughCentres) {
  const cfg_t cfg = make_test_cfg(16, 16);
  // Apex up (4.5,0.5), base (0.5,4.5)-(8.5,4.5): the base is a bottom edge
  // (out), the left side in, the right side out; the apex is on a right edge (out).
  expect_directed(cfg, stri(svtx(P(4), P(0)), svtx(P(0), P(4)), svtx(P(8), P(4))),
                  [](int64_t x, int64_t y) { return y < 4 && x >= 4 - y && x <= 3 + y; }, 12, "bottom edge");
  // Apex down (4.5,4.5), base (0.5,0.5)-(8.5,0.5): the base is a top edge (in).
  expect_directed(cfg, stri(svtx(P(0), P(0)), svtx(P(8), P(0)), svtx(P(4), P(4))),
                  [](int64_t x, int64_t y) { return y <= 4 && x >= y && x <= 7 - y; }, 20, "top edge");
}

TEST(PrecTopLeft, VerticalLeftAndRightEdgesThroughCentres) {
  const cfg_t cfg = make_test_cfg(16, 16);
  // (0.5,0.5) (0.5,8.5) (4.5,4.5): the vertical edge is a left edge (in); the
  // two slanted edges are right edges (out), so (0,0) and (0,8) are out.
  expect_directed(cfg, stri(svtx(P(0), P(0)), svtx(P(0), P(8)), svtx(P(4), P(4))),
                  [](int64_t x, int64_t y) { return y > x && x + y < 8; }, 16, "left edge");
  // (8.5,0.5) (8.5,8.5) (4.5,4.5): the vertical edge is a right edge (out); the
  // slanted edges are left edges (in), so the apex (4,4) is in.
  expect_directed(cfg, stri(svtx(P(8), P(0)), svtx(P(8), P(8)), svtx(P(4), P(4))),
                  [](int64_t x, int64_t y) { return x <= 7 && y <= x && x + y >= 8; }, 16, "right edge");
}

TEST(PrecTopLeft, SamplesOnVertices) {
  const cfg_t cfg = make_test_cfg(8, 8);
  // A one-pixel triangle around a centre, and the centre exactly on each vertex
  // position in turn: a vertex sample is in only when both of its edges are
  // top or left.
  // (2.5,2.5) top-left corner of a right triangle going right and down: in.
  expect_directed(cfg, stri(svtx(P(2), P(2)), svtx(P(2) + 100, P(2)), svtx(P(2), P(2) + 100)),
                  [](int64_t x, int64_t y) { return x == 2 && y == 2; }, 1, "vertex top-left");
  // Same triangle, centre on the right-angle... at the far vertices: out.
  expect_directed(cfg, stri(svtx(P(2) - 100, P(2)), svtx(P(2), P(2)), svtx(P(2) - 100, P(2) + 100)),
                  [](int64_t, int64_t) { return false; }, 0, "vertex on top and right edges");
  expect_directed(cfg, stri(svtx(P(2), P(2) - 100), svtx(P(2) + 100, P(2)), svtx(P(2), P(2))),
                  [](int64_t, int64_t) { return false; }, 0, "vertex on left and bottom edges");
  // Apex of a downward wedge, on two left... (the right-edge-apex in the 'right edge' case above is in).
  // A vertex sample shared by a fan of 6 triangles around it: covered by exactly one.
  const int64_t cx = P(4), cy = P(4);
  const int64_t ring[6][2] = {{300, 0}, {150, 260}, {-150, 260}, {-300, 0}, {-150, -260}, {150, -260}};
  int covering = 0;
  for (int k = 0; k < 6; ++k) {
    const screen_tri_t t = stri(svtx(cx, cy), svtx(cx + ring[k][0], cy + ring[k][1]),
                                svtx(cx + ring[(k + 1) % 6][0], cy + ring[(k + 1) % 6][1]));
    const auto m = model_coverage(cfg, t);
    EXPECT_EQ(m, ref_coverage(cfg, t)) << k;
    covering += int(std::count(m.begin(), m.end(), Pixel{4, 4}));
  }
  EXPECT_EQ(covering, 1) << "the shared vertex sample must be covered exactly once";
}

// Two triangles sharing an edge that passes through many pixel centres:
// every sample on the shared edge is covered exactly once, whatever the
// vertex orders (all 6 x 6 combinations), and nothing is covered twice.
TEST(PrecTopLeft, SharedEdgeCoveredExactlyOnce) {
  const cfg_t cfg = make_test_cfg(64, 64);
  std::mt19937_64 rng(test_seed(0x7e7e0001));
  auto uni = [&](int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); };
  // Directions (in pixels) of shared edges: axis-aligned, diagonal, steep and shallow.
  const int64_t dirs[][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}, {2, 1}, {1, 2}, {-1, 3}, {3, -2}, {5, 1}, {-1, 0}, {0, -1}};
  uint64_t edge_samples = 0, pairs = 0;
  for (const auto& d : dirs) {
    for (int rep = 0; rep < 6; ++rep) {
      const int64_t len = std::max<int64_t>(1, 40 / std::max(std::abs(d[0]), std::abs(d[1])));
      const int64_t k = uni(2, len);
      // P at a pixel centre such that P + k d stays inside the viewport.
      int64_t px, py;
      do {
        px = uni(0, 63);
        py = uni(0, 63);
      } while (px + k * d[0] < 0 || px + k * d[0] > 63 || py + k * d[1] < 0 || py + k * d[1] > 63);
      const fmt::screen_vtx_t A = svtx(P(px), P(py)), B = svtx(P(px + k * d[0]), P(py + k * d[1]));
      // Third vertices on either side of the line, arbitrary subpixel positions.
      const int64_t nx = -d[1], ny = d[0];  // a normal
      auto third = [&](int s) {
        const double t = double(uni(-20, 120)) / 100.0, off = double(uni(64, 3000)) * s;
        const double len2 = std::sqrt(double(nx * nx + ny * ny));
        return svtx(int64_t(A.x + t * (B.x - A.x) + off * nx / len2), int64_t(A.y + t * (B.y - A.y) + off * ny / len2));
      };
      const screen_tri_t t1 = stri(A, B, third(+1), 1), t2 = stri(B, A, third(-1), 2);
      ++pairs;
      std::vector<std::vector<Pixel>> cov1, cov2;
      for (const auto& u : permutations(t1)) cov1.push_back(model_coverage(cfg, u));
      for (const auto& u : permutations(t2)) cov2.push_back(model_coverage(cfg, u));
      const auto r1 = ref_coverage(cfg, t1), r2 = ref_coverage(cfg, t2);
      for (const auto& c : cov1) ASSERT_EQ(c, r1) << t1.describe();
      for (const auto& c : cov2) ASSERT_EQ(c, r2) << t2.describe();
      for (const auto& c1 : cov1)
        for (const auto& c2 : cov2) {
          std::map<std::pair<int64_t, int64_t>, int> count;
          for (const Pixel& p : c1) ++count[{p.x, p.y}];
          for (const Pixel& p : c2) ++count[{p.x, p.y}];
          for (const auto& [pix, n] : count) ASSERT_EQ(n, 1) << "pixel covered twice " << pix.first << "," << pix.second;
          // Samples strictly between the end points of the shared edge.
          for (int64_t j = 1; j < k; ++j) {
            const auto it = count.find({px + j * d[0], py + j * d[1]});
            ASSERT_TRUE(it != count.end()) << "shared-edge sample not covered: " << px + j * d[0] << ","
                                           << py + j * d[1] << " " << t1.describe() << " | " << t2.describe();
          }
        }
      edge_samples += uint64_t(k - 1);
    }
  }
  std::printf("[top-left] %llu shared edges, %llu samples on them, each covered exactly once in 36 vertex orders\n",
              (unsigned long long)pairs, (unsigned long long)edge_samples);
}

// A square (axis-aligned, corners anywhere on the subpixel grid) split into 2
// triangles along either diagonal, in every vertex order: each pixel whose
// centre is in the half-open square [x0, x1) x [y0, y1) exactly once, no other.
TEST(PrecTopLeft, SquareSplitIntoTwoTrianglesCoversEachPixelOnce) {
  const cfg_t cfg = make_test_cfg(40, 40);
  std::mt19937_64 rng(test_seed(0x7e7e0002));
  auto uni = [&](int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); };
  for (int n = 0; n < 300; ++n) {
    int64_t x0, y0, x1, y1;
    if (n < 100) {  // corners on pixel centres and pixel corners: many samples on the edges
      const int64_t g = n % 2 ? kHalf : kSub;
      x0 = uni(-4, 40) * g + (n % 4 < 2 ? kHalf : 0);
      y0 = uni(-4, 40) * g + (n % 4 < 2 ? kHalf : 0);
      x1 = x0 + uni(1, 30) * g;
      y1 = y0 + uni(1, 30) * g;
    } else {
      x0 = uni(-1000, 10000);
      y0 = uni(-1000, 10000);
      x1 = x0 + uni(1, 8000);
      y1 = y0 + uni(1, 8000);
    }
    const auto a = svtx(x0, y0), b = svtx(x1, y0), c = svtx(x1, y1), d = svtx(x0, y1);
    for (int diag = 0; diag < 2; ++diag) {
      const screen_tri_t t1 = diag ? stri(a, b, c) : stri(a, b, d);
      const screen_tri_t t2 = diag ? stri(a, c, d) : stri(b, c, d);
      for (const auto& u1 : permutations(t1))
        for (const auto& u2 : permutations(t2)) {
          std::vector<int> count(40 * 40, 0);
          for (const Pixel& p : model_coverage(cfg, u1)) ++count[p.y * 40 + p.x];
          for (const Pixel& p : model_coverage(cfg, u2)) ++count[p.y * 40 + p.x];
          for (int64_t y = 0; y < 40; ++y)
            for (int64_t x = 0; x < 40; ++x) {
              const bool in = x0 <= P(x) && P(x) < x1 && y0 <= P(y) && P(y) < y1;
              ASSERT_EQ(count[y * 40 + x], in ? 1 : 0)
                  << "pixel " << x << "," << y << " square " << x0 << "," << y0 << " - " << x1 << "," << y1
                  << " diag " << diag;
            }
        }
    }
  }
}

// Random convex quadrilaterals split along a diagonal: together they cover
// exactly the samples the quad covers under the same rule (an independent
// 4-edge test), once each.
TEST(PrecTopLeft, ConvexQuadSplitIsExact) {
  const cfg_t cfg = make_test_cfg(48, 48);
  std::mt19937_64 rng(test_seed(0x7e7e0003));
  auto uni = [&](int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); };
  int done = 0;
  while (done < 3000) {
    // Four points on a coarse grid (many samples exactly on edges), convex in order.
    const int64_t g = (done % 3 == 0) ? kHalf : (done % 3 == 1 ? 32 : 1);
    int64_t x[4], y[4];
    for (int i = 0; i < 4; ++i) {
      x[i] = uni(-8, 48 * kSub / g + 8) * g;
      y[i] = uni(-8, 48 * kSub / g + 8) * g;
    }
    // Convex and consistently oriented: all four turns have the same strict sign.
    int sgn = 0;
    bool convex = true;
    for (int i = 0; i < 4 && convex; ++i) {
      const int j = (i + 1) % 4, k = (i + 2) % 4;
      const i128 c = (i128(x[j]) - x[i]) * (y[k] - y[j]) - (i128(y[j]) - y[i]) * (x[k] - x[j]);
      const int s = c > 0 ? 1 : c < 0 ? -1 : 0;
      if (s == 0 || (sgn && s != sgn)) convex = false;
      sgn = s;
    }
    if (!convex) continue;
    // Self-intersecting "bowties" have turns of one sign too; require the diagonals to cross.
    auto side = [&](int a, int b, int p) {
      const i128 c = (i128(x[b]) - x[a]) * (y[p] - y[a]) - (i128(y[b]) - y[a]) * (x[p] - x[a]);
      return c > 0 ? 1 : -1;
    };
    if (side(0, 2, 1) == side(0, 2, 3) || side(1, 3, 0) == side(1, 3, 2)) continue;
    ++done;
    // Reference for the quad: the top-left rule on its 4 edges, the interior side
    // given by the vertex two steps ahead.
    auto quad_covers = [&](int64_t sx, int64_t sy) {
      for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4, o = (i + 2) % 4;
        const i128 ex = i128(x[j]) - x[i], ey = i128(y[j]) - y[i];
        const i128 e = ex * (sy - y[i]) - ey * (sx - x[i]);
        const i128 eo = ex * (y[o] - y[i]) - ey * (x[o] - x[i]);
        const i128 in = eo > 0 ? e : -e;
        if (in < 0) return false;
        if (in == 0) {
          bool tl;
          if (y[i] == y[j]) tl = y[o] > y[i];
          else {
            const i128 lhs = (i128(x[o]) - x[i]) * ey - (i128(y[o]) - y[i]) * ex;
            tl = ey > 0 ? lhs > 0 : lhs < 0;
          }
          if (!tl) return false;
        }
      }
      return true;
    };
    const int diag = done % 2;
    const auto v = [&](int i) { return svtx(x[i], y[i]); };
    const screen_tri_t t1 = diag ? stri(v(0), v(1), v(2)) : stri(v(0), v(1), v(3));
    const screen_tri_t t2 = diag ? stri(v(0), v(2), v(3)) : stri(v(1), v(2), v(3));
    std::vector<int> count(48 * 48, 0);
    const auto m1 = model_coverage(cfg, t1), m2 = model_coverage(cfg, t2);
    ASSERT_EQ(m1, ref_coverage(cfg, t1));
    ASSERT_EQ(m2, ref_coverage(cfg, t2));
    for (const Pixel& p : m1) ++count[p.y * 48 + p.x];
    for (const Pixel& p : m2) ++count[p.y * 48 + p.x];
    for (int64_t py = 0; py < 48; ++py)
      for (int64_t px = 0; px < 48; ++px)
        ASSERT_EQ(count[py * 48 + px], quad_covers(P(px), P(py)) ? 1 : 0)
            << "pixel " << px << "," << py << " quad " << t1.describe() << " + " << t2.describe();
  }
}

// Test 6: for random triangles, the fragments are exactly the reference set.
TEST(PrecCoverage, RandomTrianglesMatchExactReference) {
  std::mt19937_64 rng(test_seed(0xc0de0001));
  auto uni = [&](int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); };
  struct Kind {
    const char* name;
    int W, H, count;
  };
  const Kind kinds[] = {{"small", 64, 48, 20000}, {"grid-aligned", 64, 48, 20000}, {"medium", 640, 480, 1500},
                        {"guard band", 256, 192, 600}, {"slivers", 512, 512, 10000}, {"tiny", 16, 16, 20000},
                        {"wide", 4096, 4, 300}, {"tall", 4, 4096, 300}};
  uint64_t tris = 0, frags = 0, dropped = 0;
  for (const Kind& k : kinds) {
    const cfg_t cfg = make_test_cfg(k.W, k.H);
    const int64_t w = int64_t(k.W) * kSub, h = int64_t(k.H) * kSub;
    for (int n = 0; n < k.count; ++n) {
      screen_tri_t t;
      t.tri_id = uint64_t(n);
      const std::string kind = k.name;
      for (auto& v : t.v) {
        if (kind == "small" || kind == "medium") {
          v.x = uni(-w / 4, w + w / 4);
          v.y = uni(-h / 4, h + h / 4);
        } else if (kind == "grid-aligned") {  // on pixel centres / corners: ties everywhere
          v.x = uni(-4, 2 * k.W + 4) * kHalf;
          v.y = uni(-4, 2 * k.H + 4) * kHalf;
        } else if (kind == "guard band" || kind == "wide" || kind == "tall") {
          v.x = uni(-kGuard, kGuard - 1);
          v.y = uni(-kGuard, kGuard - 1);
        } else if (kind == "tiny") {
          v.x = (n % 64) * 64 + uni(0, 3 * kSub);
          v.y = (n / 64 % 64) * 64 + uni(0, 3 * kSub);
        }
      }
      if (kind == "slivers") {
        t.v[0] = svtx(uni(-w / 2, w + w / 2), uni(-h / 2, h + h / 2));
        t.v[1] = svtx(uni(-w / 2, w + w / 2), uni(-h / 2, h + h / 2));
        const int64_t s = uni(0, 1024);
        t.v[2] = svtx(t.v[0].x + (t.v[1].x - t.v[0].x) * s / 1024 + uni(-2, 2),
                      t.v[0].y + (t.v[1].y - t.v[0].y) * s / 1024 + uni(-2, 2));
      }
      for (auto& v : t.v) {
        v.x = std::clamp<int64_t>(v.x, -kGuard, kGuard - 1);
        v.y = std::clamp<int64_t>(v.y, -kGuard, kGuard - 1);
      }
      const auto c = rs_cull(draw_state_reset(), t);
      if (!c) {
        ++dropped;
        EXPECT_TRUE(ref_coverage(cfg, t).empty());
        continue;
      }
      ++tris;
      frags += expect_coverage_exact(cfg, t, std::string(k.name) + " #" + std::to_string(n));
      if (::testing::Test::HasFailure()) return;
    }
  }
  std::printf("[coverage] %llu random triangles (%llu zero-area dropped), %llu fragments, all equal to the exact "
              "reference\n",
              (unsigned long long)tris, (unsigned long long)dropped, (unsigned long long)frags);
}

// Culling does not change coverage: a back face rendered with culling off
// covers what the reference says; with culling on it is dropped entirely.
TEST(PrecCoverage, BackFacesAndCulling) {
  const cfg_t cfg = make_test_cfg(32, 32);
  const draw_state_t off = make_test_state(false), on = make_test_state(true);
  // Counter-clockwise in NDC = clockwise on screen (Y down) = negative screen area2: front.
  const screen_tri_t front = stri(svtx(P(2), P(2)), svtx(P(2), P(20)), svtx(P(25), P(10)));
  const screen_tri_t back = stri(svtx(P(2), P(2)), svtx(P(25), P(10)), svtx(P(2), P(20)));
  EXPECT_EQ(model_coverage(cfg, front, off), ref_coverage(cfg, front));
  EXPECT_EQ(model_coverage(cfg, back, off), ref_coverage(cfg, back));
  EXPECT_EQ(model_coverage(cfg, back, off), model_coverage(cfg, front, off));
  EXPECT_EQ(model_coverage(cfg, front, on), ref_coverage(cfg, front));
  EXPECT_TRUE(model_coverage(cfg, back, on).empty());
  EXPECT_FALSE(model_coverage(cfg, front, on).empty());
  // Front faces culled: the other way round.
  draw_state_t front_st = off;
  front_st.cull_mode = cull_mode_e::CullFront;
  EXPECT_TRUE(model_coverage(cfg, front, front_st).empty());
  EXPECT_EQ(model_coverage(cfg, back, front_st), ref_coverage(cfg, back));
}

}  // namespace
}  // namespace rs::prec
