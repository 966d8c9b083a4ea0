// The gated unit clocks (rs_clock_gate): a unit is clocked only in the clocks
// it has work. A draw that does not texture, shade per pixel or blend gives
// those units no clock edge at all, the units a draw uses are clocked, the
// geometry units stop once the last triangle has left them, and rs_viewport,
// rs_cull and rs_setup while every triangle in them waits; the frame stays
// the model's.
#include "frames_common.hpp"

namespace rs::test {
namespace {

enum class Unit { Clipper, Viewport, Cull, Setup, Texture, Shade, Blend };  // CoreSim::UnitClocks::NAMES

struct Counted {
  CoreSim::UnitClocks clocks;  // over the clear and the draw
  uint64_t cycles = 0;         // the same clocks
  Result rtl;
};

Counted run_counting(const Input& in) {
  CoreSim sim(in.cfg);
  if (!in.tex.writes.empty()) sim.load_textures(in.tex);
  const CoreSim::UnitClocks before = sim.unit_clocks();
  Counted r;
  r.rtl.clear_cycles = sim.clear();
  StageChecker checker(in.cfg, [&sim] { return sim.cycle(); });
  if (!in.tex.writes.empty()) checker.load_textures(in.tex);
  r.rtl.cycles = sim.draw(in.beats, &checker);
  checker.finish();
  r.rtl.frame = sim.frame();
  r.clocks = sim.unit_clocks() - before;
  r.cycles = r.rtl.clear_cycles + r.rtl.cycles;
  return r;
}

uint64_t edges(const Counted& r, Unit u) { return r.clocks.edges[size_t(u)]; }

TEST(GatedClocks, UnitsADrawDoesNotUseGetNoClockEdge) {
  const Input in = scene_input("sphere", 160, 120);  // Gouraud, untextured, opaque
  const Counted r = run_counting(in);
  expect_same_frame(run_model(in).frame, r.rtl.frame);
  EXPECT_EQ(edges(r, Unit::Texture), 0u);
  EXPECT_EQ(edges(r, Unit::Shade), 0u);
  EXPECT_EQ(edges(r, Unit::Blend), 0u);
  // The geometry units work for the triangles, and not through the clear nor
  // while the last fragments are drawn after the last triangle left them.
  for (Unit u : {Unit::Clipper, Unit::Viewport, Unit::Cull, Unit::Setup}) {
    EXPECT_GT(edges(r, u), in.triangles() / 2) << CoreSim::UnitClocks::NAMES[size_t(u)];
    EXPECT_LT(edges(r, u), r.rtl.cycles) << CoreSim::UnitClocks::NAMES[size_t(u)];
  }
}

// rs_viewport, rs_cull and rs_setup are clocked only in the clocks in which
// a triangle enters, moves on or leaves them (their active_o), not while
// every triangle in them waits on the span generator. Each such clock moves
// some triangle by a stage, so a unit of latency L is clocked at most L + 1
// times a triangle (in, L - 1 moves, out), and its draw gate twice a token
// (in, out): on fill, whose few large triangles wait behind the span
// generator for nearly the whole draw, that is a few dozen clocks.
TEST(GatedClocks, AStalledFrontEndIsStoppedToo) {
  constexpr uint64_t kViewportLatency = 11, kCullLatency = 1, kSetupLatency = 14;  // README's pipeline table, docs/units.md
  const Input in = scene_input("fill", 160, 120);
  const Counted r = run_counting(in);
  expect_same_frame(run_model(in).frame, r.rtl.frame);
  const uint64_t n = in.triangles(), tokens = in.beats.size() - n;
  EXPECT_GT(edges(r, Unit::Setup), 0u);
  EXPECT_GT(edges(r, Unit::Cull), 0u);
  EXPECT_LE(edges(r, Unit::Viewport), (kViewportLatency + 1) * n + 2 * tokens);
  EXPECT_LE(edges(r, Unit::Cull), (kCullLatency + 1) * (n + tokens));
  EXPECT_LE(edges(r, Unit::Setup), (kSetupLatency + 1) * n + 2 * tokens);
  EXPECT_GT(r.rtl.cycles, 100 * (kSetupLatency + 1) * n) << "fill's draw is long against these bounds";
}

TEST(GatedClocks, TheUnitsADrawUsesAreClocked) {
  const struct {
    const char* scene;
    Unit unit;
  } cases[] = {{"textured", Unit::Texture}, {"phong-vs-gouraud", Unit::Shade}, {"transparency", Unit::Blend}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.scene);
    const Input in = scene_input(c.scene, 160, 120);
    const Counted r = run_counting(in);
    expect_same_frame(run_model(in).frame, r.rtl.frame);
    EXPECT_GT(edges(r, c.unit), 0u);
    for (int u = 0; u < CoreSim::UnitClocks::N; ++u) EXPECT_LE(r.clocks.edges[size_t(u)], r.cycles);
  }
}

}  // namespace
}  // namespace rs::test
