// Unit bench: rs_setup against the model rs_setup(): bounding box, edge
// walkers and attribute planes bit for bit and in order, and the triangles
// with no pixel centre in the viewport dropped (the drop pulse names them).
// Inputs are valid rs_setup inputs: the model's rs_viewport + rs_cull on random
// clip-space triangles, the model's rs_cull on random and directed screen
// triangles (slivers, sub-pixel, the guard band with a 4096 x 4096 viewport,
// horizontal and vertical edges, vertices on pixel centres, outside the
// viewport, saturating gradients), both windings; several viewports; random
// input gaps and output stalls. In every clock, ready_o does not follow
// ready_i (the output's spill register).
#include "bench_common.hpp"
#include "rs_qdiv.hpp"
#include "rs_recip.hpp"

namespace rs::bench {
namespace {

// rs_setup is pipelined (docs/front-end.md): one triangle a clock; latency the input register, the
// edge walkers' operand stage and dividers (rs_qdiv at SETUP_EDGE_QUO_BITS), the output register.
constexpr int kEdgeRecipBits = qdiv_default_recip_bits(fmt::SETUP_EDGE_QUO_BITS);
constexpr uint64_t kLatency = 1 + 1 + uint64_t(qdiv_latency(kEdgeRecipBits, recip_default_table_bits(kEdgeRecipBits))) + 1;
static_assert(kLatency == 14, "README: 14 clocks from taking a triangle to offering it");

StreamIo<fmt::cull_tri_t, fmt::setup_tri_t> setup_io() {
  StreamIo<fmt::cull_tri_t, fmt::setup_tri_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::cull_tri_t* t) {
    u->setup_valid_i = valid;
    if (t) put(u->setup_tri_i, *t);
  };
  io.in_ready = [](Units& u) { return bool(u->setup_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->setup_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->setup_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::setup_tri_t>(u->setup_tri_o); };
  io.busy = [](Units& u) { return bool(u->setup_busy_o); };
  io.events = [](Units& u) { return unsigned(u->setup_drop_o); };
  // The output is a spill register (docs/front-end.md): no combinational path from the
  // output's ready to the input's. ready_o is read with ready_i as the sink
  // drives it and inverted, in the same clock before its edge.
  io.on_clock = [](Units& u, bool, bool ready) -> std::string {
    const bool ready_o = u->setup_ready_o;
    u->setup_ready_i = !ready;
    u.settle();
    const bool flipped = u->setup_ready_o;
    u->setup_ready_i = ready;
    u.settle();
    if (flipped != ready_o)
      return std::string("ready_o went from ") + (ready_o ? "1" : "0") + " to " + (flipped ? "1" : "0") +
             " with ready_i inverted: a combinational path from the output's ready to the input's";
    return {};
  };
  return io;
}

class SetupBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  Units u_;  // one model for every run of the test: the units are empty between runs
  void run(const fmt::cfg_t& cfg, const std::vector<fmt::cull_tri_t>& in, size_t min_kept, size_t min_drops,
           bool check_rate = false) {
    std::vector<fmt::setup_tri_t> want;
    std::vector<Drop> want_drops;
    for (size_t i = 0; i < in.size(); ++i) {
      if (auto s = rs::rs_setup(cfg, in[i])) want.push_back(*s);
      else want_drops.push_back({i, 1});
    }
    EXPECT_GE(want.size(), min_kept);
    EXPECT_GE(want_drops.size(), min_drops) << "the directed triangles outside the viewport";
    Units& u = u_;
    put(u->setup_cfg_i, cfg);
    RunLog<fmt::setup_tri_t> log = run_stream(u, setup_io(), in, GetParam(), DropOwner::Oldest, want.size());
    const std::string what = "rs_setup " + std::to_string(cfg.fb_w) + "x" + std::to_string(cfg.fb_h);
    expect_same_stream(want, log.out, what, log.ok);
    expect_same_drops(want_drops, log.drops, what, log.ok);
    ASSERT_TRUE(log.ok);
    if (GetParam().none()) {
      // One triangle a clock in, whatever is dropped.
      for (size_t i = 0; i < log.in_cycle.size(); ++i)
        ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << "triangle " << i << " was not taken in its clock";
    }
    if (check_rate && GetParam().none()) {
      ASSERT_TRUE(want_drops.empty());
      for (size_t i = 0; i < log.out_cycle.size(); ++i)
        ASSERT_EQ(log.out_cycle[i] - log.in_cycle[i], kLatency) << "latency of triangle " << i;
    }
  }
};

TEST_P(SetupBench, Viewport4096) {
  const fmt::cfg_t cfg = make_cfg(4096, 4096);
  run(cfg, setup_inputs(cfg, 0x5E7A, 200, 200), 300, 5);
}

TEST_P(SetupBench, Viewport640x480) {
  const fmt::cfg_t cfg = make_cfg(640, 480);
  run(cfg, setup_inputs(cfg, 0x5E7B, 250, 250), 400, 5);
}

TEST_P(SetupBench, OddViewports) {
  const std::pair<int, int> sizes[] = {{1, 1}, {37, 1000}, {4096, 16}, {1000, 1}, {3, 5}};
  uint64_t seed = 0x5E7C;
  for (auto [w, h] : sizes) {
    SCOPED_TRACE("viewport " + std::to_string(w) + "x" + std::to_string(h));
    const fmt::cfg_t cfg = make_cfg(w, h);
    run(cfg, setup_inputs(cfg, seed++, 60, 60), 1, 1);
  }
}

TEST_P(SetupBench, Throughput) {
  // Triangles that all survive setup: one a clock without stalls, each out kLatency clocks after it went in.
  const fmt::cfg_t cfg = make_cfg(640, 480);
  std::vector<fmt::cull_tri_t> in;
  for (const fmt::cull_tri_t& t : setup_inputs(cfg, 0x5E7D, 0, 300))
    if (rs::rs_setup(cfg, t) && in.size() < 100) {
      in.push_back(t);
      in.back().tri_id = in.size() - 1;
    }
  run(cfg, in, 100, 0, true);
}

INSTANTIATE_TEST_SUITE_P(Stalls, SetupBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
