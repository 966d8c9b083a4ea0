// Unit bench: rs_tex_sample against the model rs_tex_sample(), bit for bit,
// beat by beat, with the tag (user bits) beside each request, under every
// stall plan. Several textures resident at once (square, rectangular 2048 x 1
// and 1 x 2048, 1 x 1, a partial pyramid), loaded through the host's write
// ports from the host's packing (model/host/texture.hpp), the model's memory
// image from the same writes. Random coordinates, levels of detail, filters
// and wraps; directed: each wrap mode far outside [0, 1] (+-15.9) and at the
// seams, every level down to 1 x 1. The counters: texels fetched equal the
// model's, stalled clocks the bench's held beats. Without stalls: one
// bilinear sample a clock, a two-level trilinear sample every two clocks
// (every run, sample by sample; TexRate on streams of one filter, with the
// run's clocks and texels counted).
#include <map>

#include "bench_common.hpp"
#include "host/texture.hpp"

namespace rs::bench {
namespace {

struct TexIn {
  fmt::tex_req_t req;
  uint16_t tag = 0;
};
struct TexOut {
  uint32_t rgba = 0;
  uint16_t tag = 0;
  bool operator==(const TexOut&) const = default;
  std::string describe() const {
    char b[64];
    std::snprintf(b, sizeof b, "{rgba=%08x tag=%u}", rgba, unsigned(tag));
    return b;
  }
};

constexpr int64_t kOneU = int64_t(1) << fmt::TEX_COORD_FRAC_BITS;  // u = 1.0
constexpr int64_t kUMax = (int64_t(1) << (fmt::TEX_COORD_BITS - 1)) - 1;

StreamIo<TexIn, TexOut> tex_io() {
  StreamIo<TexIn, TexOut> io;
  io.drive_in = [](Units& u, bool valid, const TexIn* r) {
    u->tex_valid_i = valid;
    if (r) {
      put(u->tex_req_i, r->req);
      u->tex_tag_i = r->tag;
    }
  };
  io.in_ready = [](Units& u) { return bool(u->tex_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->tex_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->tex_valid_o); };
  io.out_beat = [](Units& u) { return TexOut{uint32_t(u->tex_texel_o), uint16_t(u->tex_tag_o)}; };
  io.busy = [](Units& u) { return bool(u->tex_busy_o); };
  return io;
}

host::TexLevel random_level(Rng& rng, int w, int h) {
  host::TexLevel l;
  l.w = w;
  l.h = h;
  l.texels.resize(size_t(w) * size_t(h));
  for (auto& t : l.texels) {
    // Mostly random; sometimes the extremes 0 and 255 of each channel.
    t = uint32_t(rng());
    if (rng() % 8 == 0) t = (rng() % 2) ? 0xFFFFFFFFu : 0u;
  }
  return l;
}

// The textures resident at once, entry i of the table texture i.
std::vector<host::Texture> bench_textures() {
  Rng rng(0x7E47);
  std::vector<host::Texture> t;
  t.push_back(host::make_texture(random_level(rng, 64, 64)));         // 0: square, 7 levels
  t.push_back(host::make_texture(random_level(rng, 2048, 1)));        // 1: 2048 x 1, 12 levels
  t.push_back(host::make_texture(random_level(rng, 1, 2048)));        // 2: 1 x 2048
  t.push_back(host::make_texture(random_level(rng, 32, 8)));          // 3: rectangular
  t.push_back(host::make_texture(random_level(rng, 1, 1)));           // 4: one texel
  t.push_back(host::make_texture(random_level(rng, 16, 16), 3));      // 5: three levels of five
  t.push_back(host::procedural_texture(3, 7, host::checkerboard(2, 0xFF0000FFu, 0xFFFFFF00u)));  // 6: 8 x 128
  t.push_back(host::make_texture(random_level(rng, 128, 64)));        // 7
  return t;
}

// The host's writes into the RTL: descriptors, then every texel, one a clock.
void load_units(Units& u, const host::TexPacking& pk) {
  for (size_t i = 0; i < pk.desc.size(); ++i) {
    uint32_t w[2] = {};
    pk.desc[i].pack(w);
    u->tex_desc_wr_en_i = 1;
    u->tex_desc_wr_idx_i = uint32_t(i);
    u->tex_desc_wr_i = uint64_t(w[0]) | (uint64_t(w[1]) << 32);
    u.tick();
  }
  u->tex_desc_wr_en_i = 0;
  for (const host::TexWrite& w : pk.writes) {
    u->tex_mem_wr_en_i = 1;
    u->tex_mem_wr_addr_i = uint32_t(w.addr);
    u->tex_mem_wr_data_i = w.texel;
    u.tick();
  }
  u->tex_mem_wr_en_i = 0;
  u.tick();
}

class TexBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  static void SetUpTestSuite() {
    // The bench top's banks: 2^TEX_BENCH_BANK_ADDR_BITS words (the packing refuses more).
    packing_ = new host::TexPacking(
        host::pack_textures(bench_textures(), 0, uint64_t(1) << fmt::TEX_BENCH_BANK_ADDR_BITS));
    mem_ = new TexMemory(fmt::TEX_BENCH_BANK_ADDR_BITS);
    host::load_textures(*mem_, *packing_);
  }
  static void TearDownTestSuite() {
    delete packing_;
    delete mem_;
  }
  void load(Units& u) { load_units(u, *packing_); }

  void run(const std::vector<TexIn>& in, const std::string& what) {
    std::vector<TexOut> want;
    uint64_t texels = 0, clocks = 0;
    for (const TexIn& r : in) {
      const TexSample s = rs_tex_sample(*mem_, r.req);
      want.push_back({s.rgba, r.tag});
      texels += s.texels;
      clocks += s.clocks;
    }
    Units u;
    load(u);
    const uint64_t texels0 = u->tex_texels_o, stalls0 = u->tex_stalls_o;
    RunLog<TexOut> log = run_stream(u, tex_io(), in, GetParam(), DropOwner::Newest, want.size());
    expect_same_stream(want, log.out, what, log.ok);
    ASSERT_TRUE(log.ok);
    EXPECT_EQ(uint64_t(u->tex_texels_o) - texels0, texels) << "texels fetched";
    EXPECT_EQ(uint64_t(u->tex_stalls_o) - stalls0, log.held_beats) << "stalled clocks";
    if (GetParam().none() && !log.out_cycle.empty()) {
      // Each request holds the address stage one clock a level: the outputs come
      // back to back, a two-level sample one clock after the one before it.
      uint64_t expect = log.out_cycle.front();
      for (size_t i = 0; i < log.out_cycle.size(); ++i) {
        if (i > 0) expect += rs_tex_sample(*mem_, in[i].req).clocks;
        ASSERT_EQ(log.out_cycle[i], expect) << what << ": sample " << i;
      }
      EXPECT_EQ(log.cycles, clocks + 3) << "the clocks of the run: one a level, latency 3";
    }
  }

  static host::TexPacking* packing_;
  static TexMemory* mem_;
};
host::TexPacking* TexBench::packing_ = nullptr;
TexMemory* TexBench::mem_ = nullptr;

fmt::tex_req_t req(fmt::tex_filter_e f, fmt::tex_wrap_e wu, fmt::tex_wrap_e wv, uint64_t tex, int64_t u, int64_t v,
                   int64_t lod) {
  fmt::tex_req_t r;
  r.sampler.filter = f;
  r.sampler.wrap_u = wu;
  r.sampler.wrap_v = wv;
  r.sampler.tex = tex;
  r.coord.u = std::clamp(u, -kUMax - 1, kUMax);
  r.coord.v = std::clamp(v, -kUMax - 1, kUMax);
  r.coord.lod = lod;
  return r;
}

constexpr fmt::tex_filter_e kFilters[] = {fmt::tex_filter_e::TexNearest, fmt::tex_filter_e::TexBilinear,
                                          fmt::tex_filter_e::TexNearestMipNearest,
                                          fmt::tex_filter_e::TexBilinearMipNearest, fmt::tex_filter_e::TexTrilinear};
constexpr fmt::tex_wrap_e kWraps[] = {fmt::tex_wrap_e::WrapRepeat, fmt::tex_wrap_e::WrapClampToEdge,
                                      fmt::tex_wrap_e::WrapMirroredRepeat};

std::vector<TexIn> random_requests(Rng& rng, int n) {
  std::vector<TexIn> v;
  for (int i = 0; i < n; ++i) {
    auto coord = [&]() -> int64_t {
      switch (rng() % 4) {
        case 0:
          return int64_t(rng() % uint64_t(2 * kUMax + 2)) - kUMax - 1;  // anywhere in (-16, 16)
        case 1:
          return int64_t(rng() % uint64_t(kOneU + 1));  // [0, 1]
        default:
          return int64_t(rng() % uint64_t(5 * kOneU)) - 2 * kOneU;  // [-2, 3)
      }
    };
    const int64_t lod = rng() % 8 == 0 ? int64_t(rng() % 65536) - 32768 : int64_t(rng() % (15 * 256)) - 2 * 256;
    v.push_back({req(kFilters[rng() % 5], kWraps[rng() % 3], kWraps[rng() % 3], rng() % fmt::TEX_DESCS, coord(),
                     coord(), lod),
                 uint16_t(rng())});
  }
  return v;
}

TEST_P(TexBench, RandomRequests) {
  Rng rng(0x5A3D);
  run(random_requests(rng, 3000), "rs_tex_sample random");
}

// Each wrap mode far outside [0, 1], at +-15.9 and at the seams (u = k + j / side
// for a few k and the texels either side of each boundary), every filter, on
// the square, the rectangular and the one-texel-wide textures; at each level.
TEST_P(TexBench, WrapsFarAndAtSeams) {
  std::vector<TexIn> in;
  uint16_t tag = 0;
  const int64_t far = int64_t(15.9 * double(kOneU));
  for (uint64_t tex : {0u, 1u, 2u, 3u, 4u, 6u}) {
    for (fmt::tex_wrap_e wu : kWraps) {
      for (fmt::tex_wrap_e wv : kWraps) {
        for (fmt::tex_filter_e f : kFilters) {
          for (int64_t lod : {int64_t(-300), int64_t(0), int64_t(256 + 77), int64_t(5 * 256 + 200), int64_t(20 * 256)}) {
            for (int64_t c : {far, -far, kUMax, -kUMax - 1, int64_t(0), kOneU, -kOneU, 2 * kOneU, kOneU - 1, int64_t(-1),
                              kOneU / 64 - 3, -kOneU / 128 + 1, 3 * kOneU + kOneU / 2}) {
              in.push_back({req(f, wu, wv, tex, c, c / 3 - kOneU / 5, lod), tag++});
              in.push_back({req(f, wu, wv, tex, kOneU / 3, c, lod), tag++});
            }
          }
        }
      }
    }
  }
  run(in, "rs_tex_sample wraps");
}

// The texel-space coordinate at and around every texel boundary of the first
// levels of the 64 x 64 texture (the weights 0, 1 and 255), and the 1 x 1 levels.
TEST_P(TexBench, BoundariesAndSmallLevels) {
  std::vector<TexIn> in;
  uint16_t tag = 0;
  for (int level = 0; level <= 6; ++level) {
    const int64_t step = kOneU >> (6 - level);  // a texel of level `level` (64 >> level texels)
    for (int64_t k = -1; k <= 65; k += 7) {
      for (int64_t d : {int64_t(-1), int64_t(0), int64_t(1), step / 2 - 1, step / 2, step / 2 + 1}) {
        const int64_t c = k * step + d;
        for (fmt::tex_filter_e f : kFilters)
          in.push_back({req(f, kWraps[size_t(k + 1) % 3], kWraps[size_t(k + 2) % 3], 0, c, kOneU - c,
                            int64_t(level) * 256 + (d & 255)),
                        tag++});
      }
    }
  }
  // The rectangular textures' far levels: 2048 x 1 down to 1 x 1, and 1 x 2048.
  for (uint64_t tex : {1u, 2u, 3u, 5u}) {
    for (int64_t lod = 0; lod <= 13 * 256; lod += 37) {
      in.push_back({req(fmt::tex_filter_e::TexTrilinear, fmt::tex_wrap_e::WrapRepeat,
                        fmt::tex_wrap_e::WrapMirroredRepeat, tex, lod * 997, -lod * 131, lod),
                    tag++});
      in.push_back({req(fmt::tex_filter_e::TexBilinearMipNearest, fmt::tex_wrap_e::WrapClampToEdge,
                        fmt::tex_wrap_e::WrapRepeat, tex, -lod * 313, lod * 777, lod),
                    tag++});
    }
  }
  run(in, "rs_tex_sample boundaries");
}

// The rates, without stalls: n bilinear samples (and nearest, MipNearest) leave
// one a clock, n + 3 clocks in all; n trilinear samples between two levels (f
// != 0) one per two clocks, 2 n + 3; each takes its texels: 4 a bilinear level
// away from edges, 1 a nearest sample.
TEST(TexRate, OneBilinearAClockOneTrilinearPerTwo) {
  const host::TexPacking pk =
      host::pack_textures(bench_textures(), 0, uint64_t(1) << fmt::TEX_BENCH_BANK_ADDR_BITS);
  TexMemory mem(fmt::TEX_BENCH_BANK_ADDR_BITS);
  host::load_textures(mem, pk);
  struct Case {
    fmt::tex_filter_e f;
    uint64_t clocks_per_sample, texels_per_sample;
  };
  for (const Case c : {Case{fmt::tex_filter_e::TexBilinear, 1, 4}, Case{fmt::tex_filter_e::TexNearest, 1, 1},
                       Case{fmt::tex_filter_e::TexBilinearMipNearest, 1, 4},
                       Case{fmt::tex_filter_e::TexTrilinear, 2, 8}}) {
    const int n = 500;
    std::vector<TexIn> in;
    for (int i = 0; i < n; ++i)  // the 64 x 64 texture, inside it at every level used, lambda 1 + (1..255)/256
      in.push_back({req(c.f, fmt::tex_wrap_e::WrapClampToEdge, fmt::tex_wrap_e::WrapClampToEdge, 0,
                        kOneU / 4 + i * 97, kOneU / 2 - i * 89, 256 + 1 + i % 255),
                    uint16_t(i)});
    Units u;
    load_units(u, pk);
    const uint64_t texels0 = u->tex_texels_o;
    RunLog<TexOut> log = run_stream(u, tex_io(), in, stall_plans()[0], DropOwner::Newest, size_t(n));
    ASSERT_TRUE(log.ok);
    ASSERT_EQ(log.out.size(), size_t(n));
    for (int i = 0; i < n; ++i) ASSERT_EQ(log.out[size_t(i)].rgba, rs_tex_sample(mem, in[size_t(i)].req).rgba);
    EXPECT_EQ(log.cycles, c.clocks_per_sample * uint64_t(n) + 3) << fmt::to_string(c.f);
    EXPECT_EQ(uint64_t(u->tex_texels_o) - texels0, c.texels_per_sample * uint64_t(n)) << fmt::to_string(c.f);
    EXPECT_EQ(uint64_t(u->tex_stalls_o), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Stalls, TexBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
