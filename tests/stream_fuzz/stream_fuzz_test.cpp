// The fuzzer's own tests: a seed reproduces its stream (also through a
// triangle file), the streams hold what the fuzzer promises (every state and
// every stiff kind of geometry, over a few hundred seeds), shard K of N runs
// its share exactly once, RTL and model agree on a few streams, and the
// shrinker reduces a failing stream to a few triangles: on a predicate of its
// own, and on the self-check's deliberate model difference through both
// engines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include "fuzz/fuzz_run.hpp"
#include "fuzz/random_stream.hpp"
#include "host/to_hardware.hpp"
#include "host/triangle_file.hpp"
#include "../test_files.hpp"

namespace rs::fuzz {
namespace {

bool same_tris(const ClipStream& a, const ClipStream& b) {
  if (a.tris.size() != b.tris.size()) return false;
  for (size_t i = 0; i < a.tris.size(); ++i)
    for (int j = 0; j < 3; ++j) {
      const ClipVertex &u = a.tris[i].v[j], &v = b.tris[i].v[j];
      if (u.pos != v.pos || u.rgba != v.rgba || u.uv != v.uv || u.normal != v.normal || u.generic != v.generic ||
          u.light != v.light || u.view != v.view)
        return false;
    }
  return true;
}

TEST(StreamFuzz, ASeedGivesItsStreamEveryTime) {
  for (uint64_t seed : {1ull, 2ull, 0xFFFFFFFFFFFFFFFFull}) {
    const ClipStream a = random_stream(seed), b = random_stream(seed);
    EXPECT_TRUE(same_tris(a, b)) << seed;
    EXPECT_EQ(a.draws, b.draws) << seed;
    EXPECT_EQ(a.width, b.width);
    ASSERT_EQ(a.textures.size(), b.textures.size());
    for (size_t i = 0; i < a.textures.size(); ++i) EXPECT_EQ(a.textures[i]->source, b.textures[i]->source);
  }
  EXPECT_FALSE(same_tris(random_stream(1), random_stream(2)));
  EXPECT_NE(stream_seed(7, 0), stream_seed(7, 1));
  EXPECT_NE(stream_seed(7, 0), stream_seed(8, 0));
}

// What the hardware takes of a stream, through a triangle file and back:
// the same beats (a shrunk stream written for the regression tests is the
// stream that failed).
TEST(StreamFuzz, AStreamSurvivesItsTriangleFile) {
  test::TempDir dir;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const ClipStream s = random_stream(seed);
    const std::string path = dir.file(std::to_string(seed) + ".tri");
    write_triangle_file(path, s);
    const ClipStream r = read_triangle_file(path);
    const auto a = to_hardware(s, make_cfg(s)), b = to_hardware(r, make_cfg(r));
    ASSERT_EQ(a.size(), b.size()) << "seed " << seed;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i] == b[i]) continue;
      if (a[i].kind == fmt::beat_kind_e::BeatPrim) FAIL() << "seed " << seed << ": triangle beat " << i << " differs";
      const auto &x = a[i].state, &y = b[i].state;
      FAIL() << "seed " << seed << ": the state token, beat " << i << ", differs: cull " << (x.cull_mode == y.cull_mode)
             << " depth " << (x.depth_test == y.depth_test && x.depth_func == y.depth_func && x.depth_write == y.depth_write)
             << " colour write " << (x.color_write == y.color_write) << " attrs " << (x.attr_en == y.attr_en)
             << " combine " << (x.tex_combine == y.tex_combine) << " tex " << (x.tex == y.tex) << " sampler "
             << (x.sampler == y.sampler) << " blend " << (x.blend == y.blend) << " shade " << (x.shade == y.shade)
             << " (1: the same)";
    }
    EXPECT_EQ(texture_packing(s).writes.size(), texture_packing(r).writes.size()) << "seed " << seed;
  }
}

// Over a few hundred seeds the streams hold every value of every state and
// every stiff case the fuzzer names.
TEST(StreamFuzz, StreamsHoldEveryStateAndTheStiffCases) {
  std::set<int> cull, depth, filter, wrap, shade, src, dst, combine;
  bool depth_off = false, mask = false, attrs = false, affine = false, lod_inverted = false, side_4096 = false,
       tex_2048 = false, tex_1x1 = false, behind_eye = false, near_w = false, huge = false, uv_ends = false,
       sub_pixel = false;
  for (uint64_t seed = 1; seed <= 600; ++seed) {
    const ClipStream s = random_stream(stream_seed(99, seed));
    side_4096 |= s.width == 4096 || s.height == 4096;
    for (const auto& t : s.textures) {
      tex_2048 |= t->log2_w == 11 || t->log2_h == 11;
      tex_1x1 |= t->log2_w == 0 && t->log2_h == 0;
    }
    for (const auto& d : s.draws) {
      const DrawState& st = d.state;
      cull.insert(int(st.cull));
      if (st.depth_test) depth.insert(int(st.depth_func));
      else depth_off = true;
      mask |= st.color_write != 15 || !st.depth_write;
      attrs |= !st.attrs.empty();
      if (st.tex.combine != fmt::tex_combine_e::TexOff) {
        combine.insert(int(st.tex.combine));
        filter.insert(int(st.tex.filter));
        wrap.insert(int(st.tex.wrap_u));
        affine |= st.tex.affine;
        lod_inverted |= st.tex.lod_min > st.tex.lod_max;
      }
      if (st.blend.en) src.insert(int(st.blend.src_rgb)), dst.insert(int(st.blend.dst_a));
      shade.insert(int(st.shade.mode));
    }
    const double px = 2.0 / s.width;
    for (const auto& t : s.tris) {
      double lo = 1e300, hi = -1e300;
      for (const auto& v : t.v) {
        behind_eye |= v.pos.w < 0;
        near_w |= std::abs(v.pos.w) < 1.0 / 2048 && v.pos.w != 0;
        huge |= std::abs(v.pos.x) > 1e5;
        uv_ends |= v.uv.x < -15.99f || v.uv.y > 15.99f;
        if (v.pos.w > 0) lo = std::min(lo, v.pos.x / v.pos.w), hi = std::max(hi, v.pos.x / v.pos.w);
      }
      sub_pixel |= hi - lo < px && hi >= lo;
    }
  }
  EXPECT_EQ(cull.size(), fmt::cull_mode_e_VALUES.size());
  EXPECT_EQ(depth.size(), fmt::depth_func_e_VALUES.size());
  EXPECT_EQ(filter.size(), fmt::tex_filter_e_VALUES.size());
  EXPECT_EQ(wrap.size(), fmt::tex_wrap_e_VALUES.size());
  EXPECT_EQ(shade.size(), fmt::shade_mode_e_VALUES.size());
  EXPECT_EQ(src.size(), fmt::blend_factor_e_VALUES.size());
  EXPECT_EQ(dst.size(), fmt::blend_factor_e_VALUES.size());
  EXPECT_EQ(combine.size(), 2u);  // replace and modulate
  EXPECT_TRUE(depth_off && mask && attrs && affine && lod_inverted);
  EXPECT_TRUE(side_4096) << "a 4096-pixel span";
  EXPECT_TRUE(tex_2048 && tex_1x1);
  EXPECT_TRUE(behind_eye && near_w && huge && uv_ends && sub_pixel);
}

TEST(StreamFuzz, ShardsRunEveryStreamExactlyOnce) {
  for (uint64_t streams : {1ull, 7ull, 100ull, 101ull})
    for (uint64_t n : {1ull, 2ull, 3ull, 8ull, 200ull}) {
      std::vector<int> seen(streams, 0);
      uint64_t total = 0;
      for (uint64_t k = 1; k <= n; ++k) {
        uint64_t count = 0;
        for_each_in_shard(streams, k, n, [&](uint64_t i) {
          ASSERT_LT(i, streams);
          EXPECT_EQ(i % n, k - 1);
          ++seen[i], ++count;
        });
        EXPECT_EQ(count, shard_size(streams, k, n)) << streams << " " << k << "/" << n;
        total += count;
      }
      EXPECT_EQ(total, streams);
      for (uint64_t i = 0; i < streams; ++i) EXPECT_EQ(seen[i], 1) << "stream " << i << " of " << n << " shards";
    }
  // The last stream of a campaign of 2^64 - 1 ends the shard without wrapping around.
  uint64_t last = 0, count = 0;
  for_each_in_shard(UINT64_MAX, 1, uint64_t(1) << 63, [&](uint64_t i) { last = i, ++count; });
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(last, uint64_t(1) << 63);
}

TEST(StreamFuzz, RtlAndModelAgreeOnStreamsWithStalls) {
  StreamShape small;
  small.max_draws = 4;
  small.max_triangles = 12;
  small.max_side = 256;
  uint64_t triangles = 0, beats = 0;
  for (uint64_t i = 0; i < 6; ++i) {
    const ClipStream s = random_stream(stream_seed(3, i), small);
    StallPlan p;
    p.input_gap = 0.3, p.output_stall = 0.3, p.seed = uint32_t(i + 1);
    const Outcome o = run_stream(s, p);
    EXPECT_FALSE(o.failure) << "stream " << i << ": " << o.failure.value_or("");
    triangles += o.triangles, beats += o.beats;
  }
  EXPECT_GT(triangles, 20u);
  EXPECT_GT(beats, triangles);
}

// The shrinker on a predicate of its own: "a blending draw holds a triangle
// whose first vertex has x > 0" reduces any stream to one draw of one
// triangle, its state otherwise the defaults.
TEST(StreamFuzz, ShrinkerReducesToWhatFails) {
  const auto fails = [](const ClipStream& s) {
    const auto list = s.draw_list();
    for (size_t k = 0; k < list.size(); ++k) {
      if (!list[k].state.blend.en) continue;
      auto [a, b] = s.draw_range(list, k);
      for (size_t i = a; i < b; ++i)
        if (s.tris[i].v[0].pos.x > 0) return true;
    }
    return false;
  };
  int tried = 0;
  for (uint64_t seed = 1; seed < 400 && tried < 3; ++seed) {
    const ClipStream s = random_stream(seed);
    if (!fails(s) || s.tris.size() < 20) continue;
    ++tried;
    ShrinkLog log;
    const ClipStream r = shrink(s, fails, log);
    EXPECT_TRUE(fails(r));
    EXPECT_EQ(r.tris.size(), 1u) << "seed " << seed;
    ASSERT_EQ(r.draws.size(), 1u);
    DrawState expect;
    expect.blend = r.draws[0].state.blend;
    EXPECT_EQ(r.draws[0].state, expect) << "every other field back to its default";
    EXPECT_TRUE(r.textures.empty());
    EXPECT_EQ(log.triangles_before, s.tris.size());
    EXPECT_EQ(log.triangles_after, 1u);
  }
  EXPECT_EQ(tried, 3);
}

// Through both engines: the self-check's model difference is found on a
// random stream and shrunk to a few triangles, which still fail after a
// round trip through their triangle file.
TEST(StreamFuzz, SelfCheckDifferenceIsFoundAndShrunk) {
  StreamShape small;
  small.max_draws = 4;
  small.max_triangles = 16;
  small.max_side = 128;
  const ModelInput m = self_check_mutation();
  test::TempDir dir;
  for (uint64_t i = 0; i < 40; ++i) {
    const ClipStream s = random_stream(stream_seed(5, i), small);
    const Outcome o = run_stream(s, {}, m);
    if (!o.failure) continue;
    EXPECT_FALSE(run_stream(s, {}).failure) << "without the difference the stream passes";
    ShrinkLog log;
    const ClipStream r = shrink(s, [&](const ClipStream& t) { return run_stream(t, {}, m).failure.has_value(); }, log);
    EXPECT_LE(r.tris.size(), 3u);
    EXPECT_LE(r.draw_list().size(), 1u);
    write_triangle_file(dir.file("shrunk.tri"), r);
    const ClipStream back = read_triangle_file(dir.file("shrunk.tri"));
    EXPECT_TRUE(run_stream(back, {}, m).failure);
    EXPECT_FALSE(run_stream(back, {}).failure);
    return;
  }
  FAIL() << "no stream of 40 had a blending triangle with x > 0 at its first vertex";
}

}  // namespace
}  // namespace rs::fuzz
