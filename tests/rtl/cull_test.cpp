// Unit bench: rs_cull against the model rs_cull(): kept triangles (area2 > 0,
// front faces with v1 and v2 swapped) bit for bit and in order; zero-area and
// back-face drops named by their pulses, with cull_back off and on. Random
// screen triangles of every shape, both windings of each, exact zero areas
// (collinear and coincident vertices), the largest areas of the guard band;
// random input gaps and output stalls, and one triangle per clock without them.
#include "bench_common.hpp"

#include <algorithm>

namespace rs::bench {
namespace {

constexpr int64_t kG = int64_t(fmt::GUARD_BAND_PIXELS) << fmt::SUBPIX_BITS;
constexpr unsigned kZero = 1, kBack = 2;  // event bits

StreamIo<fmt::screen_tri_t, fmt::cull_tri_t> cull_io() {
  StreamIo<fmt::screen_tri_t, fmt::cull_tri_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::screen_tri_t* t) {
    u->cull_valid_i = valid;
    if (t) put(u->cull_tri_i, fmt::screen_beat_t::from_prim(*t));
  };
  io.in_ready = [](Units& u) { return bool(u->cull_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->cull_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->cull_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::cull_beat_t>(u->cull_tri_o).prim; };
  io.busy = [](Units& u) { return bool(u->cull_busy_o); };
  io.events = [](Units& u) { return (u->cull_drop_zero_o ? kZero : 0u) | (u->cull_drop_back_o ? kBack : 0u); };
  io.on_clock = [](Units& u, bool, bool) -> std::string {
    // A drop pulse is never both kinds, and only with a beat taken.
    if (u->cull_drop_zero_o && u->cull_drop_back_o) return "both drop pulses at once";
    if ((u->cull_drop_zero_o || u->cull_drop_back_o) && !(u->cull_valid_i && u->cull_ready_o))
      return "a drop pulse without a beat taken";
    return "";
  };
  return io;
}

fmt::screen_tri_t swapped(fmt::screen_tri_t t) {
  std::swap(t.v[1], t.v[2]);
  return t;
}

std::vector<fmt::screen_tri_t> vectors(uint64_t seed) {
  Rng rng(seed);
  std::vector<fmt::screen_tri_t> v;
  auto add = [&](fmt::screen_tri_t t) {
    t.tri_id = v.size();
    v.push_back(t);
  };
  auto uni = [&](int64_t lo, int64_t hi) { return std::uniform_int_distribution<int64_t>(lo, hi)(rng); };
  const fmt::cfg_t cfgs[] = {make_cfg(640, 480), make_cfg(4096, 4096), make_cfg(16, 16)};
  for (int i = 0; i < 600; ++i) {
    const fmt::cfg_t& cfg = cfgs[i % 3];
    const fmt::screen_tri_t t = to_screen(random_screen_tri(rng, cfg, random_shape(rng)), 0);
    add(t);
    add(swapped(t));  // the other winding
  }
  // Exact zero areas: collinear (v2 = v0 + k (v1 - v0) / m, exactly), coincident, all equal.
  for (int i = 0; i < 150; ++i) {
    const int64_t x0 = uni(-kG / 2, kG / 2), y0 = uni(-kG / 2, kG / 2);
    const int64_t dx = uni(-4000, 4000), dy = uni(-4000, 4000);
    const int64_t k = uni(-3, 3);
    add(screen_tri(0, {x0, y0, x0 + 5 * dx, y0 + 5 * dy, x0 + k * dx, y0 + k * dy}, rng));
    add(screen_tri(0, {x0, y0, x0, y0, x0 + dx, y0 + dy}, rng));
    add(screen_tri(0, {x0, y0, x0 + dx, y0, x0 - 7 * dx, y0}, rng));  // on a row
    add(screen_tri(0, {x0, y0, x0, y0 + dy, x0, y0 - dy}, rng));      // on a column
    add(screen_tri(0, {x0, y0, x0, y0, x0, y0}, rng));
  }
  // Nearly zero: one subpixel off the line, both sides.
  for (int i = 0; i < 100; ++i) {
    const int64_t x0 = uni(-1000, 1000), y0 = uni(-1000, 1000), dx = uni(1, 3000), dy = uni(1, 3000);
    add(screen_tri(0, {x0, y0, x0 + 2 * dx, y0 + 2 * dy, x0 + dx + 1, y0 + dy}, rng));
    add(screen_tri(0, {x0, y0, x0 + 2 * dx, y0 + 2 * dy, x0 + dx - 1, y0 + dy}, rng));
  }
  // The guard band's corners: the largest areas, both windings.
  const fmt::screen_tri_t big = screen_tri(0, {-kG, -kG, kG - 1, -kG, -kG, kG - 1}, rng);
  add(big);
  add(swapped(big));
  const fmt::screen_tri_t big2 = screen_tri(0, {kG - 1, kG - 1, -kG, kG - 1, kG - 1, -kG}, rng);
  add(big2);
  add(swapped(big2));
  add(screen_tri(0, {-kG, -kG, kG - 1, kG - 1, -kG, -kG + 1}, rng));
  return v;
}

class CullBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  void run(fmt::cull_mode_e mode) {
    const bool culls = mode != fmt::cull_mode_e::CullNone;
    fmt::draw_state_t st = draw_state_reset();
    st.cull_mode = mode;
    st.draw_id = 7;
    const std::vector<fmt::screen_tri_t> in = vectors(0xC011 + uint64_t(mode));
    std::vector<fmt::cull_tri_t> want;
    std::vector<Drop> want_drops;
    int n[3] = {};
    for (size_t i = 0; i < in.size(); ++i) {
      CullResult why;
      if (auto c = rs::rs_cull(st, in[i], &why)) {
        // The model against the definition: area2 > 0, the same vertex set.
        EXPECT_GT(c->area2, 0);
        EXPECT_EQ(c->tri_id, in[i].tri_id);
        for (const auto& v : c->v)
          EXPECT_EQ(std::count(in[i].v.begin(), in[i].v.end(), v), std::count(c->v.begin(), c->v.end(), v))
              << "vertex set of triangle " << i;
        want.push_back(*c);
      } else {
        want_drops.push_back({i, why == CullResult::ZeroArea ? kZero : kBack});
      }
      ++n[int(why)];
    }
    EXPECT_GT(n[int(CullResult::Kept)], 300);
    EXPECT_GT(n[int(CullResult::ZeroArea)], 500);
    if (culls) EXPECT_GT(n[int(CullResult::BackFace)], 300);
    else EXPECT_EQ(n[int(CullResult::BackFace)], 0);

    Units u;
    // The draw's state token first: it sets the cull mode and comes out unchanged.
    const auto io = cull_io();
    send_state<fmt::screen_beat_t, fmt::cull_beat_t>(
        u, st,
        [](Units& v, bool valid, const fmt::screen_beat_t* b) {
          v->cull_valid_i = valid;
          if (b) put(v->cull_tri_i, *b);
        },
        io.in_ready, io.drive_out_ready, io.out_valid, [](Units& v) { return get<fmt::cull_beat_t>(v->cull_tri_o); });
    const std::string what = std::string("rs_cull (") + fmt::to_string(mode) + ")";
    RunLog<fmt::cull_tri_t> log = run_stream(u, io, in, GetParam(), DropOwner::Newest, want.size());
    expect_same_stream(want, log.out, what, log.ok);
    expect_same_drops(want_drops, log.drops, what, log.ok);
    ASSERT_TRUE(log.ok);
    if (GetParam().none()) {
      // One triangle per clock, dropped or kept.
      for (size_t i = 0; i < log.in_cycle.size(); ++i) ASSERT_EQ(log.in_cycle[i], i);
    }
  }
};

TEST_P(CullBench, CullBackOff) { run(fmt::cull_mode_e::CullNone); }
TEST_P(CullBench, CullBackOn) { run(fmt::cull_mode_e::CullBack); }
TEST_P(CullBench, CullFrontOn) { run(fmt::cull_mode_e::CullFront); }

// The model's orientation rule at a hand-checked triangle. NDC (Y up) has
// y = -Y of the screen (Y down), so area2 on the screen is minus the NDC area:
// counter-clockwise in NDC (a front face, GL_CCW) is area2 < 0.
TEST(CullModel, Orientation) {
  Rng rng(1);
  // Screen (0,0), (10,0), (0,10) pixels = NDC-like (0,0), (10,0), (0,-10): clockwise, a back face.
  const fmt::screen_tri_t back = screen_tri(0, {0, 0, 2560, 0, 0, 2560}, rng);
  CullResult why;
  fmt::draw_state_t cull_back = draw_state_reset(), cull_front = draw_state_reset();
  cull_back.cull_mode = fmt::cull_mode_e::CullBack;
  cull_front.cull_mode = fmt::cull_mode_e::CullFront;
  EXPECT_FALSE(rs::rs_cull(cull_back, back, &why));
  EXPECT_EQ(why, CullResult::BackFace);
  EXPECT_TRUE(rs::rs_cull(cull_front, back, &why)) << "a back face under CullFront";
  auto kept = rs::rs_cull(draw_state_reset(), back, &why);
  ASSERT_TRUE(kept);
  EXPECT_EQ(why, CullResult::Kept);
  EXPECT_EQ(kept->area2, 2560 * 2560);
  EXPECT_EQ(kept->v[1], back.v[1]);  // kept as it is
  const fmt::screen_tri_t front = swapped(back);
  EXPECT_FALSE(rs::rs_cull(cull_front, front, &why));
  EXPECT_EQ(why, CullResult::BackFace) << "counted with the faces the mode drops";
  auto f = rs::rs_cull(cull_back, front, &why);
  ASSERT_TRUE(f);
  EXPECT_EQ(why, CullResult::Kept);
  EXPECT_EQ(f->area2, 2560 * 2560);
  EXPECT_EQ(f->v[1], front.v[2]);  // v1 and v2 swapped into the one orientation
  EXPECT_EQ(f->v[2], front.v[1]);
}

INSTANTIATE_TEST_SUITE_P(Stalls, CullBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
