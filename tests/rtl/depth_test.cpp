// Unit bench: rs_depth with its memory (rs_ram at FB_ADDR_BITS, inside
// rs_units_top), its flag memory and an rs_clear, against the model
// rs_depth() applied in order to a model frame buffer (rs_clear() for a
// clear): the passing fragments bit for bit and in order, the failing ones
// named by fail_o, and the final depth contents read back (the clear depth
// where a pixel was not written since the clear). Vectors:
// runs of back-to-back fragments at one pixel (rising, falling and equal
// depths: the forwarding around the synchronous memory), random fragments
// over a few pixels and the corners of the address space, the fragment
// streams of overlapping triangles; depth test and depth write on and off;
// a clear between two batches (flush_i forgets the forwarded write); random
// input gaps and output stalls, and one fragment per clock without them.
// And LESS itself against fixed expectations (equal fails, one LSB nearer
// passes, one farther fails; from the memory and from the forwarded write),
// which the model must meet as well: RTL == model alone cannot see a bug in both.
#include <initializer_list>
#include <set>

#include "bench_common.hpp"

namespace rs::bench {
namespace {

constexpr uint32_t kDepthMax = (1u << fmt::DEPTH_BITS) - 1;

StreamIo<fmt::frag_t, fmt::frag_t> depth_io() {
  StreamIo<fmt::frag_t, fmt::frag_t> io;
  io.drive_in = [](Units& u, bool valid, const fmt::frag_t* f) {
    u->depth_valid_i = valid;
    if (f) put(u->depth_frag_i, *f);
  };
  io.in_ready = [](Units& u) { return bool(u->depth_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->depth_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->depth_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::frag_t>(u->depth_frag_o); };
  io.busy = [](Units& u) { return bool(u->depth_busy_o); };
  io.events = [](Units& u) { return unsigned(u->depth_fail_o); };
  io.on_clock = [](Units& u, bool, bool ready) -> std::string {
    // pass_o is the beat leaving; fail_o and pass_o never together.
    if (bool(u->depth_pass_o) != (u->depth_valid_o && ready)) return "pass_o is not the passing beat taken";
    if (u->depth_pass_o && u->depth_fail_o) return "pass_o and fail_o together";
    return "";
  };
  return io;
}

uint32_t addr(uint64_t x, uint64_t y) { return uint32_t(FrameBuffer::addr(x, y)); }

// The back door: writes the depth memory one word per clock and sets the
// pixel's flag with it (as a depth write does), raising flush_i (the memory
// changes behind the unit's back); the model's buffer gets the same.
void mem_write(Units& u, FrameBuffer& fb, const std::vector<std::pair<uint32_t, uint32_t>>& words) {
  for (auto [a, d] : words) {
    u->depth_mem_wr_en_i = 1;
    u->depth_mem_wr_addr_i = a;
    u->depth_mem_wr_data_i = d;
    u->depth_flush_i = 1;
    u.tick();
    fb.write_depth(a, d);
  }
  u->depth_mem_wr_en_i = 0;
  u->depth_flush_i = 0;
  u.settle();
}

uint32_t read_back(Units& u, uint32_t a) {
  u->depth_rb_en_i = 1;
  u->depth_rb_addr_i = a;
  u.tick();
  const uint32_t d = u->depth_rb_data_o;
  u->depth_rb_en_i = 0;
  u.settle();
  return d;
}

struct DepthRun {
  std::vector<fmt::frag_t> pass;
  std::vector<Drop> fails;
};

// The model: rs_depth in order.
DepthRun model_run(const fmt::cfg_t& cfg, const std::vector<fmt::frag_t>& in, FrameBuffer& fb) {
  DepthRun r;
  for (size_t i = 0; i < in.size(); ++i) {
    if (rs::rs_depth(cfg, in[i], fb)) r.pass.push_back(in[i]);
    else r.fails.push_back({i, 1});
  }
  return r;
}

class DepthBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  // One batch through the RTL beside the model; then every address in `check`
  // is read back and compared.
  void batch(Units& u, FrameBuffer& fb, const fmt::cfg_t& cfg, const std::vector<fmt::frag_t>& in,
             const std::string& what) {
    put(u->depth_cfg_i, cfg);
    const DepthRun want = model_run(cfg, in, fb);
    RunLog<fmt::frag_t> log = run_stream(u, depth_io(), in, GetParam(), DropOwner::Oldest, want.pass.size());
    expect_same_stream(want.pass, log.out, what + ": passing fragments", log.ok);
    expect_same_drops(want.fails, log.drops, what + ": failing fragments", log.ok);
    ASSERT_TRUE(log.ok);
    if (GetParam().none()) {
      for (size_t i = 0; i < log.in_cycle.size(); ++i)
        ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << what << ": one fragment per clock";
    }
  }
  void check_memory(Units& u, const FrameBuffer& fb, const std::set<uint32_t>& addrs, const std::string& what) {
    int bad = 0;
    for (uint32_t a : addrs) {
      const uint32_t got = read_back(u, a);
      if (got != fb.depth_at(a) && ++bad <= 5)
        ADD_FAILURE() << what << ": depth at x " << (a & 0xFFF) << " y " << (a >> 12) << " is " << got
                      << ", the model has " << fb.depth_at(a);
    }
    EXPECT_EQ(bad, 0) << what << ": depth words that differ";
  }
};

const std::pair<uint64_t, uint64_t> kCorners[] = {{0, 0}, {4095, 4095}, {4095, 0}, {0, 4095}, {2048, 2047}};

// Every address random_frags() uses, and the next one after each.
std::set<uint32_t> frag_addresses() {
  std::set<uint32_t> s;
  for (auto [x, y] : kCorners) s.insert(addr(x, y));
  for (uint64_t y = 200; y < 204; ++y)
    for (uint64_t x = 100; x < 108; ++x) s.insert(addr(x, y));
  std::set<uint32_t> t = s;
  for (uint32_t a : s) t.insert((a + 1) & ((1u << fmt::FB_ADDR_BITS) - 1));
  return t;
}

// Random fragments over 8 x 4 pixels and the corners of the address space,
// in runs at one pixel with rising, falling or equal depths.
std::vector<fmt::frag_t> random_frags(Rng& rng, int n) {
  const auto& corners = kCorners;
  std::vector<fmt::frag_t> v;
  while (int(v.size()) < n) {
    fmt::frag_t f;
    f.tri_id = rng() & 0xFFFFFFFFu;
    if (rng() % 8 == 0) {
      const auto& c = corners[rng() % std::size(corners)];
      f.x = c.first;
      f.y = c.second;
    } else {
      f.x = 100 + rng() % 8;
      f.y = 200 + rng() % 4;
    }
    const bool narrow = rng() % 2;
    f.z = narrow ? 1000 + rng() % 16 : rng() & kDepthMax;
    for (auto& c : f.rgba) c = rng() & 0xFF;
    const int run = int(rng() % 6) + 1;
    const int trend = int(rng() % 3);  // 0 falling, 1 rising, 2 equal
    for (int k = 0; k < run && int(v.size()) < n; ++k) {
      v.push_back(f);
      v.back().tri_id = (f.tri_id + uint64_t(k)) & 0xFFFFFFFFu;
      const uint64_t step = rng() % 4;
      if (trend == 0) f.z = f.z >= step ? f.z - step : 0;
      if (trend == 1) f.z = std::min<uint64_t>(kDepthMax, f.z + step);
    }
  }
  return v;
}

TEST_P(DepthBench, RandomFragmentsAllModes) {
  struct Mode {
    bool test, write;
  };
  const Mode modes[] = {{true, true}, {false, true}, {true, false}, {false, false}};
  uint64_t seed = 0xDE97;
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  for (const Mode m : modes) {
    const std::string what = std::string("depth_test ") + (m.test ? "on" : "off") + ", depth_write " +
                             (m.write ? "on" : "off");
    SCOPED_TRACE(what);
    Rng rng(seed++);
    const std::set<uint32_t> touched = frag_addresses();
    const std::vector<fmt::frag_t> in = random_frags(rng, 6000);
    fmt::cfg_t cfg = make_cfg(4096, 4096);
    cfg.depth_test = m.test;
    cfg.depth_write = m.write;
    // Initial contents: around the fragments' depths, so that tests go both ways.
    std::vector<std::pair<uint32_t, uint32_t>> init;
    for (uint32_t a : touched) init.push_back({a, uint32_t(rng() % 2 ? 1000 + rng() % 16 : rng() & kDepthMax)});
    mem_write(u, *fb, init);
    batch(u, *fb, cfg, in, what);
    check_memory(u, *fb, touched, what);
  }
}

TEST_P(DepthBench, BackToBackSamePixel) {
  // Long runs at one pixel, each fragment right behind the last: every one of
  // them compares with the depth the previous one just wrote.
  Rng rng(0xDE98);
  std::vector<fmt::frag_t> in;
  for (int r = 0; r < 200; ++r) {
    fmt::frag_t f;
    f.x = rng() % 3;
    f.y = 7;
    f.z = 5000 + rng() % 64;
    const int len = int(rng() % 12) + 2;
    for (int k = 0; k < len; ++k) {
      f.tri_id = in.size();
      f.rgba = {uint64_t(k), uint64_t(r & 0xFF), 0, 255};
      in.push_back(f);
      switch (rng() % 4) {
        case 0: f.z -= 1; break;           // passes
        case 1: f.z += 1; break;           // fails
        case 2: break;                     // equal: fails (LESS)
        default: f.z -= rng() % 5; break;  // passes or equal
      }
    }
  }
  const fmt::cfg_t cfg = make_cfg(4096, 4096);
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  mem_write(u, *fb, {{addr(0, 7), 6000}, {addr(1, 7), 6000}, {addr(2, 7), 6000}, {addr(3, 7), 6000}});
  batch(u, *fb, cfg, in, "back to back");
  check_memory(u, *fb, {addr(0, 7), addr(1, 7), addr(2, 7), addr(3, 7)}, "back to back");
}

TEST_P(DepthBench, TriangleFragments) {
  // The fragment stream of overlapping random triangles, as rs_interp gives it.
  const fmt::cfg_t cfg = make_cfg(64, 48);
  std::vector<fmt::span_t> spans;
  for (const fmt::setup_tri_t& t : span_inputs(cfg, 0xDE99, 60, 60)) rs::rs_span(t, spans);
  std::vector<fmt::frag_t> in;
  for (const fmt::span_t& s : spans) rs::rs_interp(s, in);
  ASSERT_GT(in.size(), 10000u);
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  std::vector<std::pair<uint32_t, uint32_t>> clear;
  std::set<uint32_t> all;
  for (uint64_t y = 0; y < cfg.fb_h; ++y)
    for (uint64_t x = 0; x < cfg.fb_w; ++x) {
      clear.push_back({addr(x, y), uint32_t(cfg.clear_depth)});
      all.insert(addr(x, y));
    }
  mem_write(u, *fb, clear);
  batch(u, *fb, cfg, in, "triangle fragments");
  check_memory(u, *fb, all, "triangle fragments");
}

TEST_P(DepthBench, ClearBetweenBatches) {
  // The last write of a batch sits in the forwarding register; a clear of that
  // pixel (with flush_i) must win over it for the next batch.
  const fmt::cfg_t cfg = make_cfg(4096, 4096);
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  auto frag = [](uint64_t id, uint64_t x, uint64_t y, uint64_t z) {
    fmt::frag_t f;
    f.tri_id = id;
    f.x = x;
    f.y = y;
    f.z = z;
    f.rgba = {1, 2, 3, 4};
    return f;
  };
  const uint32_t p = addr(9, 9);
  mem_write(u, *fb, {{p, 1000}});
  batch(u, *fb, cfg, {frag(0, 9, 9, 100)}, "batch 1");  // passes, writes 100
  mem_write(u, *fb, {{p, 1000}});                      // the clear
  batch(u, *fb, cfg, {frag(1, 9, 9, 500), frag(2, 9, 9, 600), frag(3, 9, 9, 400)}, "batch 2");
  ASSERT_EQ(fb->depth[p], 400u);
  check_memory(u, *fb, {p}, "after batch 2");
  // And at random: batches over a few pixels with clears of some of them between.
  Rng rng(0xDE9A);
  const std::set<uint32_t> touched = frag_addresses();
  std::vector<std::pair<uint32_t, uint32_t>> init;
  for (uint32_t a : touched) init.push_back({a, uint32_t(rng() & kDepthMax)});
  mem_write(u, *fb, init);
  for (int b = 0; b < 20; ++b) {
    const std::vector<fmt::frag_t> in = random_frags(rng, 200);
    batch(u, *fb, cfg, in, "batch " + std::to_string(b + 3));
    std::vector<std::pair<uint32_t, uint32_t>> clear;
    for (uint32_t a : touched)
      if (rng() % 2) clear.push_back({a, uint32_t(rng() & kDepthMax)});
    mem_write(u, *fb, clear);
  }
  check_memory(u, *fb, touched, "after the batches");
}

// LESS, not LEQUAL, against fixed expectations written here, not against the
// model (a bug in both would agree with itself): a fragment at the stored
// depth fails, one LSB nearer passes, one LSB farther fails. Each case three
// ways: against the memory (a pixel no other fragment touched), against the
// forwarded write (the fragment right behind the one that wrote the pixel),
// and against a write two clocks old (two pixels in turn: the memory has it).
// The RTL's passing beats, its fail_o pulses and the depth read back, and the
// model stage's verdicts and buffer, each against the same fixed list.
TEST_P(DepthBench, LessIsStrictFixedExpectations) {
  struct Case {
    uint64_t x, y, z;
    bool pass;
  };
  std::vector<Case> cases;
  std::vector<std::pair<uint32_t, uint32_t>> init;  // stored before the batch
  std::vector<std::pair<uint32_t, uint32_t>> after;  // the depth every touched pixel must end with
  // Against the memory: three pixels per stored value D, each tested once.
  const uint32_t stored[] = {0, 1, 2, 1000, 0x800000, kDepthMax - 1, kDepthMax};
  for (size_t i = 0; i < std::size(stored); ++i) {
    const uint32_t d = stored[i];
    const uint64_t x = 10 + i;
    init.push_back({addr(x, 20), d});
    init.push_back({addr(x, 21), d});
    init.push_back({addr(x, 22), d});
    cases.push_back({x, 20, d, false});  // equal: fails
    after.push_back({addr(x, 20), d});
    if (d > 0) {
      cases.push_back({x, 21, d - 1, true});  // one LSB nearer: passes and writes
      after.push_back({addr(x, 21), d - 1});
    }
    if (d < kDepthMax) {
      cases.push_back({x, 22, d + 1, false});  // one LSB farther: fails
      after.push_back({addr(x, 22), d});
    }
  }
  // Against the forwarded write: one pixel, each fragment right behind the last.
  init.push_back({addr(50, 30), 5000});
  for (const Case c : std::initializer_list<Case>{{50, 30, 5000, false},   // equal to the memory
                                                  {50, 30, 4999, true},    // nearer: writes 4999
                                                  {50, 30, 4999, false},   // equal to the write just made
                                                  {50, 30, 5000, false},   // farther than it
                                                  {50, 30, 4998, true},    // nearer: writes 4998
                                                  {50, 30, 4997, true},    // nearer again: 4997
                                                  {50, 30, 4997, false},   // equal
                                                  {50, 30, 4998, false}})  // farther
    cases.push_back(c);
  after.push_back({addr(50, 30), 4997});
  // A write two clocks old: two pixels in turn, each compared with its own last write.
  init.push_back({addr(60, 30), 7000});
  init.push_back({addr(61, 30), 7000});
  for (const Case c : std::initializer_list<Case>{{60, 30, 6999, true},    // A writes 6999
                                                  {61, 30, 7000, false},   // B equal to the memory
                                                  {60, 30, 6999, false},   // A equal to its write
                                                  {61, 30, 6999, true},    // B writes 6999
                                                  {60, 30, 7000, false},   // A farther
                                                  {61, 30, 6999, false},   // B equal
                                                  {60, 30, 6998, true},    // A nearer: 6998
                                                  {61, 30, 6998, true}})   // B nearer: 6998
    cases.push_back(c);
  after.push_back({addr(60, 30), 6998});
  after.push_back({addr(61, 30), 6998});

  std::vector<fmt::frag_t> in;
  std::vector<fmt::frag_t> want_pass;
  std::vector<Drop> want_fail;
  for (const Case& c : cases) {
    fmt::frag_t f;
    f.tri_id = in.size();
    f.x = c.x;
    f.y = c.y;
    f.z = c.z;
    f.rgba = {uint64_t(in.size() & 0xFF), 0x11, 0x22, 0xFF};
    if (c.pass) want_pass.push_back(f);
    else want_fail.push_back({in.size(), 1});
    in.push_back(f);
  }
  const fmt::cfg_t cfg = make_cfg(4096, 4096);

  // The model stage.
  {
    auto fb = std::make_unique<FrameBuffer>();
    for (auto [a, d] : init) fb->depth[a] = d;
    for (size_t i = 0; i < in.size(); ++i)
      EXPECT_EQ(rs::rs_depth(cfg, in[i], *fb), cases[i].pass)
          << "model: fragment " << i << " at x " << cases[i].x << " y " << cases[i].y << " z " << cases[i].z;
    for (auto [a, d] : after)
      EXPECT_EQ(fb->depth[a], d) << "model: depth at x " << (a & 0xFFF) << " y " << (a >> 12);
  }

  // The RTL.
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  mem_write(u, *fb, init);
  put(u->depth_cfg_i, cfg);
  RunLog<fmt::frag_t> log = run_stream(u, depth_io(), in, GetParam(), DropOwner::Oldest, want_pass.size());
  expect_same_stream(want_pass, log.out, "rtl: passing fragments", log.ok);
  expect_same_drops(want_fail, log.drops, "rtl: failing fragments", log.ok);
  ASSERT_TRUE(log.ok);
  if (GetParam().none()) {
    // One per clock: the runs at one pixel really met the forwarding path.
    for (size_t i = 0; i < log.in_cycle.size(); ++i)
      ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << "one fragment per clock";
  }
  for (auto [a, d] : after)
    EXPECT_EQ(read_back(u, a), d) << "rtl: depth at x " << (a & 0xFFF) << " y " << (a >> 12);
}

INSTANTIATE_TEST_SUITE_P(Stalls, DepthBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
