// The fast clear through the whole core: its cost, one clock per tile of
// CLEAR_TILE_DIM x CLEAR_TILE_DIM pixels the viewport touches, for viewports
// from 1x1 to 4096x4096; a cleared frame reads back as the clear values
// everywhere; a frame drawn, cleared with other clear values and drawn again
// reads back exactly as the model's, bit for bit, beat for beat; and a clear
// between two draws leaves the new clear colour and depth at every pixel not
// drawn since, whatever the first draw left in the memories there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "frames_common.hpp"
#include "host/to_hardware.hpp"

namespace rs::test {
namespace {

fmt::cfg_t viewport_cfg(int w, int h) {
  ClipStream s;
  s.width = w;
  s.height = h;
  return make_cfg(s);
}

TEST(FastClear, CyclesAreOnePerTile) {
  const std::pair<int, int> sizes[] = {{1, 1},     {7, 9},     {8, 8},    {9, 8},   {8, 9},
                                       {160, 120}, {640, 480}, {4095, 1}, {1, 4096}, {4096, 4096}};
  for (auto [w, h] : sizes) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    fmt::cfg_t cfg = viewport_cfg(w, h);
    cfg.clear_color = 0x11223344u;
    cfg.clear_depth = 0x556677u;
    CoreSim sim(cfg);
    const uint64_t want = fast_clear_cycles(uint64_t(w), uint64_t(h));
    EXPECT_EQ(sim.clear(), want);
    EXPECT_EQ(sim.clear(), want) << "a second clear costs the same";
    // Read back (where that is quick): the clear values everywhere.
    if (uint64_t(w) * uint64_t(h) <= 640u * 480u) {
      const Frame f = sim.frame();
      size_t bad = 0;
      for (size_t i = 0; i < f.color.size(); ++i) bad += f.color[i] != cfg.clear_color || f.depth[i] != cfg.clear_depth;
      EXPECT_EQ(bad, 0u) << "pixels not reading back as the clear values";
    }
  }
  // The figures docs/units.md (rs_clear) and docs/performance.md (The clear) quote.
  EXPECT_EQ(fast_clear_cycles(640, 480), 4800u);
  EXPECT_EQ(fast_clear_cycles(4096, 4096), 262144u);
  EXPECT_EQ(fast_clear_cycles(7, 9), 2u);
}

// The model's frame of a run: clear, draw `first`, change the render state
// to `cfg2`, clear, draw `second`.
Frame model_redraw(const Input& first, const fmt::cfg_t& cfg2, const std::vector<fmt::clip_beat_t>& second) {
  ModelCore m(first.cfg);
  m.clear();
  for (const auto& t : first.beats) m.draw(t);
  m.set_cfg(cfg2);
  m.clear();
  for (const auto& t : second) m.draw(t);
  return m.frame();
}

// The RTL's, each draw checked beat for beat against the model.
Frame rtl_redraw(const Input& first, const fmt::cfg_t& cfg2, const std::vector<fmt::clip_beat_t>& second,
                 uint64_t* clear_cycles = nullptr) {
  CoreSim sim(first.cfg);
  sim.clear();
  try {
    StageChecker c1(first.cfg, [&sim] { return sim.cycle(); });
    sim.draw(first.beats, &c1);
    c1.finish();
    sim.set_cfg(cfg2);
    const uint64_t cc = sim.clear();
    if (clear_cycles) *clear_cycles = cc;
    StageChecker c2(cfg2, [&sim] { return sim.cycle(); });
    sim.draw(second, &c2);
    c2.finish();
  } catch (const StageMismatch& m) {
    ADD_FAILURE() << m.what();
  }
  return sim.frame();
}

// Drawn, cleared with other clear values (and another depth test), drawn
// again: the frame read back is the model's, bit for bit; back to the
// first render state, cleared and drawn: the first frame again.
TEST(FastClear, RedrawWithOtherClearValuesMatchesTheModel) {
  const Input sphere = scene_input("sphere", 160, 120);
  const Input fan = scene_input("fan", 160, 120);
  for (const auto& [name, second] : {std::pair<const char*, const Input*>{"sphere", &sphere}, {"fan", &fan}}) {
    SCOPED_TRACE(std::string("sphere, then ") + name);
    fmt::cfg_t cfg2 = sphere.cfg;
    cfg2.clear_color = 0x80402010u;
    // A clear depth that some of the second draw passes and some fails: the median of its depths.
    const Frame plain = run_model(*second).frame;
    std::vector<uint32_t> depths;
    for (size_t i = 0; i < plain.depth.size(); ++i)
      if (plain.ids[i] != 0) depths.push_back(plain.depth[i]);
    ASSERT_GT(depths.size(), 2000u);
    std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
    cfg2.clear_depth = depths[depths.size() / 2];
    const Frame model = model_redraw(sphere, cfg2, second->beats);
    uint64_t clear_cycles = 0;
    const Frame rtl = rtl_redraw(sphere, cfg2, second->beats, &clear_cycles);
    expect_same_frame(model, rtl);
    EXPECT_EQ(clear_cycles, fast_clear_cycles(160, 120));
    size_t clear_coloured = 0, drawn = 0;
    for (size_t i = 0; i < rtl.color.size(); ++i) {
      clear_coloured += rtl.color[i] == cfg2.clear_color && rtl.depth[i] == cfg2.clear_depth;
      drawn += rtl.ids[i] != 0;
    }
    EXPECT_GT(clear_coloured, 1000u) << "pixels showing the second clear's values";
    EXPECT_GT(drawn, 1000u) << "pixels drawn after the second clear";
    // The other clear values show: not the frame of the second draw after a plain clear.
    EXPECT_NE(model.color, plain.color);
  }
  // And back: the first render state, a clear, the first draw: the first frame.
  const Frame again = rtl_redraw(fan, sphere.cfg, sphere.beats);
  expect_same_frame(run_model(sphere).frame, again);
}

// A clear between two draws with another clear colour and depth: every pixel
// not drawn since the clear reads back exactly the new values (a fixed
// expectation, not the model's), though the first draw ("fill", every pixel)
// left other colours and depths in the memories there; every pixel drawn
// since is the model's.
TEST(FastClear, ClearBetweenDrawsShowsTheNewColourWhereNotDrawn) {
  const Input fill = scene_input("fill", 160, 120);
  const Input sphere = scene_input("sphere", 160, 120);
  fmt::cfg_t cfg2 = fill.cfg;
  cfg2.clear_color = 0xFF00FF00u;  // opaque green
  cfg2.clear_depth = 0x7FFFFFu;
  // What the first draw leaves: not the new clear values anywhere.
  const Result first = run_model(fill);
  for (size_t i = 0; i < first.frame.color.size(); ++i) {
    ASSERT_NE(first.frame.ids[i], 0u) << "fill draws every pixel";
    ASSERT_FALSE(first.frame.color[i] == cfg2.clear_color && first.frame.depth[i] == cfg2.clear_depth);
  }
  const Frame rtl = rtl_redraw(fill, cfg2, sphere.beats);
  const Frame model = model_redraw(fill, cfg2, sphere.beats);
  expect_same_frame(model, rtl);
  size_t untouched = 0, bad = 0;
  for (size_t i = 0; i < rtl.color.size(); ++i) {
    if (rtl.ids[i] != 0) continue;  // drawn since the clear
    ++untouched;
    if ((rtl.color[i] != cfg2.clear_color || rtl.depth[i] != cfg2.clear_depth) && ++bad <= 5)
      ADD_FAILURE() << "pixel (" << i % rtl.width << ", " << i / rtl.width << ") not drawn since the clear: colour 0x"
                    << std::hex << rtl.color[i] << ", depth 0x" << rtl.depth[i];
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(untouched, size_t(rtl.width) * rtl.height / 4) << "most of the frame is not drawn by the sphere";
}

}  // namespace
}  // namespace rs::test
