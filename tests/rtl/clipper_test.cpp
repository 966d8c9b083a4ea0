// Unit bench: rs_clipper against the model rs_clipper(): the triangles it
// passes on (accepted ones unchanged, clipped ones as a fan with the parent's
// tri_id) bit for bit and in order, and for every input its outcome, named by
// the accept_o / reject_o / clip_o pulse of the clock it is taken. Random
// clip-space triangles: inside the guard band, outside one view-volume plane
// (also those still inside the guard band), behind the eye, across the far
// plane, across every plane at once, vertices on the planes, w = 0 and
// degenerate ones; random input gaps and output stalls; one accepted triangle
// per clock without them.
#include "bench_common.hpp"

namespace rs::bench {
namespace {

constexpr unsigned kAccept = 1, kReject = 2, kClip = 4;  // event bits
constexpr int64_t kOne = int64_t(1) << fmt::CLIP_FRAC_BITS;
// The host's accepted input range: |coordinate| < 2^18 (two bits of headroom for x + 2 w).
constexpr int64_t kMax = (int64_t(1) << (fmt::CLIP_BITS - 2)) - 1;

StreamIo<fmt::clip_tri_t, fmt::clip_tri_t> clipper_io() {
  StreamIo<fmt::clip_tri_t, fmt::clip_tri_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::clip_tri_t* t) {
    u->clip_valid_i = valid;
    if (t) put(u->clip_tri_i, *t);
  };
  io.in_ready = [](Units& u) { return bool(u->clip_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->clip_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->clip_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::clip_tri_t>(u->clip_tri_o); };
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

fmt::clip_vtx_t vtx(Rng& rng, double w, double fx, double fy, double fz) {
  fmt::clip_vtx_t v;
  v.w = clampc(w * double(kOne));
  const double aw = std::fabs(double(v.w));
  v.x = clampc(fx * aw);
  v.y = clampc(fy * aw);
  v.z = clampc(fz * aw);
  for (auto& c : v.rgba) c = rng() % 8 == 0 ? rng() & 0xFFFFFF : rng() % ((uint64_t(255) << 16) + 1);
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
  void run(const std::vector<fmt::clip_tri_t>& in, bool check_rate) {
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
    if (!check_rate) {
      EXPECT_GT(n[int(ClipKind::Accepted)], 100);
      EXPECT_GT(n[int(ClipKind::Rejected)], 100);
      EXPECT_GT(n[int(ClipKind::Clipped)], 300);
    }
    RunLog<fmt::clip_tri_t> log = run_stream(u_, clipper_io(), in, GetParam(), DropOwner::Newest, want.size());
    expect_same_stream(want, log.out, "rs_clipper", log.ok);
    expect_same_drops(want_events, log.drops, "rs_clipper outcomes", log.ok);
    ASSERT_TRUE(log.ok);
    if (check_rate && GetParam().none()) {
      for (size_t i = 0; i < log.in_cycle.size(); ++i) ASSERT_EQ(log.in_cycle[i], i) << "one accepted triangle per clock";
    }
  }
};

TEST_P(ClipperBench, RandomTriangles) { run(vectors(0xC119, 1500), false); }

TEST_P(ClipperBench, AcceptedThroughput) {
  Rng rng(0xC11A);
  std::vector<fmt::clip_tri_t> in;
  while (in.size() < 300) {
    fmt::clip_tri_t t = random_tri(rng, rng() % 2 ? Kind::Inside : Kind::Guard, in.size());
    if (rs::rs_clipper(t).kind == ClipKind::Accepted) in.push_back(t);
  }
  run(in, true);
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
  // One vertex behind the eye: clipped at the near plane into two triangles, z = -w on it.
  const ClipOutcome c = rs::rs_clipper(tri({{{0, 0, 0, 1}, {0.5, 0, 0, 1}, {0, 0.5, 2, -1}}}));
  EXPECT_EQ(c.kind, ClipKind::Clipped);
  ASSERT_EQ(c.tris.size(), 2u);
  for (const auto& t : c.tris)
    for (const auto& v : t.v)
      for (int p = 0; p < fmt::CLIP_PLANES; ++p) EXPECT_GE(rs::rs_clip_distance(p, v), 0) << "plane " << p;
}

INSTANTIATE_TEST_SUITE_P(Stalls, ClipperBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
