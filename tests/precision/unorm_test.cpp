// Test 3: the interpolator's rounding to UNORM (rs_interp_to_unorm) and the
// values that reach the frame buffer.
//
// Reference: round half up with clamp, written as "integer part plus one when
// the 16-bit fraction is >= 1/2" on exact integers; exhaustive over every
// fraction pattern in windows around each boundary of interest.
#include "prec_util.hpp"

#include "host/scenes.hpp"
#include "host/to_hardware.hpp"

namespace rs::prec {
namespace {

constexpr int64_t kFrac = int64_t(1) << fmt::ATTR_FRAC_BITS;

uint32_t ref_unorm(int64_t v, int bits) {
  // floor(v / 2^16) and the fraction, for negative v too.
  int64_t q = v / kFrac, r = v % kFrac;
  if (r < 0) {
    r += kFrac;
    --q;
  }
  if (r >= kFrac / 2) ++q;
  const int64_t mx = (int64_t(1) << bits) - 1;
  return uint32_t(std::clamp<int64_t>(q, 0, mx));
}

TEST(PrecUnorm, ExhaustiveAroundBoundaries) {
  const int64_t vmax = (int64_t(1) << (fmt::ATTR_BITS - 1)) - 1;
  uint64_t n = 0;
  for (int bits : {int(fmt::COLOR_BITS), int(fmt::DEPTH_BITS)}) {
    const int64_t top = (int64_t(1) << bits) - 1;
    std::vector<int64_t> ks = {-3, -1, 0, 1, 2, 127, 128, top / 2, top / 2 + 1, top - 1, top, top + 1, top + 2, 1000000};
    for (int64_t k : ks) {
      // Every fraction pattern from k - 2 to k + 2 output LSBs: 4 * 2^16 values.
      for (int64_t v = k * kFrac - 2 * kFrac; v < k * kFrac + 2 * kFrac; ++v) {
        ASSERT_EQ(rs_interp_to_unorm(v, bits), ref_unorm(v, bits)) << "v=" << v << " bits=" << bits;
        ++n;
      }
    }
    // The ends of the 48-bit register range: clamped, no wrap.
    for (int64_t v = -vmax; v < -vmax + 4 * kFrac; ++v) ASSERT_EQ(rs_interp_to_unorm(v, bits), 0u) << v;
    for (int64_t v = vmax - 4 * kFrac; v <= vmax; ++v) ASSERT_EQ(rs_interp_to_unorm(v, bits), uint32_t(top)) << v;
    // Random values over the whole range.
    std::mt19937_64 rng(test_seed(0x0a0a + bits));
    for (int i = 0; i < 1000000; ++i) {
      const int64_t v = std::uniform_int_distribution<int64_t>(-vmax, vmax)(rng) >> (i % 40);
      ASSERT_EQ(rs_interp_to_unorm(v, bits), ref_unorm(v, bits)) << v;
    }
  }
  // Exact halves round up; just below rounds down.
  EXPECT_EQ(rs_interp_to_unorm(kFrac / 2, 8), 1u);
  EXPECT_EQ(rs_interp_to_unorm(kFrac / 2 - 1, 8), 0u);
  EXPECT_EQ(rs_interp_to_unorm(254 * kFrac + kFrac / 2, 8), 255u);
  EXPECT_EQ(rs_interp_to_unorm(254 * kFrac + kFrac / 2 - 1, 8), 254u);
  EXPECT_EQ(rs_interp_to_unorm(-kFrac / 2, 8), 0u);  // -0.5 rounds up to 0
  EXPECT_EQ(rs_interp_to_unorm(255 * kFrac + kFrac / 2, 8), 255u);  // 255.5 clamps
  EXPECT_EQ(rs_interp_to_unorm(0, 8), 0u);
  EXPECT_EQ(rs_interp_to_unorm(255 * kFrac, 8), 255u);
  EXPECT_EQ(rs_interp_to_unorm(kDepthMax * kFrac, 24), uint32_t(kDepthMax));
  std::printf("[unorm] %llu values checked exhaustively near the boundaries\n", (unsigned long long)n);
}

// Collects fragments before and after the depth test.
struct Collect : StageSink {
  std::vector<span_t> spans;
  std::vector<frag_t> frags, passed;
  void span(const fmt::span_beat_t& s) override {
    if (s.kind == fmt::beat_kind_e::BeatPrim) spans.push_back(s.prim);
  }
  void frag(const fmt::frag_beat_t& f) override {
    if (f.kind == fmt::beat_kind_e::BeatPrim) frags.push_back(f.prim);
  }
  void pass(const fmt::frag_beat_t& f) override {
    if (f.kind == fmt::beat_kind_e::BeatPrim) passed.push_back(f.prim);
  }
};

// 0.0 -> 0 and 1.0 -> 255 / 2^24 - 1 exactly, end to end from float clip space,
// for flat triangles and at vertices of shaded ones.
TEST(PrecUnorm, ZeroAndOneMapExactly) {
  const int W = 64, H = 64;
  std::optional<ModelCore> core;  // one core for all (its memories are 128 MiB)
  // Flat colour 0 or 1 in every channel combination, depth -w (0) and w (max).
  for (int pattern = 0; pattern < 16; ++pattern) {
    for (int depth_end = 0; depth_end < 2; ++depth_end) {
      ClipStream cs;
      cs.width = W;
      cs.height = H;
      const float z = depth_end ? 1.0f : -1.0f;
      glm::vec4 col(float(pattern & 1), float((pattern >> 1) & 1), float((pattern >> 2) & 1), float((pattern >> 3) & 1));
      ClipTriangle tri;
      tri.v[0].pos = {-0.9f, -0.9f, z, 1.0f};
      tri.v[1].pos = {0.9f, -0.8f, z, 1.0f};
      tri.v[2].pos = {0.1f, 0.95f, z, 1.0f};
      for (auto& v : tri.v) v.rgba = col;
      cs.tris.push_back(tri);
      const cfg_t cfg = make_cfg(cs);
      const auto hw = triangles_of(to_hardware(cs, cfg));
      for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 4; ++c)
          ASSERT_EQ(hw[0].v[i].attr[COLOR_ROWS[size_t(c)]], col[c] == 1.0f ? uint64_t(kColorOne) : 0u);
      if (!core) core.emplace(cfg);
      core->clear();
      Collect sink;
      core->draw(hw[0], &sink);
      ASSERT_GT(sink.frags.size(), 500u);
      for (const frag_t& f : sink.frags) {
        EXPECT_EQ(f.attr[fmt::ATTR_Z], depth_end ? uint64_t(kDepthMax) : 0u);
        for (int c = 0; c < 4; ++c) EXPECT_EQ(f.attr[COLOR_ROWS[size_t(c)]], col[c] == 1.0f ? 255u : 0u);
      }
    }
  }
  // Shaded triangle with vertices exactly at pixel centres: the fragment at
  // each vertex has exactly that vertex's value (0 or 1 per channel, depth 0 or max).
  {
    const int w = 64, h = 64;
    ASSERT_TRUE(core.has_value());
    // Vertex 0 (top, on a top-left vertex) is covered; choose a triangle where all three vertices are covered:
    // none is, in general, so check the covered vertex and the values along the left edge.
    const int64_t X[3] = {centre(4), centre(4), centre(60)};
    const int64_t Y[3] = {centre(4), centre(60), centre(4)};
    fmt::clip_tri_t t;
    t.v[0] = clip_exact(X[0], Y[0], w, h, 1, -1, 1, {kColorOne, 0, kColorOne, 0});
    t.v[1] = clip_exact(X[1], Y[1], w, h, 1, 1, 1, {0, kColorOne, kColorOne, 0});
    t.v[2] = clip_exact(X[2], Y[2], w, h, 1, 1, 1, {0, 0, kColorOne, kColorOne});
    core->clear();
    Collect sink;
    core->draw(t, &sink);
    bool saw_v0 = false;
    for (const frag_t& f : sink.frags) {
      if (f.x == 4 && f.y == 4) {
        saw_v0 = true;
        EXPECT_EQ(f.attr[fmt::ATTR_Z], 0u);
        EXPECT_EQ(f.attr[fmt::ATTR_R], 255u);
        EXPECT_EQ(f.attr[fmt::ATTR_G], 0u);
        EXPECT_EQ(f.attr[fmt::ATTR_B], 255u);
        EXPECT_EQ(f.attr[fmt::ATTR_A], 0u);
      }
      EXPECT_EQ(f.attr[fmt::ATTR_B], 255u);  // constant 1.0 channel
    }
    EXPECT_TRUE(saw_v0) << "the top-left vertex's pixel must be covered";
  }
}

// The colour written is the correctly rounded value of the interpolator's
// register (start + n * grad, exact), and the frame buffer holds the last
// passing fragment of each pixel; run on the shaded scenes.
TEST(PrecUnorm, WrittenColourIsCorrectlyRoundedInterpolant) {
  for (const char* scene : {"sphere", "mesh", "fill"}) {
    const ClipStream cs = build_scene(scene, 320, 240);
    const cfg_t cfg = make_cfg(cs);
    const auto hw = to_hardware(cs, cfg);
    ModelCore core(cfg);
    core.clear();
    std::vector<uint32_t> last(size_t(cfg.fb_w) * cfg.fb_h, uint32_t(cfg.clear_color));
    uint64_t checked = 0;
    for (const auto& t : hw) {
      Collect sink;
      core.draw(t, &sink);
      // Fragments come span by span, in order: rebuild each register value.
      size_t fi = 0;
      for (const span_t& s : sink.spans) {
        for (uint64_t x = s.x0; x <= s.x1; ++x, ++fi) {
          ASSERT_LT(fi, sink.frags.size());
          const frag_t& f = sink.frags[fi];
          ASSERT_EQ(f.x, x);
          ASSERT_EQ(f.y, s.y);
          const int64_t n = int64_t(x - s.x0);
          for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
            EXPECT_EQ(f.attr[k], ref_unorm(s.start[k] + n * s.grad[k], int(fmt::ATTR_OUT_BITS[k])))
                << fmt::ATTR_NAME[k];
          ++checked;
        }
      }
      ASSERT_EQ(fi, sink.frags.size());
      for (const frag_t& f : sink.passed) last[size_t(f.y) * cfg.fb_w + f.x] = pack_rgba8(f);
      if (::testing::Test::HasFailure()) return;
    }
    const Frame fr = core.frame();
    for (int y = 0; y < fr.height; ++y)
      for (int x = 0; x < fr.width; ++x) ASSERT_EQ(fr.color[fr.index(x, y)], last[size_t(y) * cfg.fb_w + x]) << x << "," << y;
    std::printf("[unorm] scene %s: %llu fragments, colour and depth outputs = rounded register values\n", scene,
                (unsigned long long)checked);
    EXPECT_GT(checked, 1000u);
  }
}

// The host's float -> 8.16 colour conversion: 0 -> 0, 1 -> 255 << 16 exactly,
// clamped outside [0, 1], round to nearest in between.
// One triangle in a 16 x 16 viewport, as the hardware receives it.
fmt::clip_tri_t one_triangle_to_hardware(ClipTriangle tri) {
  tri.v[0].pos = {-0.5f, -0.5f, 0, 1};
  tri.v[1].pos = {0.5f, -0.5f, 0, 1};
  tri.v[2].pos = {0, 0.5f, 0, 1};
  ClipStream cs;
  cs.width = cs.height = 16;
  cs.tris.push_back(tri);
  return triangles_of(to_hardware(cs, make_test_cfg(16, 16)))[0];
}

TEST(PrecUnorm, HostColourConversion) {
  const float vals[] = {0.0f, 1.0f, -0.5f, 2.0f, 0.5f, 1.0f / 255.0f, 0.999999f, 1e-9f};
  for (float c : vals) {
    ClipTriangle tri;
    for (auto& v : tri.v) v.rgba = glm::vec4(c);
    const fmt::clip_tri_t hw = one_triangle_to_hardware(tri);
    const long double cl = std::clamp<long double>(c, 0, 1);
    const long double exact = cl * kColorOne;
    const int64_t got = int64_t(hw.v[0].attr[fmt::ATTR_R]);
    EXPECT_LE(std::fabs((long double)got - exact), 0.5L) << c;
    if (c <= 0) {
      EXPECT_EQ(got, 0);
    }
    if (c >= 1) {
      EXPECT_EQ(got, kColorOne);
    }
  }
}

// The host's texture coordinate conversion: u + 16 in unsigned 5.19, round to
// nearest, saturated to [-16, 16 - 2^-19]; a step of 2^-19 is one LSB.
TEST(PrecUnorm, HostTexcoordConversion) {
  const long double step = std::ldexp(1.0L, -19), top = (1 << 24) - 1;
  const double vals[] = {-16.0, -15.0, -1.0, -step, 0.0, step, 0.25, 0.5, 1.0, 3.3, 15.0, 16.0 - step,
                         16.0, 17.0, -16.5, -100.0, 1e-9, 0.1234567};
  for (double u : vals) {
    const long double want = std::clamp<long double>(std::nearbyint((u + 16.0L) / step), 0, top);
    EXPECT_EQ((long double)texcoord_to_vertex(u), want) << u;
  }
  EXPECT_EQ(texcoord_to_vertex(0.0), uint64_t(1) << 23) << "u = 0 is the bias, 16.0";
  EXPECT_EQ(texcoord_to_vertex(-16.0), 0u);
  EXPECT_EQ(texcoord_to_vertex(16.0), (uint64_t(1) << 24) - 1) << "saturated below 16";
  EXPECT_EQ(texcoord_to_vertex(1.0) - texcoord_to_vertex(0.0), uint64_t(1) << 19) << "1.0 is 2^19 LSB";
  // Through the host: a triangle's uv reaches the U and V rows so.
  ClipTriangle tri;
  tri.v[0].uv = {-3.5f, 12.25f};
  const fmt::clip_tri_t hw = one_triangle_to_hardware(tri);
  for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
    if (fmt::ATTR_GROUP[k] != fmt::attr_group_e::AttrTexcoord) continue;
    const double u = fmt::ATTR_COMP[k] == 0 ? -3.5 : 12.25;
    EXPECT_EQ(hw.v[0].attr[k], uint64_t((u + 16.0) * 524288.0)) << fmt::ATTR_NAME[k];
  }
}

}  // namespace
}  // namespace rs::prec
