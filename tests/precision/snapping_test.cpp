// Test 1: snapping in rs_viewport.
//
// Reference: the exact rational projection of the fixed-point clip input,
//   X = (x / w + 1) * W / 2 * 256      = (x + w) * 128 W / w        subpixels
//   Y = (1 - y / w) * H / 2 * 256      = (w - y) * 128 H / w        (row 0 at the top)
//   Z = (z / w + 1) / 2 * (2^24 - 1)   = (z + w) * (2^24 - 1) / (2 w)
// compared with __int128 cross-multiplication (no rounding anywhere): the
// model's value must be the round-half-up value floor(v + 1/2), hence within
// 1/2 of v. Acceptance must match the exact guard band [-8192, 8192) px and
// the depth range.
//
// End to end from float: the host quantizes x, y, z, w to 2^-20
// (to_hardware, round to nearest), then the hardware snaps. With
// ex = x_q - x_f and ew = w_q - w_f (|ex|, |ew| <= 2^-21),
//   x_q / w_q - x_f / w_f = (ex - (x_f / w_f) ew) / w_q   (exactly),
// so |X_snapped - X_float| <= 1/2 + 128 W |ex - ndc_x ew| / w_q
//                         <= 1/2 + W (1 + |ndc_x|) / (2^14 w_q)   subpixels,
// and |Z_snapped - Z_float| <= 1/2 + (2^24 - 1) / 2 * |ez - ndc_z ew| / w_q
//                         <= 1/2 + (2^24 - 1) (1 + |ndc_z|) / (2^22 w_q)  LSB.
// (For a vertex inside the view volume with w >= 1 on a 4096-wide viewport:
// X within 1 subpixel; Z within 0.5 + 8 LSB: the 20-bit clip input, not the
// snapping, limits depth precision.) The float reference is computed in long
// double (64-bit mantissa); its own error, below 2^-40 subpixel here, is
// covered by a 1e-9 slack.
#include "prec_util.hpp"

#include "host/to_hardware.hpp"

#include <cmath>

namespace rs::prec {
namespace {

struct ExactSnap {
  bool ok = false;  // the exact rounded values are all in range
  int64_t X = 0, Y = 0, Z = 0;
};

// floor(n / d) for d > 0.
i128 floor_div(i128 n, i128 d) {
  i128 q = n / d;
  if ((n % d != 0) && (n < 0)) --q;
  return q;
}

// Round-half-up of the exact projection, computed independently of the model:
// floor(num / w + 1/2) = floor((2 num + w) / (2 w)).
ExactSnap exact_snap(const cfg_t& cfg, const fmt::clip_vtx_t& v) {
  ExactSnap s;
  if (v.w <= 0) return s;
  const i128 x = v.x, y = v.y, z = v.z, w = v.w;
  const i128 nx = (x + w) * 128 * i128(cfg.fb_w);
  const i128 ny = (w - y) * 128 * i128(cfg.fb_h);
  const i128 nz2 = (z + w) * kDepthMax;  // Z = nz2 / (2 w)
  const i128 X = floor_div(2 * nx + w, 2 * w), Y = floor_div(2 * ny + w, 2 * w), Z = floor_div(nz2 + w, 2 * w);
  s.X = int64_t(X);
  s.Y = int64_t(Y);
  s.Z = int64_t(Z);
  s.ok = X >= -kGuard && X < kGuard && Y >= -kGuard && Y < kGuard && Z >= 0 && Z <= kDepthMax;
  return s;
}

// Checks one accepted vertex against the exact rational bounds directly.
void expect_snap_exact(const cfg_t& cfg, const fmt::clip_vtx_t& v, const fmt::screen_vtx_t& s,
                       const std::string& what) {
  const i128 x = v.x, y = v.y, z = v.z, w = v.w;
  const i128 nx = (x + w) * 128 * i128(cfg.fb_w);  // exact X = nx / w
  const i128 ny = (w - y) * 128 * i128(cfg.fb_h);  // exact Y = ny / w
  const i128 nz = (z + w) * kDepthMax;             // exact Z = nz / (2 w)
  // Within 1/2: |X w - nx| <= w / 2.
  EXPECT_LE(2 * (i128(s.x) * w - nx), w) << what;
  EXPECT_GE(2 * (i128(s.x) * w - nx), -w) << what;
  EXPECT_LE(2 * (i128(s.y) * w - ny), w) << what;
  EXPECT_GE(2 * (i128(s.y) * w - ny), -w) << what;
  EXPECT_LE(2 * (i128(s.attr[fmt::ATTR_Z]) * 2 * w - nz), 2 * w) << what;
  EXPECT_GE(2 * (i128(s.attr[fmt::ATTR_Z]) * 2 * w - nz), -2 * w) << what;
  // Round half up: X - 1/2 <= exact < X + 1/2, i.e. 2 X w - w <= 2 nx < 2 X w + w.
  EXPECT_TRUE(2 * i128(s.x) * w - w <= 2 * nx && 2 * nx < 2 * i128(s.x) * w + w) << what << " X=" << s.x;
  EXPECT_TRUE(2 * i128(s.y) * w - w <= 2 * ny && 2 * ny < 2 * i128(s.y) * w + w) << what << " Y=" << s.y;
  const i128 Z = s.attr[fmt::ATTR_Z];
  EXPECT_TRUE(2 * Z * w - w <= nz && nz < 2 * Z * w + w) << what << " Z=" << to_string(Z);
}

// Random clip vertices of several kinds, as raw fixed point.
struct VertexGen {
  std::mt19937_64 rng;
  explicit VertexGen(uint64_t seed) : rng(seed) {}
  int64_t uni(int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); }
  double unif(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

  // w: tiny (a few 2^-20), around 1, large (up to 2^18).
  int64_t pick_w() {
    switch (uni(0, 3)) {
      case 0: return uni(1, 64);
      case 1: return uni(int64_t(1) << 18, int64_t(1) << 22);
      case 2: return int64_t(std::ldexp(1.0, int(uni(0, 36))) * unif(1.0, 2.0));
      default: return uni(int64_t(1) << 36, (int64_t(1) << 37));
    }
  }
  // A coordinate c with c / w = ndc (rounded), clamped to the 40-bit input range.
  static int64_t coord(int64_t w, double ndc) {
    const double lim = std::ldexp(1.0, 39) - 1;
    return int64_t(std::nearbyint(std::clamp(double(w) * ndc, -lim, lim)));
  }
  fmt::clip_vtx_t vertex(const cfg_t& cfg) {
    fmt::clip_vtx_t v;
    v.w = pick_w();
    const int kind = int(uni(0, 3));
    // NDC extent of the guard band: X = -8192 px <=> ndc = -1 - 2 * 8192 / W.
    const double gx = 1.0 + 2.0 * fmt::GUARD_BAND_PIXELS / double(cfg.fb_w);
    const double gy = 1.0 + 2.0 * fmt::GUARD_BAND_PIXELS / double(cfg.fb_h);
    double nx, ny;
    if (kind == 0) {  // inside the view volume
      nx = unif(-1, 1);
      ny = unif(-1, 1);
    } else if (kind == 1) {  // anywhere in the guard band
      nx = unif(-gx, gx);
      ny = unif(-gy, gy);
    } else if (kind == 2) {  // near the guard band limits (some outside)
      nx = (uni(0, 1) ? 1 : -1) * gx * unif(0.999, 1.001);
      ny = (uni(0, 1) ? 1 : -1) * gy * unif(0.999, 1.001);
    } else {  // raw random bits for x, y of the same magnitude as w
      v.x = uni(-v.w, v.w) * uni(1, 3);
      v.y = uni(-v.w, v.w) * uni(1, 3);
      v.z = uni(-v.w, v.w);
      return v;
    }
    v.x = coord(v.w, nx);
    v.y = coord(v.w, ny);
    v.z = coord(v.w, unif(-1, 1));
    if (uni(0, 9) == 0) v.z = (uni(0, 1) ? v.w : -v.w);  // the depth range limits
    return v;
  }
};

TEST(PrecSnapping, RandomFixedPointVerticesAreCorrectlyRounded) {
  const int sizes[][2] = {{1, 1}, {2, 3}, {333, 217}, {640, 480}, {1920, 1080}, {4096, 4096}, {4096, 16}, {7, 4096}};
  VertexGen gen(test_seed(0x5eed0001));
  uint64_t accepted = 0, rejected = 0, tiny_w = 0, guard = 0;
  for (const auto& sz : sizes) {
    const cfg_t cfg = make_test_cfg(sz[0], sz[1]);
    for (int n = 0; n < 40000; ++n) {
      fmt::clip_tri_t t;
      t.tri_id = uint64_t(n);
      for (auto& v : t.v) v = gen.vertex(cfg);
      ExactSnap e[3];
      bool all_ok = true;
      for (int i = 0; i < 3; ++i) {
        e[i] = exact_snap(cfg, t.v[i]);
        all_ok = all_ok && e[i].ok;
      }
      const auto s = rs_viewport(cfg, t);
      ASSERT_EQ(s.has_value(), all_ok) << sz[0] << "x" << sz[1] << " " << t.describe();
      if (!s) {
        ++rejected;
        continue;
      }
      ++accepted;
      for (int i = 0; i < 3; ++i) {
        const std::string what = std::to_string(sz[0]) + "x" + std::to_string(sz[1]) + " " + t.v[i].describe();
        EXPECT_EQ(s->v[i].x, e[i].X) << what;
        EXPECT_EQ(s->v[i].y, e[i].Y) << what;
        EXPECT_EQ(int64_t(s->v[i].attr[fmt::ATTR_Z]), e[i].Z) << what;
        expect_snap_exact(cfg, t.v[i], s->v[i], what);
        for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
          if (attr_from_vertex(k) && fmt::ATTR_INTERP[k] == fmt::attr_interp_e::InterpLinear) {
            EXPECT_EQ(s->v[i].attr[k], t.v[i].attr[k]) << "row " << fmt::ATTR_NAME[k] << " passes unchanged";
          }
        if (t.v[i].w <= 64) ++tiny_w;
        if (std::abs(s->v[i].x) > 128 * int64_t(cfg.fb_w) * 2 || std::abs(s->v[i].y) > 128 * int64_t(cfg.fb_h) * 2)
          ++guard;
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
  std::printf("[snapping] triangles accepted %llu, rejected (out of range, exactly as predicted) %llu; "
              "accepted vertices with w <= 64 * 2^-20: %llu, far in the guard band: %llu\n",
              (unsigned long long)accepted, (unsigned long long)rejected, (unsigned long long)tiny_w,
              (unsigned long long)guard);
  EXPECT_GT(accepted, 100000u);
  EXPECT_GT(rejected, 1000u);
  EXPECT_GT(tiny_w, 1000u);
  EXPECT_GT(guard, 10000u);
}

// Exact ties (v = k + 1/2) round up, for X, Y and Z, positive and negative.
TEST(PrecSnapping, TiesRoundHalfUp) {
  const cfg_t cfg = make_test_cfg(640, 480);
  const int64_t W = 640, H = 480;
  for (int64_t X2 : {int64_t(-2 * kGuard - 1), int64_t(-7), int64_t(-1), int64_t(1), int64_t(3), int64_t(1001),
                     int64_t(2 * kGuard - 3)}) {
    // w = 256 W raw: X = (x + w) / 2, so x = X2 - w gives X = X2 / 2 (odd X2: a tie).
    fmt::clip_tri_t t;
    for (auto& v : t.v) {
      v.w = 256 * W;
      v.x = X2 - v.w;
      v.y = 0;
      v.z = 0;
    }
    const auto s = rs_viewport(cfg, t);
    ASSERT_TRUE(s) << X2;
    EXPECT_EQ(s->v[0].x, (X2 + 1) / 2) << "X = " << X2 << "/2 must round up";
  }
  for (int64_t Y2 : {int64_t(-2 * kGuard - 1), int64_t(-5), int64_t(-1), int64_t(1), int64_t(77),
                     int64_t(2 * kGuard - 3)}) {
    // w = 256 H: Y = (w - y) / 2; y = w - Y2.
    fmt::clip_tri_t t;
    for (auto& v : t.v) {
      v.w = 256 * H;
      v.y = v.w - Y2;
      v.x = 0;
      v.z = 0;
    }
    const auto s = rs_viewport(cfg, t);
    ASSERT_TRUE(s) << Y2;
    EXPECT_EQ(s->v[0].y, (Y2 + 1) / 2) << "Y = " << Y2 << "/2 must round up";
  }
  // z = 0: Z = (2^24 - 1) / 2 exactly, a tie, for any w.
  for (int64_t w : {int64_t(1), int64_t(2), int64_t(3), int64_t(1) << 20, (int64_t(1) << 38) + 12345}) {
    fmt::clip_tri_t t;
    for (auto& v : t.v) {
      v.w = w;
      v.x = v.y = v.z = 0;
    }
    const auto s = rs_viewport(cfg, t);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->v[0].attr[fmt::ATTR_Z], uint64_t(kDepthMax / 2 + 1)) << "w=" << w;
  }
}

// The guard band limits are exact: [-8192, 8192) px after rounding; depth [0, 2^24 - 1].
TEST(PrecSnapping, GuardBandAndDepthLimitsAreExact) {
  const int64_t W = 640, H = 480;
  const cfg_t cfg = make_test_cfg(int(W), int(H));
  // With w = 256 W (x) the snapped X is (x + w) / 2 rounded half up.
  auto with_x = [&](int64_t X2) {
    fmt::clip_tri_t t;
    for (auto& v : t.v) {
      v.w = 256 * W;
      v.x = X2 - v.w;
      v.y = 0;
      v.z = 0;
    }
    return rs_viewport(cfg, t);
  };
  EXPECT_TRUE(with_x(-2 * kGuard));           // exactly -8192 px
  EXPECT_TRUE(with_x(-2 * kGuard - 1));       // -8192 px - 1/2 subpixel rounds up to -8192 px
  EXPECT_FALSE(with_x(-2 * kGuard - 2));      // -8192 px - 1 subpixel
  EXPECT_TRUE(with_x(2 * kGuard - 2));        // 8192 px - 1 subpixel
  EXPECT_FALSE(with_x(2 * kGuard - 1));       // 8192 px - 1/2 subpixel rounds up to 8192 px
  EXPECT_FALSE(with_x(2 * kGuard));
  auto with_y = [&](int64_t Y2) {
    fmt::clip_tri_t t;
    for (auto& v : t.v) {
      v.w = 256 * H;
      v.y = v.w - Y2;
      v.x = 0;
      v.z = 0;
    }
    return rs_viewport(cfg, t);
  };
  EXPECT_TRUE(with_y(-2 * kGuard - 1));
  EXPECT_FALSE(with_y(-2 * kGuard - 2));
  EXPECT_TRUE(with_y(2 * kGuard - 2));
  EXPECT_FALSE(with_y(2 * kGuard - 1));
  // Depth: z = -w -> 0, z = w -> 2^24 - 1 exactly; one step beyond (|z| > w) is refused.
  for (int64_t w : {int64_t(1), int64_t(3), int64_t(1) << 20, int64_t(1) << 38}) {
    fmt::clip_tri_t t;
    for (auto& v : t.v) v = {0, 0, -w, w, {}};
    t.v[1].z = w;
    auto s = rs_viewport(cfg, t);
    ASSERT_TRUE(s) << w;
    EXPECT_EQ(s->v[0].attr[fmt::ATTR_Z], 0u);
    EXPECT_EQ(s->v[1].attr[fmt::ATTR_Z], uint64_t(kDepthMax));
    t.v[1].z = w + 1;
    // (z + w) D / (2w) = D + D / (2w): within rounding of D only when D / (2w) < 1/2.
    const bool in_range = i128(2 * w + 1) * kDepthMax + w < i128(2 * w) * (kDepthMax + 1);
    EXPECT_EQ(rs_viewport(cfg, t).has_value(), in_range) << w;
  }
  // w <= 0 is refused.
  fmt::clip_tri_t t;
  for (auto& v : t.v) v = {0, 0, 0, 1 << 20, {}};
  t.v[2].w = 0;
  EXPECT_FALSE(rs_viewport(cfg, t));
  t.v[2].w = -(1 << 20);
  EXPECT_FALSE(rs_viewport(cfg, t));
}

// End to end from float clip space through to_hardware.
TEST(PrecSnapping, FromFloatWithinHalfSubpixelPlusInputQuantization) {
  std::mt19937_64 rng(test_seed(0x5eed0002));
  auto unif = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const int sizes[][2] = {{640, 480}, {4096, 4096}, {333, 217}, {1, 1}};
  const long double q = std::ldexp(1.0L, -int(fmt::CLIP_FRAC_BITS));  // input step 2^-20
  const long double D = kDepthMax;
  long double max_dx = 0, max_dz = 0, max_qx = 0, max_dx_inside_w1 = 0, max_dz_inside_w1 = 0;
  uint64_t checked = 0, refused = 0;
  for (const auto& sz : sizes) {
    const int W = sz[0], H = sz[1];
    for (int n = 0; n < 30000; ++n) {
      ClipStream cs;
      cs.width = W;
      cs.height = H;
      ClipTriangle tri;
      const bool guard = n % 3 == 0;
      for (auto& v : tri.v) {
        // w log-uniform in [2^-12, 2^12]; NDC inside the volume, or out to the guard band.
        const float w = float(std::ldexp(unif(1.0, 2.0), int(unif(-12, 12))));
        const double gx = guard ? 1.0 + 2.0 * 8000 / W : 1.0, gy = guard ? 1.0 + 2.0 * 8000 / H : 1.0;
        v.pos = glm::vec4(float(unif(-gx, gx) * w), float(unif(-gy, gy) * w), float(unif(-1, 1) * w), w);
        v.rgba = glm::vec4(float(unif(0, 1)), float(unif(0, 1)), float(unif(0, 1)), 1.0f);
      }
      cs.tris.push_back(tri);
      const cfg_t cfg = make_cfg(cs);
      std::vector<fmt::clip_tri_t> hw;
      try {
        hw = triangles_of(to_hardware(cs, cfg));
      } catch (const InputRangeError&) {
        ++refused;  // beyond the clip-space input range: refused by the host, never wrapped
        continue;
      }
      const auto s = rs_viewport(cfg, hw[0]);
      if (!s) {
        // Outside the guard band after quantization (tiny w): refused by the viewport
        // unit (the exact rule is tested above), never wrapped.
        ++refused;
        continue;
      }
      for (int i = 0; i < 3; ++i) {
        const ClipVertex& f = tri.v[i];
        const fmt::clip_vtx_t& h = hw[0].v[i];
        const long double xf = f.pos.x, yf = f.pos.y, zf = f.pos.z, wf = f.pos.w;
        const long double ex = h.x * q - xf, ey = h.y * q - yf, ez = h.z * q - zf, ew = h.w * q - wf;
        const long double wq = h.w * q;
        // Quantization to 2^-20, round to nearest: at most half a step each.
        ASSERT_LE(std::fabs(ex), q / 2);
        ASSERT_LE(std::fabs(ey), q / 2);
        ASSERT_LE(std::fabs(ez), q / 2);
        ASSERT_LE(std::fabs(ew), q / 2);
        const long double nx = xf / wf, ny = yf / wf, nz = zf / wf;
        const long double Xf = (nx + 1) * 128 * W, Yf = (1 - ny) * 128 * H, Zf = (nz + 1) / 2 * D;
        const long double qx = 128 * W * std::fabs(ex - nx * ew) / wq;  // exact effect of the quantization
        const long double qy = 128 * H * std::fabs(ey - ny * ew) / wq;
        const long double qz = D / 2 * std::fabs(ez - nz * ew) / wq;
        // A-priori bounds from |e| <= 2^-21.
        const long double bx = W * (1 + std::fabs(nx)) / (16384 * wq);
        const long double by = H * (1 + std::fabs(ny)) / (16384 * wq);
        const long double bz = D * (1 + std::fabs(nz)) / (4194304 * wq);
        EXPECT_LE(qx, bx + 1e-12L);
        EXPECT_LE(qz, bz + 1e-12L);
        const long double dx = std::fabs(s->v[i].x - Xf), dy = std::fabs(s->v[i].y - Yf);
        const long double dz = std::fabs((long double)s->v[i].attr[fmt::ATTR_Z] - Zf);
        EXPECT_LE(dx, 0.5L + qx + 1e-9L) << W << "x" << H << " x=" << f.pos.x << " w=" << f.pos.w;
        EXPECT_LE(dy, 0.5L + qy + 1e-9L) << W << "x" << H << " y=" << f.pos.y << " w=" << f.pos.w;
        EXPECT_LE(dz, 0.5L + qz + 1e-9L) << W << "x" << H << " z=" << f.pos.z << " w=" << f.pos.w;
        EXPECT_LE(dx, 0.5L + bx + 1e-9L);
        EXPECT_LE(dy, 0.5L + by + 1e-9L);
        EXPECT_LE(dz, 0.5L + bz + 1e-9L);
        max_dx = std::max({max_dx, dx, dy});
        max_dz = std::max(max_dz, dz);
        max_qx = std::max({max_qx, qx, qy});
        if (!guard && wf >= 1) {
          max_dx_inside_w1 = std::max({max_dx_inside_w1, dx, dy});
          max_dz_inside_w1 = std::max(max_dz_inside_w1, dz);
          if (W == 4096) {
            EXPECT_LE(dx, 1.0L + 1e-9L);
          }
        }
        ++checked;
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
  std::printf("[snapping from float] %llu vertices (%llu triangles refused as out of range); "
              "max |X - X_float| = %.6Lf subpixel (max quantization term %.6Lf); "
              "inside the volume with w >= 1: max |X - X_float| = %.6Lf subpixel, max |Z - Z_float| = %.4Lf LSB; "
              "overall max |Z - Z_float| = %.4Lf LSB\n",
              (unsigned long long)checked, (unsigned long long)refused, max_dx, max_qx, max_dx_inside_w1,
              max_dz_inside_w1, max_dz);
  EXPECT_GT(checked, 100000u);
}

// Inputs on the fixed-point grid with exact NDC (as the fan scene uses): snapped exactly.
TEST(PrecSnapping, ExactlyRepresentableProjectionsSnapExactly) {
  for (const auto& sz : {std::array<int, 2>{640, 480}, {4096, 4096}, {333, 217}, {1, 1}}) {
    const int W = sz[0], H = sz[1];
    const cfg_t cfg = make_test_cfg(W, H);
    std::mt19937_64 rng(test_seed(0x5eed0003 + W));
    for (int n = 0; n < 2000; ++n) {
      fmt::clip_tri_t t;
      int64_t X[3], Y[3];
      for (int i = 0; i < 3; ++i) {
        X[i] = std::uniform_int_distribution<int64_t>(-kGuard, kGuard - 1)(rng);
        Y[i] = std::uniform_int_distribution<int64_t>(-kGuard, kGuard - 1)(rng);
        t.v[i] = clip_exact(X[i], Y[i], W, H, std::uniform_int_distribution<int64_t>(1, 16)(rng), 1, 2);
      }
      const auto s = rs_viewport(cfg, t);
      ASSERT_TRUE(s);
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s->v[i].x, X[i]);
        EXPECT_EQ(s->v[i].y, Y[i]);
        // z / w = 1/2: Z = 3/4 (2^24 - 1) = 12582911.25 -> 12582911.
        EXPECT_EQ(s->v[i].attr[fmt::ATTR_Z], uint64_t(12582911));
      }
    }
  }
}

}  // namespace
}  // namespace rs::prec
