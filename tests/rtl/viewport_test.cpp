// Unit bench: rs_viewport against the model rs_viewport(): the screen-space
// triangles bit for bit and in order, and the triangles it refuses (w <= 0,
// a vertex outside the guard band or the depth range, a quotient overflow)
// named by the drop pulse. Random clip-space triangles of every shape over
// several viewports, directed cases at the range limits and at rounding
// ties, random bit patterns; random input gaps and output stalls.
#include "bench_common.hpp"
#include "rs_qdiv.hpp"
#include "rs_recip.hpp"

namespace rs::bench {
namespace {

constexpr int64_t kOne = int64_t(1) << fmt::CLIP_FRAC_BITS;  // 1.0 in clip space
constexpr int64_t kG = int64_t(fmt::GUARD_BAND_PIXELS) << fmt::SUBPIX_BITS;
// rs_viewport is pipelined (docs/front-end.md): one triangle a clock, and a latency of the
// operand stage, the dividers (rs_qdiv at VP_QUO_BITS) and the output stage.
constexpr int kVpRecipBits = qdiv_default_recip_bits(fmt::VP_QUO_BITS);
constexpr uint64_t kLatency = 1 + uint64_t(qdiv_latency(kVpRecipBits, recip_default_table_bits(kVpRecipBits))) + 1;
static_assert(kLatency == 11, "README: 11 clocks from taking a triangle to offering it");

StreamIo<fmt::clip_tri_t, fmt::screen_tri_t> viewport_io() {
  StreamIo<fmt::clip_tri_t, fmt::screen_tri_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::clip_tri_t* t) {
    u->vp_valid_i = valid;
    if (t) put(u->vp_tri_i, *t);
  };
  io.in_ready = [](Units& u) { return bool(u->vp_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->vp_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->vp_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::screen_tri_t>(u->vp_tri_o); };
  io.busy = [](Units& u) { return bool(u->vp_busy_o); };
  io.events = [](Units& u) { return unsigned(u->vp_drop_o); };
  return io;
}

fmt::clip_vtx_t vtx(int64_t x, int64_t y, int64_t z, int64_t w) {
  fmt::clip_vtx_t v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.w = w;
  // Vertex rows get fixed values (0x123456, 0xFF0000, 0, 0xFFFFFF, ... in turn); the
  // SrcViewport slots, which rs_viewport must ignore, a pattern.
  const uint64_t vals[4] = {0x123456, 0xFF0000, 0, 0xFFFFFF};
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) v.attr[k] = attr_from_vertex(k) ? vals[k % 4] : 0xA5A5A5;
  return v;
}

fmt::clip_tri_t tri(uint64_t id, fmt::clip_vtx_t a, fmt::clip_vtx_t b, fmt::clip_vtx_t c) {
  fmt::clip_tri_t t;
  t.tri_id = id;
  t.v = {a, b, c};
  return t;
}

// Directed triangles for a 4096 x 4096 viewport, where with w = 1.0 the snapped
// X = floor((x + w + 1) / 2) and Y = floor((w - y + 1) / 2) exactly: x = 2 X - w
// and y = w - 2 Y give any X, Y.
std::vector<fmt::clip_tri_t> directed_4096() {
  const int64_t w = kOne;
  auto at = [&](int64_t X, int64_t Y, int64_t z = 0) { return vtx(2 * X - w, w - 2 * Y, z, w); };
  const fmt::clip_vtx_t mid = at(kG / 4, kG / 4), mid2 = at(kG / 4 + 256, kG / 4 + 100);
  std::vector<fmt::clip_tri_t> v;
  for (int64_t X : {-kG, -kG - 1, kG - 1, kG, int64_t(0), int64_t(128), int64_t(4096 * 256)}) {
    v.push_back(tri(v.size(), at(X, 1000), mid, mid2));
    v.push_back(tri(v.size(), mid, at(1000, X), mid2));  // same values in Y
  }
  // Depth range: z = -w and z = w are the ends; one step beyond is refused at w = 1.0,
  // rounds back into range at w = 2^30.
  for (int64_t z : {-w, w, w + 1, -w - 1}) v.push_back(tri(v.size(), mid, mid2, vtx(0, 0, z, w)));
  const int64_t big = int64_t(1) << 30;
  v.push_back(tri(v.size(), mid, mid2, vtx(0, 0, big + 1, big)));
  v.push_back(tri(v.size(), mid, mid2, vtx(0, 0, -big - 1, big)));
  // w <= 0 on each vertex, and the extreme values.
  const int64_t wmin = -(int64_t(1) << (fmt::CLIP_BITS - 1)), wmax = (int64_t(1) << (fmt::CLIP_BITS - 1)) - 1;
  for (int64_t bad : {int64_t(0), int64_t(-1), -kOne, wmin}) {
    v.push_back(tri(v.size(), vtx(0, 0, 0, bad), mid, mid2));
    v.push_back(tri(v.size(), mid, vtx(0, 0, 0, bad), mid2));
    v.push_back(tri(v.size(), mid, mid2, vtx(0, 0, 0, bad)));
  }
  // The largest w with x, y, z at +-w; the smallest w (one LSB).
  v.push_back(tri(v.size(), vtx(wmax, -wmax, wmax, wmax), vtx(-wmax, wmax, -wmax, wmax), vtx(0, 0, 0, wmax)));
  for (int64_t x = -1; x <= 1; ++x)
    v.push_back(tri(v.size(), vtx(x, -x, x, 1), vtx(0, 1, -1, 1), vtx(1, 0, 0, 1)));
  // Divider overflow: |x / w| far beyond the guard band.
  v.push_back(tri(v.size(), vtx(wmax, 0, 0, 1), mid, mid2));
  v.push_back(tri(v.size(), vtx(wmin + 1, wmin + 1, 0, 1), mid, mid2));
  v.push_back(tri(v.size(), vtx(0, 0, wmax, 1), mid, mid2));
  return v;
}

// Rounding ties in a 1 x 1 viewport: X = round_half_up((x / w + 1) * 128).
std::vector<fmt::clip_tri_t> directed_ties() {
  std::vector<fmt::clip_tri_t> v;
  const fmt::clip_vtx_t a = vtx(0, 0, 0, kOne), b = vtx(kOne / 2, kOne / 3, 0, kOne);
  for (int64_t x : {int64_t(-255), int64_t(-257), int64_t(-256), int64_t(255), int64_t(1), int64_t(-1)})
    v.push_back(tri(v.size(), vtx(x, x, x >= -256 && x <= 256 ? x : 0, 256), a, b));
  return v;
}

// Random bit patterns: almost all refused, some by overflow, some by range.
fmt::clip_tri_t wild(Rng& rng, uint64_t id) {
  fmt::clip_tri_t t;
  t.tri_id = id;
  auto s_clip = [&](int bits) {  // a magnitude of `bits` bits, either sign: a CLIP_BITS value
    const int64_t m = int64_t(rng() & ((uint64_t(1) << bits) - 1));
    return (rng() & 1) ? -m : m;
  };
  for (auto& vx : t.v) {
    const int wb = int(rng() % (fmt::CLIP_BITS - 1)) + 1;
    vx.w = int64_t(rng() & ((uint64_t(1) << wb) - 1));
    if (rng() % 8 == 0) vx.w = -vx.w;
    vx.x = s_clip(int(rng() % fmt::CLIP_BITS));
    vx.y = s_clip(int(rng() % fmt::CLIP_BITS));
    vx.z = s_clip(int(rng() % fmt::CLIP_BITS));
    for (auto& c : vx.attr) c = rng() & ((uint64_t(1) << fmt::VTX_ATTR_BITS) - 1);
  }
  return t;
}

class ViewportBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  Units u_;  // one model for every run of the test: the units are empty between runs
  void run(const fmt::cfg_t& cfg, const std::vector<fmt::clip_tri_t>& in, int min_kept, int min_dropped) {
    std::vector<fmt::screen_tri_t> want;
    std::vector<Drop> want_drops;
    for (size_t i = 0; i < in.size(); ++i) {
      if (auto s = rs::rs_viewport(cfg, in[i])) want.push_back(*s);
      else want_drops.push_back({i, 1});
    }
    EXPECT_GE(int(want.size()), min_kept);
    EXPECT_GE(int(want_drops.size()), min_dropped);
    Units& u = u_;
    put(u->vp_cfg_i, cfg);
    RunLog<fmt::screen_tri_t> log = run_stream(u, viewport_io(), in, GetParam(), DropOwner::Oldest, want.size());
    const std::string what = "rs_viewport " + std::to_string(cfg.fb_w) + "x" + std::to_string(cfg.fb_h);
    expect_same_stream(want, log.out, what, log.ok);
    expect_same_drops(want_drops, log.drops, what, log.ok);
    ASSERT_TRUE(log.ok);
    if (GetParam().none()) {
      // One triangle a clock in, whatever is dropped (docs/front-end.md).
      for (size_t i = 0; i < log.in_cycle.size(); ++i)
        ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << "triangle " << i << " was not taken in its clock";
      if (want_drops.empty()) {
        for (size_t i = 0; i < log.out_cycle.size(); ++i)
          ASSERT_EQ(log.out_cycle[i] - log.in_cycle[i], kLatency) << "latency of triangle " << i;
      }
    }
  }
};

TEST_P(ViewportBench, RandomTriangles) {
  const std::pair<int, int> sizes[] = {{640, 480}, {4096, 4096}, {1, 1}, {1000, 37}, {4096, 1}, {17, 4096}};
  Rng rng(0x5EED0001);
  for (auto [w, h] : sizes) {
    const fmt::cfg_t cfg = make_cfg(w, h);
    std::vector<fmt::clip_tri_t> in;
    for (int i = 0; i < 300; ++i) in.push_back(to_clip(random_screen_tri(rng, cfg, random_shape(rng)), cfg, i, rng));
    for (int i = 0; i < 30; ++i) in.push_back(wild(rng, in.size()));
    SCOPED_TRACE("viewport " + std::to_string(w) + "x" + std::to_string(h));
    run(cfg, in, 200, 20);
  }
}

TEST_P(ViewportBench, DirectedRangeLimits) {
  const std::vector<fmt::clip_tri_t> in = directed_4096();
  run(make_cfg(4096, 4096), in, 10, 10);
}

TEST_P(ViewportBench, DirectedRoundingTies) { run(make_cfg(1, 1), directed_ties(), 6, 0); }

TEST_P(ViewportBench, Throughput) {
  // Triangles that are all accepted: the rate check applies.
  Rng rng(0x5EED0002);
  const fmt::cfg_t cfg = make_cfg(640, 480);
  std::vector<fmt::clip_tri_t> in;
  while (in.size() < 100) {
    fmt::clip_tri_t t = to_clip(random_screen_tri(rng, cfg, Shape::Small), cfg, in.size(), rng);
    if (rs::rs_viewport(cfg, t)) in.push_back(t);
  }
  run(cfg, in, 100, 0);
}

// The model's snapping at hand-computed points (so a wrong model is not the reference).
TEST(ViewportModel, HandComputedValues) {
  const fmt::cfg_t cfg4096 = make_cfg(4096, 4096);
  const auto v = directed_4096();
  auto s = rs::rs_viewport(cfg4096, v[0]);  // X = -kG: accepted at the guard band's edge
  ASSERT_TRUE(s);
  EXPECT_EQ(s->v[0].x, -kG);
  EXPECT_EQ(s->v[0].y, 1000);
  EXPECT_FALSE(rs::rs_viewport(cfg4096, v[2]));  // X = -kG - 1
  ASSERT_TRUE(rs::rs_viewport(cfg4096, v[4]));   // X = kG - 1
  EXPECT_EQ(rs::rs_viewport(cfg4096, v[4])->v[0].x, kG - 1);
  EXPECT_FALSE(rs::rs_viewport(cfg4096, v[6]));  // X = kG
  const fmt::cfg_t cfg1 = make_cfg(1, 1);
  const auto t = directed_ties();
  // x = -255, w = 256: X = 0.5 -> 1 (half up); x = -257: X = -0.5 -> 0; x = -256: X = 0.
  EXPECT_EQ(rs::rs_viewport(cfg1, t[0])->v[0].x, 1);
  EXPECT_EQ(rs::rs_viewport(cfg1, t[1])->v[0].x, 0);
  EXPECT_EQ(rs::rs_viewport(cfg1, t[2])->v[0].x, 0);
  // Y = (1 - y / w) * 128: y = -255 -> 255.5 -> 256.
  EXPECT_EQ(rs::rs_viewport(cfg1, t[0])->v[0].y, 256);
  // Z = (z / w + 1) / 2 * (2^24 - 1): z = -255, w = 256 -> 32767.998... -> 32768.
  EXPECT_EQ(rs::rs_viewport(cfg1, t[0])->v[0].attr[fmt::ATTR_Z], 32768u);
}

INSTANTIATE_TEST_SUITE_P(Stalls, ViewportBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
