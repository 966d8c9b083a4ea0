// Unit bench: rs_clipper against the model rs_clipper(): the triangles it
// passes on (accepted ones unchanged, clipped ones as a fan with the parent's
// tri_id) bit for bit and in order, and for every input its outcome, named by
// the accept_o / reject_o / clip_o pulse of the clock it is taken. Random
// clip-space triangles: inside the guard band, outside one view-volume plane
// (also those still inside the guard band), behind the eye, across the far
// plane, across every plane at once, vertices on the planes, w = 0 and
// degenerate ones, vertices below the W plane (w < CLIP_W_MIN) and at the
// clip-space origin; random input gaps and output stalls; one accepted
// triangle per clock without them.
#include "bench_common.hpp"

namespace rs::bench {
namespace {

using ClipPlane = fmt::clip_plane_e;
using enum fmt::clip_plane_e;

constexpr unsigned kAccept = 1, kReject = 2, kClip = 4;  // event bits
constexpr int64_t kOne = int64_t(1) << fmt::CLIP_FRAC_BITS;
constexpr int64_t kWMin = fmt::CLIP_W_MIN;
constexpr uint64_t kAttrMask = (uint64_t(1) << fmt::VTX_ATTR_BITS) - 1;  // any vertex attribute bits
// The host's accepted input range: |coordinate| < 2^18 (two bits of headroom for x + 2 w).
constexpr int64_t kMax = (int64_t(1) << (fmt::CLIP_BITS - 2)) - 1;

StreamIo<fmt::clip_tri_t, fmt::clip_tri_t> clipper_io() {
  StreamIo<fmt::clip_tri_t, fmt::clip_tri_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::clip_tri_t* t) {
    u->clip_valid_i = valid;
    if (t) put(u->clip_tri_i, fmt::clip_beat_t::from_prim(*t));
  };
  io.in_ready = [](Units& u) { return bool(u->clip_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->clip_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->clip_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::clip_beat_t>(u->clip_tri_o).prim; };
  io.busy = [](Units& u) { return bool(u->clip_busy_o); };
  io.events = [](Units& u) {
    return (u->clip_accept_o ? kAccept : 0u) | (u->clip_reject_o ? kReject : 0u) | (u->clip_clip_o ? kClip : 0u);
  };
  io.on_clock = [](Units& u, bool, bool) -> std::string {
    const int n = int(u->clip_accept_o) + int(u->clip_reject_o) + int(u->clip_clip_o);
    if (n > 1) return "more than one of accept_o, reject_o, clip_o";
    if (n == 1 && !(u->clip_valid_i && u->clip_ready_o)) return "an outcome pulse without a triangle taken";
    return "";
  };
  return io;
}

int64_t clampc(double v) { return std::clamp<int64_t>(std::llround(v), -kMax, kMax); }

// Random values for the SrcVertex rows, in range (or, with wild, sometimes any
// bits); the SrcViewport slots, don't-care in, get a pattern of the vertex
// that the clipper must drop (it leaves them 0).
void set_attrs(fmt::clip_vtx_t& v, Rng& rng, bool wild) {
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
    if (!attr_from_vertex(k)) {
      v.attr[k] = uint64_t(v.x + 3 * v.w + int64_t(k)) & kAttrMask;
    } else if (wild) {
      v.attr[k] = rng() % 8 == 0 ? rng() & kAttrMask : rng() % (attr_vtx_one(k) + 1);
    } else {
      v.attr[k] = rng() % (attr_vtx_one(k) + 1);
    }
  }
}

fmt::clip_vtx_t vtx(Rng& rng, double w, double fx, double fy, double fz) {
  fmt::clip_vtx_t v;
  v.w = clampc(w * double(kOne));
  const double aw = std::fabs(double(v.w));
  v.x = clampc(fx * aw);
  v.y = clampc(fy * aw);
  v.z = clampc(fz * aw);
  set_attrs(v, rng, true);
  return v;
}

enum class Kind { Inside, Guard, OutsideOne, GuardOutside, Behind, Far, Everywhere, OnPlanes, Wild, Degenerate };

fmt::clip_tri_t random_tri(Rng& rng, Kind kind, uint64_t id) {
  auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto wpos = [&]() { return std::exp2(uni(-8.0, 16.0)); };
  fmt::clip_tri_t t;
  t.tri_id = id;
  const int axis = int(rng() % 3), side = rng() % 2 ? 1 : -1;
  for (int i = 0; i < 3; ++i) {
    double w = wpos(), f[3] = {uni(-1, 1), uni(-1, 1), uni(-1, 1)};
    switch (kind) {
      case Kind::Inside: break;
      case Kind::Guard:  // inside the guard band, some beyond the view volume
        f[0] = uni(-2, 2);
        f[1] = uni(-2, 2);
        break;
      case Kind::OutsideOne:  // all outside one view-volume plane, some beyond the guard band
        f[axis] = side * uni(1.0001, axis == 2 ? 3.0 : 6.0);
        break;
      case Kind::GuardOutside:  // all outside one view plane, all inside the guard band (x, y)
        f[axis == 2 ? 0 : axis] = side * uni(1.0001, 2.0);
        break;
      case Kind::Behind:  // some vertices behind the eye
        if (i == 0 || rng() % 3 == 0) w = -w;
        f[0] = uni(-3, 3);
        f[1] = uni(-3, 3);
        break;
      case Kind::Far:
        f[2] = uni(-0.5, 3);
        break;
      case Kind::Everywhere:  // a big triangle over the whole view volume
        w = std::exp2(uni(-2.0, 4.0));
        f[0] = uni(-8, 8);
        f[1] = uni(-8, 8);
        f[2] = uni(-3, 3);
        if (rng() % 4 == 0) w = -w;
        break;
      case Kind::OnPlanes: {  // coordinates exactly on the planes
        const double on[] = {-2, 2, -1, 1, 0};
        for (double& c : f)
          if (rng() % 2) c = on[rng() % 5];
        if (rng() % 2) f[2] = rng() % 2 ? 1.0 : -1.0;
        w = double(int64_t(1) << (rng() % 16));  // exact in fixed point
        break;
      }
      case Kind::Wild:
        w = (rng() % 4 == 0 ? -1.0 : 1.0) * wpos();
        for (double& c : f) c = uni(-20, 20);
        break;
      case Kind::Degenerate:
        break;
    }
    t.v[i] = vtx(rng, w, f[0], f[1], f[2]);
  }
  if (kind == Kind::Degenerate) {
    switch (rng() % 4) {
      case 0: t.v[1] = t.v[0]; t.v[2] = t.v[0]; break;              // one point
      case 1: t.v[2] = t.v[1]; break;                               // two equal vertices
      case 2: t.v[0].w = 0; t.v[0].x = t.v[0].y = t.v[0].z = 0; break;  // the eye itself
      default: t.v[1].w = 0; break;                                 // w = 0
    }
  }
  return t;
}

std::vector<fmt::clip_tri_t> vectors(uint64_t seed, int n) {
  Rng rng(seed);
  const Kind kinds[] = {Kind::Inside, Kind::Guard,      Kind::OutsideOne, Kind::GuardOutside, Kind::Behind,
                        Kind::Far,    Kind::Everywhere, Kind::OnPlanes,   Kind::Wild,         Kind::Degenerate};
  std::vector<fmt::clip_tri_t> v;
  for (int i = 0; i < n; ++i) {
    v.push_back(random_tri(rng, kinds[i % std::size(kinds)], v.size()));
    if (rng() % 4 == 0) {  // the same triangle the other way round: a shared edge clips the same
      fmt::clip_tri_t o = v.back();
      std::swap(o.v[1], o.v[2]);
      o.tri_id = v.size();
      v.push_back(o);
    }
  }
  // Scene-like triangles from the screen-space generator (mostly accepted).
  const fmt::cfg_t cfg = make_cfg(640, 480);
  for (int i = 0; i < n / 4; ++i) v.push_back(to_clip(random_screen_tri(rng, cfg, random_shape(rng)), cfg, v.size(), rng));
  return v;
}

class ClipperBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  Units u_;
  size_t clipped_ = 0;  // of the last run, by the model
  // check_rate: one accepted triangle a clock without stalls. mix: the
  // random vectors reach every outcome, and often.
  void run(const std::vector<fmt::clip_tri_t>& in, bool check_rate, bool mix = true) {
    std::vector<fmt::clip_tri_t> want;
    std::vector<Drop> want_events;
    int n[3] = {};
    for (size_t i = 0; i < in.size(); ++i) {
      const ClipOutcome o = rs::rs_clipper(in[i]);
      ++n[int(o.kind)];
      want_events.push_back(
          {i, o.kind == ClipKind::Accepted ? kAccept : o.kind == ClipKind::Rejected ? kReject : kClip});
      want.insert(want.end(), o.tris.begin(), o.tris.end());
    }
    if (!check_rate && mix) {
      EXPECT_GT(n[int(ClipKind::Accepted)], 100);
      EXPECT_GT(n[int(ClipKind::Rejected)], 100);
      EXPECT_GT(n[int(ClipKind::Clipped)], 300);
    }
    clipped_ = size_t(n[int(ClipKind::Clipped)]);
    RunLog<fmt::clip_tri_t> log = run_stream(u_, clipper_io(), in, GetParam(), DropOwner::Newest, want.size());
    expect_same_stream(want, log.out, "rs_clipper", log.ok);
    expect_same_drops(want_events, log.drops, "rs_clipper outcomes", log.ok);
    ASSERT_TRUE(log.ok);
    if (check_rate && GetParam().none()) {
      for (size_t i = 0; i < log.in_cycle.size(); ++i) ASSERT_EQ(log.in_cycle[i], i) << "one triangle a clock";
    }
  }
};

TEST_P(ClipperBench, RandomTriangles) { run(vectors(0xC119, 1500), false); }

// Draws: state tokens between the triangles, each with its rows. A token
// waits while the engine clips the triangle before it, leaves in order,
// unchanged, after that triangle's fan; the triangles behind it get its rows
// (0 for a disabled row, no interpolation at a crossing), bit for bit
// against the model. Outcome pulses are the triangles' alone.
TEST_P(ClipperBench, StateTokensBetweenTriangles) {
  Rng rng(0xC11A);
  const std::vector<fmt::clip_beat_t> in = with_tokens<fmt::clip_beat_t>(vectors(0xC11B, 400), rng, 3);
  std::vector<fmt::clip_beat_t> want;
  std::vector<Drop> want_events;
  fmt::draw_state_t st = draw_state_reset();
  size_t clipped = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    if (in[i].kind == fmt::beat_kind_e::BeatState) {
      st = in[i].state;
      want.push_back(in[i]);
      continue;
    }
    const ClipOutcome o = rs::rs_clipper(in[i].prim, st);
    clipped += o.kind == ClipKind::Clipped;
    want_events.push_back({i, o.kind == ClipKind::Accepted ? kAccept : o.kind == ClipKind::Rejected ? kReject : kClip});
    for (const auto& t : o.tris) want.push_back(fmt::clip_beat_t::from_prim(t));
  }
  EXPECT_GT(clipped, 100u);
  const StreamIo<fmt::clip_tri_t, fmt::clip_tri_t> prim_io = clipper_io();
  StreamIo<fmt::clip_beat_t, fmt::clip_beat_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::clip_beat_t* b) {
    u->clip_valid_i = valid;
    if (b) put(u->clip_tri_i, *b);
  };
  io.in_ready = prim_io.in_ready;
  io.drive_out_ready = prim_io.drive_out_ready;
  io.out_valid = prim_io.out_valid;
  io.out_beat = [](Units& u) { return get<fmt::clip_beat_t>(u->clip_tri_o); };
  io.busy = prim_io.busy;
  io.events = prim_io.events;
  RunLog<fmt::clip_beat_t> log = run_stream(u_, io, in, GetParam(), DropOwner::Newest, want.size());
  expect_same_stream(want, log.out, "rs_clipper with tokens", log.ok);
  expect_same_drops(want_events, log.drops, "rs_clipper outcomes", log.ok);
  ASSERT_TRUE(log.ok);
}

TEST_P(ClipperBench, AcceptedThroughput) {
  Rng rng(0xC11A);
  std::vector<fmt::clip_tri_t> in;
  while (in.size() < 300) {
    fmt::clip_tri_t t = random_tri(rng, rng() % 2 ? Kind::Inside : Kind::Guard, in.size());
    if (rs::rs_clipper(t).kind == ClipKind::Accepted) in.push_back(t);
  }
  run(in, true);
}

// ---------------------------------------------------------------------------
// The stiff and extreme cases of clipping, each its own bench: the RTL
// against the model bit for bit (the model's properties in these cases are
// tested in tests/clip).
// ---------------------------------------------------------------------------

fmt::clip_vtx_t fx(int64_t x, int64_t y, int64_t z, int64_t w, Rng& rng) {
  fmt::clip_vtx_t v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.w = w;
  set_attrs(v, rng, false);
  return v;
}
// From clip-space units.
fmt::clip_vtx_t fu(double x, double y, double z, double w, Rng& rng) {
  return fx(clampc(x * double(kOne)), clampc(y * double(kOne)), clampc(z * double(kOne)), clampc(w * double(kOne)),
            rng);
}
fmt::clip_tri_t mk(std::vector<fmt::clip_tri_t>& v, fmt::clip_vtx_t a, fmt::clip_vtx_t b, fmt::clip_vtx_t c) {
  fmt::clip_tri_t t;
  t.tri_id = v.size();
  t.v = {a, b, c};
  v.push_back(t);
  return t;
}
// Each triangle in its three rotations and the other way round.
void mk_all_orders(std::vector<fmt::clip_tri_t>& v, fmt::clip_vtx_t a, fmt::clip_vtx_t b, fmt::clip_vtx_t c) {
  mk(v, a, b, c);
  mk(v, b, c, a);
  mk(v, c, a, b);
  mk(v, a, c, b);
  mk(v, c, b, a);
  mk(v, b, a, c);
}
// A camera-space point through the lecture's perspective P (h = -z).
fmt::clip_vtx_t persp(double x, double y, double z, Rng& rng) {
  const double fp = 0.1, bp = 100, sy = 1 / std::tan(0.75), sx = sy * 0.75;
  return fu(x * sx, y * sy, -(fp + bp) / (bp - fp) * z - 2 * fp * bp / (bp - fp), -z, rng);
}

// Vertices behind the eye (h < 0): a perspective camera, one or two vertices behind it.
TEST_P(ClipperBench, BehindTheEye) {
  Rng rng(0xB1D);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<fmt::clip_tri_t> in;
  for (int k = 0; k < 150; ++k) {
    const double zb = u(0.05, 5), zf = -u(0.2, 20);
    const auto behind = persp(u(-8, 8), u(-8, 8), zb, rng);
    const auto b2 = k % 3 ? persp(u(-8, 8), u(-8, 8), zf, rng) : persp(u(-8, 8), u(-8, 8), u(0.05, 5), rng);
    mk(in, behind, b2, persp(u(-8, 8), u(-8, 8), zf * u(0.5, 2), rng));
  }
  run(in, false, false);
  EXPECT_GT(clipped_, 100u);
}

// h at and next to 0, the apex of the clip volume where every other plane
// meets, all below the W plane: coordinates of a few LSB (rejected), w = 0 on
// and off the apex, the ends of a near crossing that would round onto it.
TEST_P(ClipperBench, WNearZero) {
  Rng rng(0xA9E);
  std::vector<fmt::clip_tri_t> in;
  const auto a = fu(0.5, 0.5, 0.2, 1, rng), b = fu(-0.5, 0.25, -0.3, 1, rng);
  for (auto apex : {fx(0, 0, 0, 1, rng), fx(2, 2, -1, 1, rng), fx(3, 0, 0, 1, rng), fx(0, 0, 0, 0, rng),
                    fx(kOne, 0, 0, 0, rng), fx(0, -kOne, 0, 0, rng), fx(0, 0, kOne, 0, rng), fx(0, 0, -kOne, 0, rng)})
    mk_all_orders(in, apex, a, b);
  mk(in, fx(0, 0, 0, 1, rng), fx(0, 0, -1, -3, rng), a);
  std::uniform_int_distribution<int64_t> d(-4, 4);
  for (int k = 0; k < 200; ++k)
    mk(in, fx(d(rng), d(rng), d(rng), d(rng), rng), fx(d(rng), d(rng), d(rng), d(rng), rng),
       fx(d(rng), d(rng), d(rng), d(rng), rng));
  run(in, false, false);
  EXPECT_EQ(clipped_, 49u) << "every apex triangle clipped on the W plane, the tiny ones rejected";
}

// The origin (0, 0, 0, 0), on every plane but the W plane: with two vertices
// in view, and in the triangle (-0.5, -0.5, 0, 1), (0, 0, 0, 0), (0.5, -0.5, 0, 1)
// of zero visible area, in every vertex order: clipped on the W plane.
TEST_P(ClipperBench, OriginVertex) {
  Rng rng(0x0819);
  std::vector<fmt::clip_tri_t> in;
  mk_all_orders(in, fx(0, 0, 0, 0, rng), fu(0.5, 0.5, 0.2, 1, rng), fu(-0.5, 0.25, -0.3, 1, rng));
  mk_all_orders(in, fu(-0.5, -0.5, 0, 1, rng), fx(0, 0, 0, 0, rng), fu(0.5, -0.5, 0, 1, rng));
  run(in, false, false);
  EXPECT_EQ(clipped_, in.size());
}

// A triangle with visible area and one vertex below the W plane: two at
// w = 1 in view, the third the point at NDC (1, 1, 1) scaled by 2^-14 (and by
// 2^-13, 2^-16, 2^-20, the last one LSB), in every vertex order; then random
// triangles with one vertex within 300 LSB of the origin (w on either side
// of CLIP_W_MIN) and two in view.
TEST_P(ClipperBench, VertexBelowWMin) {
  Rng rng(0xB31);
  std::vector<fmt::clip_tri_t> in;
  const auto a = fu(-0.8, -0.6, 0.2, 1, rng), b = fu(0.6, -0.9, -0.3, 1, rng);
  for (int e : {13, 14, 16, 20}) {
    const int64_t k = kOne >> e;
    mk_all_orders(in, a, b, fx(k, k, k, k, rng));
  }
  const size_t directed = in.size();
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::uniform_int_distribution<int64_t> d(-300, 300);
  for (int n = 0; n < 200; ++n) {
    auto in_view = [&] {
      const double w = u(0.25, 4.25);
      return fu(w * u(-1, 1), w * u(-1, 1), w * u(-1, 1), w, rng);
    };
    mk(in, fx(d(rng), d(rng), d(rng), d(rng), rng), in_view(), in_view());
  }
  for (size_t i = 0; i < directed; ++i) ASSERT_EQ(rs::rs_clipper(in[i]).kind, ClipKind::Clipped);
  for (const auto& t : in)
    for (const auto& o : rs::rs_clipper(t).tris)
      for (const auto& v : o.v) ASSERT_GE(v.w, kWMin);
  run(in, false, false);
  EXPECT_GT(clipped_, directed + 100);
}

// One vertex outside three planes at once (left, bottom, near: a corner of the volume).
TEST_P(ClipperBench, VertexOutsideThreePlanes) {
  Rng rng(0x3B1);
  std::vector<fmt::clip_tri_t> in;
  for (double w : {1.0, 0.01, 1000.0, 37.5})
    for (double s : {1.0, 1.5, 4.0})
      mk_all_orders(in, fu(-3 * s * w, -2.5 * s * w, -1.5 * s * w, w, rng), fu(0.5, 0.25, 0, 1, rng),
                    fu(0.25, 0.75, 0.5, 1.5, rng));
  run(in, false, false);
  EXPECT_EQ(clipped_, in.size());
}

// Slivers along each plane at a grazing angle: long edges whose ends are
// within 16 LSB of the plane, on both sides.
TEST_P(ClipperBench, GrazingSliver) {
  Rng rng(0x5117);
  std::uniform_int_distribution<int64_t> off(-16, 16);
  std::vector<fmt::clip_tri_t> in;
  mk(in, fx(2 * kOne - 1, 0, 0, kOne, rng), fx(2 * kOne + 1, kOne, kOne / 2, kOne, rng), fx(0, 0, 0, kOne, rng));
  for (int k = 0; k < 240; ++k) {
    const auto p = ClipPlane(k % fmt::CLIP_PLANES);
    const int64_t span = int64_t(1) << (10 + k % 26);
    std::uniform_int_distribution<int64_t> W(span / 2, span), A(-span / 4, span / 4);
    auto on_plane = [&](int64_t w, int64_t a, int64_t b, int64_t o) {
      const int64_t g = fmt::CLIP_GUARD;
      switch (p) {
        case PlaneWMin: return fx(a % kWMin, b % kWMin, (a - b) % kWMin, kWMin + o, rng);  // short, in view
        case PlaneNear: return fx(a, b, -w + o, w, rng);
        case PlaneFar: return fx(a, b, w - o, w, rng);
        case PlaneLeft: return fx(-g * w + o, a, b, w, rng);
        case PlaneRight: return fx(g * w - o, a, b, w, rng);
        case PlaneBottom: return fx(a, -g * w + o, b, w, rng);
        case PlaneTop: return fx(a, g * w - o, b, w, rng);
      }
      return fx(0, 0, 0, 0, rng);
    };
    auto v0 = on_plane(W(rng), A(rng), A(rng), off(rng)), v1 = on_plane(W(rng), A(rng), A(rng), off(rng));
    auto v2 = k % 2 ? fx(A(rng) / 2, A(rng) / 2, A(rng) / 2, W(rng), rng) : on_plane(W(rng), A(rng), A(rng), off(rng));
    mk(in, v0, v1, v2);
  }
  run(in, false, false);
  EXPECT_GT(clipped_, 60u);
}

// Coordinates at +-100000 (the Khronos conformance range) and at the host's
// limit 2^38 - 1 LSB in every sign combination.
TEST_P(ClipperBench, LargeCoordinates) {
  Rng rng(100000);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<fmt::clip_tri_t> in;
  for (int k = 0; k < 200; ++k) {
    fmt::clip_vtx_t v[3];
    for (auto& x : v) {
      const double w = 100000 * u(-1, 1);
      auto c = [&](double m) { return std::clamp(m * w * u(-1, 1) + 1000 * u(-1, 1), -100000.0, 100000.0); };
      x = fu(c(2.5), c(2.5), std::clamp(1.5 * w * u(-1, 1), -100000.0, 100000.0), w, rng);
    }
    mk(in, v[0], v[1], v[2]);
  }
  for (int mask = 0; mask < (1 << 12); mask += 37) {
    fmt::clip_vtx_t v[3];
    for (int i = 0; i < 3; ++i) {
      auto c = [&](int k) { return (mask >> (4 * i + k)) & 1 ? kMax : -kMax; };
      v[i] = fx(c(0) / (1 + i), c(1) / (2 - (i & 1)), c(2), c(3) / (1 + (i == 2)), rng);
    }
    mk(in, v[0], v[1], v[2]);
  }
  run(in, false, false);
  EXPECT_GT(clipped_, 100u);
}

// All three vertices exactly on one plane: near, far, the view volume's x and
// y planes (accepted unchanged) and the guard band's (rejected).
TEST_P(ClipperBench, TriangleOnAPlane) {
  Rng rng(0x0A9);
  std::vector<fmt::clip_tri_t> in;
  const double ws[3] = {1, 2.5, 0.75}, a[3] = {0.3, -0.6, 0.1}, b[3] = {-0.2, 0.4, 0.7};
  // Right and bottom on the view volume's plane (x = w, y = -w), left and
  // top on the guard band's (x = -2w, y = 2w), the W plane at w = CLIP_W_MIN.
  for (ClipPlane plane : {PlaneWMin, PlaneNear, PlaneFar, PlaneRight, PlaneBottom, PlaneLeft, PlaneTop}) {
    fmt::clip_vtx_t v[3];
    for (int i = 0; i < 3; ++i) {
      const double w = ws[i], p = a[i] * w, q = b[i] * w;
      switch (plane) {
        case PlaneWMin: v[i] = fx(std::llround(a[i] * kWMin), std::llround(b[i] * kWMin), 0, kWMin, rng); break;
        case PlaneNear: v[i] = fu(p, q, -w, w, rng); break;
        case PlaneFar: v[i] = fu(p, q, w, w, rng); break;
        case PlaneRight: v[i] = fu(w, p, q / 2, w, rng); break;
        case PlaneBottom: v[i] = fu(p, -w, q / 2, w, rng); break;
        case PlaneLeft: v[i] = fu(-2 * w, p, q / 2, w, rng); break;
        case PlaneTop: v[i] = fu(p, 2 * w, q / 2, w, rng); break;
      }
    }
    mk_all_orders(in, v[0], v[1], v[2]);
  }
  run(in, false, false);
}

// Degenerate triangles: equal vertices, collinear ones, across planes and behind the eye.
TEST_P(ClipperBench, DegenerateTriangles) {
  Rng rng(0xDE6);
  std::vector<fmt::clip_tri_t> in;
  const auto in1 = fu(0.3, 0.2, 0.1, 1, rng), in2 = fu(-0.4, 0.1, -0.5, 1.5, rng);
  for (auto out : {fu(0.5, -0.2, -3, -1, rng), fu(-5, 1, 0.2, 1, rng), fu(0.2, 0.3, 5, 2, rng)}) {
    fmt::clip_vtx_t mid = in1;
    mid.x = (in1.x + out.x) / 2;
    mid.y = (in1.y + out.y) / 2;
    mid.z = (in1.z + out.z) / 2;
    mid.w = (in1.w + out.w) / 2;
    mk_all_orders(in, out, out, in1);
    mk_all_orders(in, in1, in1, out);
    mk(in, out, out, out);
    mk(in, in1, in1, in1);
    mk_all_orders(in, in1, mid, out);
    mk_all_orders(in, in2, in1, in2);
  }
  run(in, false, false);
  EXPECT_GT(clipped_, 20u);
}

// The largest polygon of the six planes of w > 0: nine vertices, seven fan
// triangles (every plane but the W plane cuts).
TEST_P(ClipperBench, NineVerticesSevenTriangles) {
  Rng rng(0x9);
  std::vector<fmt::clip_tri_t> in;
  const double T[3][3] = {{1, -1, 0}, {0, 1, -1}, {-1, 0, 1}};
  for (double w : {1.0, 3.5, 1000.0, 0.001})
    for (double s : {1.75, 1.85, 1.95}) {
      fmt::clip_vtx_t v[3];
      for (int i = 0; i < 3; ++i) v[i] = fu(2 * s * T[i][0] * w, 2 * s * T[i][1] * w, s * T[i][2] * w, w, rng);
      mk_all_orders(in, v[0], v[1], v[2]);
    }
  size_t nine = 0;
  for (const auto& t : in) nine += rs::rs_clipper(t).tris.size() == 7;  // CLIP_MAX_VERTS - 3: W plane not cut
  EXPECT_EQ(nine, in.size()) << "every one reaches the maximum";
  run(in, false, false);
}

// The largest polygon with the W plane: ten vertices, eight fan triangles
// (every one of the seven planes cuts; tests/clip TenVerticesEightTriangles).
TEST_P(ClipperBench, TenVerticesEightTriangles) {
  Rng rng(0x10);
  std::vector<fmt::clip_tri_t> in;
  mk_all_orders(in, fx(17731, -17731, 0, 5103, rng), fx(0, 21433, -10716, 6168, rng), fx(-530, 0, 265, 152, rng));
  for (const auto& t : in) ASSERT_EQ(rs::rs_clipper(t).tris.size(), size_t(fmt::CLIP_MAX_VERTS - 2));
  run(in, false, false);
}

// Reject wins over accept: triangles inside the guard band but wholly beyond
// one view-volume plane are dropped, one a clock, in every vertex order.
TEST_P(ClipperBench, RejectWinsInsideTheGuardBand) {
  Rng rng(0x6B);
  std::vector<fmt::clip_tri_t> in;
  const double q[3][2] = {{1.5, 0}, {1.9, 0.5}, {1.2, -0.8}};
  for (ClipPlane p : {PlaneLeft, PlaneRight, PlaneBottom, PlaneTop}) {
    fmt::clip_vtx_t v[3];
    for (int i = 0; i < 3; ++i) {
      const double e = (p == PlaneRight || p == PlaneTop ? 1 : -1) * q[i][0], o = q[i][1];
      v[i] = p == PlaneLeft || p == PlaneRight ? fu(e, o, 0.1, 1, rng) : fu(o, e, 0.1, 1, rng);
    }
    mk_all_orders(in, v[0], v[1], v[2]);
  }
  for (const auto& t : in) {
    for (const auto& v : t.v)
      for (int p = 0; p < fmt::CLIP_PLANES; ++p)
        ASSERT_GE(rs::rs_clip_distance(ClipPlane(p), v), 0) << "in the guard band";
    ASSERT_EQ(rs::rs_clipper(t).kind, ClipKind::Rejected);
  }
  run(in, true, false);
}

// The model's outcomes at hand-checked triangles.
TEST(ClipperModel, Outcomes) {
  Rng rng(1);
  auto tri = [&](std::array<std::array<double, 4>, 3> p) {
    fmt::clip_tri_t t;
    for (int i = 0; i < 3; ++i) {
      t.v[i] = vtx(rng, p[i][3], 0, 0, 0);
      t.v[i].x = clampc(p[i][0] * double(kOne));
      t.v[i].y = clampc(p[i][1] * double(kOne));
      t.v[i].z = clampc(p[i][2] * double(kOne));
    }
    return t;
  };
  // Inside the view volume: accepted unchanged.
  EXPECT_EQ(rs::rs_clipper(tri({{{0, 0, 0, 1}, {0.5, 0, 0, 1}, {0, 0.5, 0.5, 1}}})).kind, ClipKind::Accepted);
  // Inside the guard band (|x| <= 2 w) but partly beyond the view volume: accepted.
  EXPECT_EQ(rs::rs_clipper(tri({{{1.5, 0, 0, 1}, {-1.9, 0, 0, 1}, {0, 2, 0, 1}}})).kind, ClipKind::Accepted);
  // All to the right of x = w, still inside the guard band: rejected (nothing of it is in view).
  EXPECT_EQ(rs::rs_clipper(tri({{{1.5, 0, 0, 1}, {1.9, 0.5, 0, 1}, {1.2, -0.5, 0, 1}}})).kind, ClipKind::Rejected);
  // One vertex behind the eye (outside far, inside near): clipped on the W
  // plane, then on the far plane, into two triangles, z = w on it.
  const ClipOutcome c = rs::rs_clipper(tri({{{0, 0, 0, 1}, {0.5, 0, 0, 1}, {0, 0.5, 2, -1}}}));
  EXPECT_EQ(c.kind, ClipKind::Clipped);
  ASSERT_EQ(c.tris.size(), 2u);
  size_t on_far = 0;
  for (const auto& t : c.tris)
    for (const auto& v : t.v) {
      on_far += rs::rs_clip_distance(PlaneFar, v) == 0;
      for (int p = 0; p < fmt::CLIP_PLANES; ++p)
        EXPECT_GE(rs::rs_clip_distance(ClipPlane(p), v), 0) << fmt::to_string(ClipPlane(p));
    }
  EXPECT_GT(on_far, 0u);
}

INSTANTIATE_TEST_SUITE_P(Stalls, ClipperBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
