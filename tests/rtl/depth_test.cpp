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
// Every depth function the same way, a fragment one LSB nearer, equal and one
// LSB farther than the stored depth against a table.
// The fast clear, against fixed expectations too: a pixel not written since
// the clear holds the clear depth whatever its memory word has (equal fails,
// one LSB nearer passes), bit by bit within a tile; back-to-back fragments
// at one pixel right after a clear (the forwarded write from before it is
// forgotten, the next one forwarded); and at random, batches with real clears
// of other viewports and clear depths between them, RTL against model.
#include <algorithm>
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
    if (f) put(u->depth_frag_i, fmt::frag_beat_t::from_prim(*f));
  };
  io.in_ready = [](Units& u) { return bool(u->depth_ready_o); };
  io.drive_out_ready = [](Units& u, bool r) { u->depth_ready_i = r; };
  io.out_valid = [](Units& u) { return bool(u->depth_valid_o); };
  io.out_beat = [](Units& u) { return get<fmt::frag_beat_t>(u->depth_frag_o).prim; };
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
// The pixel of an address (FrameBuffer::addr's inverse), for the messages.
uint64_t x_of(uint64_t a) { return a & ((uint64_t(1) << fmt::FB_DIM_BITS) - 1); }
uint64_t y_of(uint64_t a) { return a >> fmt::FB_DIM_BITS; }

// The draw state of the fragments that follow: a token through the unit.
void set_state(Units& u, const fmt::draw_state_t& st) {
  send_state<fmt::frag_beat_t, fmt::frag_beat_t>(
      u, st,
      [](Units& v, bool valid, const fmt::frag_beat_t* b) {
        v->depth_valid_i = valid;
        if (b) put(v->depth_frag_i, *b);
      },
      [](Units& v) { return bool(v->depth_ready_o); }, [](Units& v, bool r) { v->depth_ready_i = r; },
      [](Units& v) { return bool(v->depth_valid_o); },
      [](Units& v) { return get<fmt::frag_beat_t>(v->depth_frag_o); });
}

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

uint64_t tiles(uint64_t pixels) { return (pixels + fmt::CLEAR_TILE_DIM - 1) / fmt::CLEAR_TILE_DIM; }

// A clear of cfg's viewport by the bench's rs_clear (its render state is the
// depth unit's), and the model's rs_clear of the same; it takes one clock per tile.
void clear(Units& u, FrameBuffer& fb, const fmt::cfg_t& cfg) {
  put(u->depth_cfg_i, cfg);
  u->depth_clear_valid_i = 1;
  uint64_t clocks = 0;
  for (;;) {
    u.settle();
    ++clocks;
    const bool done = u->depth_clear_ready_o;
    u.edge();
    if (done || clocks > tiles(cfg.fb_w) * tiles(cfg.fb_h)) break;
  }
  u->depth_clear_valid_i = 0;
  u.settle();
  EXPECT_EQ(clocks, tiles(cfg.fb_w) * tiles(cfg.fb_h)) << "a clear: one clock per tile";
  EXPECT_EQ(rs::rs_clear(cfg, fb), clocks);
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
DepthRun model_run(const fmt::draw_state_t& st, const std::vector<fmt::frag_t>& in, FrameBuffer& fb) {
  DepthRun r;
  for (size_t i = 0; i < in.size(); ++i) {
    if (rs::rs_depth(st, in[i], fb)) r.pass.push_back(in[i]);
    else r.fails.push_back({i, 1});
  }
  return r;
}

class DepthBench : public ::testing::TestWithParam<StallPlan> {
 protected:
  // One batch through the RTL beside the model; then every address in `check`
  // is read back and compared.
  void batch(Units& u, FrameBuffer& fb, const fmt::cfg_t& cfg, const std::vector<fmt::frag_t>& in,
             const std::string& what, const fmt::draw_state_t& st = draw_state_reset()) {
    put(u->depth_cfg_i, cfg);
    set_state(u, st);
    const DepthRun want = model_run(st, in, fb);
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
        ADD_FAILURE() << what << ": depth at x " << x_of(a) << " y " << y_of(a) << " is " << got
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
    f.attr[fmt::ATTR_Z] = narrow ? 1000 + rng() % 16 : rng() & kDepthMax;
    set_colour(f, {rng() & 0xFF, rng() & 0xFF, rng() & 0xFF, rng() & 0xFF});
    const int run = int(rng() % 6) + 1;
    const int trend = int(rng() % 3);  // 0 falling, 1 rising, 2 equal
    for (int k = 0; k < run && int(v.size()) < n; ++k) {
      v.push_back(f);
      v.back().tri_id = (f.tri_id + uint64_t(k)) & 0xFFFFFFFFu;
      const uint64_t step = rng() % 4;
      uint64_t& z = f.attr[fmt::ATTR_Z];
      if (trend == 0) z = z >= step ? z - step : 0;
      if (trend == 1) z = std::min<uint64_t>(kDepthMax, z + step);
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
    const fmt::cfg_t cfg = make_cfg(4096, 4096);
    fmt::draw_state_t st = draw_state_reset();
    st.depth_test = m.test;
    st.depth_write = m.write;
    // Initial contents: around the fragments' depths, so that tests go both ways.
    std::vector<std::pair<uint32_t, uint32_t>> init;
    for (uint32_t a : touched) init.push_back({a, uint32_t(rng() % 2 ? 1000 + rng() % 16 : rng() & kDepthMax)});
    mem_write(u, *fb, init);
    batch(u, *fb, cfg, in, what, st);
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
    f.attr[fmt::ATTR_Z] = 5000 + rng() % 64;
    const int len = int(rng() % 12) + 2;
    for (int k = 0; k < len; ++k) {
      f.tri_id = in.size();
      set_colour(f, {uint64_t(k), uint64_t(r & 0xFF), 0, 255});
      in.push_back(f);
      switch (rng() % 4) {
        case 0: f.attr[fmt::ATTR_Z] -= 1; break;           // passes
        case 1: f.attr[fmt::ATTR_Z] += 1; break;           // fails
        case 2: break;                     // equal: fails (LESS)
        default: f.attr[fmt::ATTR_Z] -= rng() % 5; break;  // passes or equal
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
    f.attr[fmt::ATTR_Z] = z;
    set_colour(f, {1, 2, 3, 4});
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
    f.attr[fmt::ATTR_Z] = c.z;
    set_colour(f, {uint64_t(in.size() & 0xFF), 0x11, 0x22, 0xFF});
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
      EXPECT_EQ(rs::rs_depth(draw_state_reset(), in[i], *fb), cases[i].pass)
          << "model: fragment " << i << " at x " << cases[i].x << " y " << cases[i].y << " z " << cases[i].z;
    for (auto [a, d] : after)
      EXPECT_EQ(fb->depth[a], d) << "model: depth at x " << x_of(a) << " y " << y_of(a);
  }

  // The RTL.
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  mem_write(u, *fb, init);
  put(u->depth_cfg_i, cfg);
  set_state(u, draw_state_reset());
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
    EXPECT_EQ(read_back(u, a), d) << "rtl: depth at x " << x_of(a) << " y " << y_of(a);
}

// A fixed list of fragments with the verdict each must get, run through the
// model stage and the RTL from the same start, and the depth every listed
// pixel must read back with afterwards. `before` runs in both first.
struct FixedCase {
  uint64_t x, y, z;
  bool pass;
};

fmt::frag_t fixed_frag(uint64_t id, uint64_t x, uint64_t y, uint64_t z) {
  fmt::frag_t f;
  f.tri_id = id;
  f.x = x;
  f.y = y;
  f.attr[fmt::ATTR_Z] = z;
  set_colour(f, {uint64_t(id & 0xFF), 0x33, 0x44, 0xFF});
  return f;
}

void expect_fixed(Units& u, FrameBuffer& model_fb, const fmt::cfg_t& cfg, const StallPlan& plan,
                  const std::vector<FixedCase>& cases, const std::vector<std::pair<uint32_t, uint32_t>>& after,
                  const std::string& what, const fmt::draw_state_t& st = draw_state_reset()) {
  std::vector<fmt::frag_t> in, want_pass;
  std::vector<Drop> want_fail;
  for (const FixedCase& c : cases) {
    const fmt::frag_t f = fixed_frag(in.size(), c.x, c.y, c.z);
    if (c.pass) want_pass.push_back(f);
    else want_fail.push_back({in.size(), 1});
    in.push_back(f);
  }
  // The model stage against the list.
  for (size_t i = 0; i < in.size(); ++i)
    EXPECT_EQ(rs::rs_depth(st, in[i], model_fb), cases[i].pass)
        << what << ": model: fragment " << i << " at x " << cases[i].x << " y " << cases[i].y << " z " << cases[i].z;
  for (auto [a, d] : after)
    EXPECT_EQ(model_fb.depth_at(a), d) << what << ": model: depth at x " << x_of(a) << " y " << y_of(a);
  // The RTL against the list.
  put(u->depth_cfg_i, cfg);
  set_state(u, st);
  RunLog<fmt::frag_t> log = run_stream(u, depth_io(), in, plan, DropOwner::Oldest, want_pass.size());
  expect_same_stream(want_pass, log.out, what + ": rtl: passing fragments", log.ok);
  expect_same_drops(want_fail, log.drops, what + ": rtl: failing fragments", log.ok);
  ASSERT_TRUE(log.ok);
  if (plan.none()) {
    for (size_t i = 0; i < log.in_cycle.size(); ++i)
      ASSERT_EQ(log.in_cycle[i], log.in_cycle[0] + i) << what << ": one fragment per clock";
  }
  for (auto [a, d] : after)
    EXPECT_EQ(read_back(u, a), d) << what << ": rtl: depth at x " << x_of(a) << " y " << y_of(a);
}

// After a clear, a pixel not written since holds the clear depth, whatever
// its memory word has from before (here 0, which every fragment would fail
// against, and the largest depth, which every one would pass): a fragment at
// the clear depth fails (LESS), one LSB nearer passes, one LSB farther fails.
// Bit by bit: a pixel written after the clear does not make the other pixels
// of its tile written (they still compare with the clear depth, and read
// back as it). The viewport is not a multiple of the tile: its last tiles
// stick out of it.
TEST_P(DepthBench, NeverWrittenPixelsOfAClearedTileHoldTheClearDepth) {
  fmt::cfg_t cfg = make_cfg(37, 21);
  cfg.clear_depth = 0x345678;
  const uint32_t D = uint32_t(cfg.clear_depth);
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  // Before the clear: the memory words hold what would give the wrong verdicts.
  std::vector<std::pair<uint32_t, uint32_t>> stale;
  for (uint64_t y = 0; y < cfg.fb_h; ++y)
    for (uint64_t x = 0; x < cfg.fb_w; ++x) stale.push_back({addr(x, y), (x + y) % 2 ? 0u : kDepthMax});
  mem_write(u, *fb, stale);
  // And a batch that writes some of them through the unit (and leaves its last write forwarded).
  fmt::draw_state_t no_test = draw_state_reset();
  no_test.depth_test = 0;
  batch(u, *fb, cfg, {fixed_frag(0, 3, 3, 7), fixed_frag(1, 36, 20, 9), fixed_frag(2, 12, 4, 11)}, "before", no_test);
  clear(u, *fb, cfg);

  std::vector<FixedCase> cases;
  std::vector<std::pair<uint32_t, uint32_t>> after;
  // Pixels never written since the clear, each tested once, on both kinds of stale word.
  const std::pair<uint64_t, uint64_t> px[] = {{0, 0}, {1, 0}, {3, 3}, {36, 20}, {12, 4}, {35, 20}, {8, 8}, {9, 8}};
  for (size_t i = 0; i < std::size(px); ++i) {
    const auto [x, y] = px[i];
    const uint64_t z = i % 3 == 0 ? D : i % 3 == 1 ? D - 1 : D + 1;
    cases.push_back({x, y, z, z < D});
    after.push_back({addr(x, y), z < D ? uint32_t(z) : D});
  }
  // One tile (16..23, 8..15): a pixel written after the clear, then its neighbours in the tile.
  cases.push_back({17, 9, D - 10, true});   // written: D - 10
  cases.push_back({18, 9, D - 5, true});    // not written: against D, not D - 10
  cases.push_back({17, 10, D, false});      // not written: equal to D
  cases.push_back({23, 15, D - 1, true});   // the tile's last pixel
  cases.push_back({17, 9, D - 10, false});  // the written one: equal to its own write
  cases.push_back({16, 8, D + 1, false});   // the tile's first pixel: farther than D
  after.push_back({addr(17, 9), D - 10});
  after.push_back({addr(18, 9), D - 5});
  after.push_back({addr(17, 10), D});
  after.push_back({addr(23, 15), D - 1});
  after.push_back({addr(16, 8), D});
  after.push_back({addr(20, 12), D});  // never touched at all
  expect_fixed(u, *fb, cfg, GetParam(), cases, after, "after the clear");
  // Everything else in the viewport reads as the model's: the clear depth where untouched.
  std::set<uint32_t> all;
  for (uint64_t y = 0; y < cfg.fb_h; ++y)
    for (uint64_t x = 0; x < cfg.fb_w; ++x) all.insert(addr(x, y));
  check_memory(u, *fb, all, "after the clear");
}

// Back-to-back fragments at one pixel right after a clear: the unit's last
// write before the clear sits in the forwarding register, at the very pixel
// the next batch starts on, and the memory word has it too; after the clear
// the first fragment must compare with the clear depth (it passes where the
// stale write would fail it), and each next one, right behind it, with the
// write just before it (forwarded, flagged written). The same on a pixel
// whose stale word would pass what the clear depth fails.
TEST_P(DepthBench, BackToBackAtOnePixelRightAfterAClear) {
  fmt::cfg_t cfg = make_cfg(64, 64);
  cfg.clear_depth = 5000;
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  mem_write(u, *fb, {{addr(5, 6), 6000}, {addr(40, 41), 9000}});
  fmt::cfg_t first = cfg;
  first.clear_depth = 20000;
  clear(u, *fb, first);
  // The first batch ends with a write of 100 at (5, 6).
  batch(u, *fb, first, {fixed_frag(0, 40, 41, 8000), fixed_frag(1, 5, 6, 300), fixed_frag(2, 5, 6, 100)}, "before");
  clear(u, *fb, cfg);
  const std::vector<FixedCase> cases = {
      {5, 6, 5000, false},   // equal to the clear depth
      {5, 6, 4999, true},    // nearer than it (the stale 100 would fail it): writes 4999
      {5, 6, 4999, false},   // equal to the write just made (forwarded)
      {5, 6, 4998, true},    // nearer: 4998
      {5, 6, 4997, true},    // nearer again: 4997
      {5, 6, 4998, false},   // farther
      {40, 41, 5001, false}, // farther than the clear depth (the stale 8000 would pass it)
      {40, 41, 4000, true},  // writes 4000
      {40, 41, 4000, false}, // equal to it (forwarded)
  };
  expect_fixed(u, *fb, cfg, GetParam(), cases, {{addr(5, 6), 4997}, {addr(40, 41), 4000}, {addr(6, 6), 5000}},
               "right after the clear");
}

// Every depth function at a fragment one LSB nearer than, equal to and one LSB
// farther than the stored depth, against the table written here (not against
// the model alone: a bug in both would agree with itself); then the RTL beside
// the model on the same fragments. The random batches need not draw a
// function with the test on at an equal depth (GEQUAL as GREATER in the model
// went through them and the fuzzer's streams).
TEST_P(DepthBench, EveryFunctionNearerEqualFartherFixedExpectations) {
  using enum fmt::depth_func_e;
  struct Row {
    fmt::depth_func_e f;
    bool nearer, equal, farther;
  };
  const Row rows[] = {{DepthNever, false, false, false},  {DepthLess, true, false, false},
                      {DepthEqual, false, true, false},   {DepthLequal, true, true, false},
                      {DepthGreater, false, false, true}, {DepthNotequal, true, false, true},
                      {DepthGequal, false, true, true},   {DepthAlways, true, true, true}};
  const fmt::cfg_t cfg = make_cfg(4096, 4096);
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  const uint32_t d = 5000;
  for (const Row& r : rows) {
    const std::string what = fmt::to_string(r.f);
    fmt::draw_state_t st = draw_state_reset();
    st.depth_test = true;
    st.depth_func = r.f;
    st.depth_write = false;  // every fragment against the stored value, the buffer unchanged
    std::vector<fmt::frag_t> in;
    std::vector<std::pair<uint32_t, uint32_t>> init;
    for (uint64_t k = 0; k < 3; ++k) {  // pixel k: z = d - 1, d, d + 1
      init.push_back({addr(70 + k, 40), d});
      in.push_back(fixed_frag(k, 70 + k, 40, d - 1 + k));
    }
    mem_write(u, *fb, init);
    const bool want[] = {r.nearer, r.equal, r.farther};
    for (size_t k = 0; k < 3; ++k)
      EXPECT_EQ(rs::rs_depth(st, in[k], *fb), want[k]) << "model: " << what << ", z " << in[k].attr[fmt::ATTR_Z];
    batch(u, *fb, cfg, in, what, st);
  }
}

// At random: batches over a viewport that is not a multiple of the tile,
// each followed by a clear of another viewport (smaller or larger) with
// another clear depth, or by none; every pixel of the largest viewport read
// back against the model's after each batch.
TEST_P(DepthBench, RandomBatchesWithClears) {
  Rng rng(0xDE9B);
  auto fb = std::make_unique<FrameBuffer>();
  Units u;
  const uint64_t W = 45, H = 30;
  std::set<uint32_t> all;
  for (uint64_t y = 0; y < H; ++y)
    for (uint64_t x = 0; x < W; ++x) all.insert(addr(x, y));
  fmt::cfg_t cfg = make_cfg(int(W), int(H));
  clear(u, *fb, cfg);
  for (int b = 0; b < 12; ++b) {
    const std::string what = "batch " + std::to_string(b);
    // Fragments over the viewport, in runs at one pixel, depths near the clear depth.
    std::vector<fmt::frag_t> in;
    while (in.size() < 400) {
      fmt::frag_t f = fixed_frag(in.size(), rng() % W, rng() % H, 0);
      const int64_t base = int64_t(cfg.clear_depth);
      f.attr[fmt::ATTR_Z] = uint64_t(std::clamp<int64_t>(base - 8 + int64_t(rng() % 12), 0, kDepthMax));
      const int run = int(rng() % 5) + 1;
      for (int k = 0; k < run && in.size() < 400; ++k) {
        f.tri_id = in.size();
        in.push_back(f);
        uint64_t& z = f.attr[fmt::ATTR_Z];
        z = rng() % 2 ? (z > 0 ? z - 1 : 0) : std::min<uint64_t>(kDepthMax, z + rng() % 2);
      }
    }
    // A draw state per batch: test, function and write at random.
    fmt::draw_state_t st = draw_state_reset();
    st.depth_test = rng() % 4 != 0;
    st.depth_func = fmt::depth_func_e(rng() % 8);
    st.depth_write = rng() % 4 != 0;
    batch(u, *fb, cfg, in, what + " " + fmt::to_string(st.depth_func), st);
    check_memory(u, *fb, all, what);
    if (rng() % 4 != 0) {
      fmt::cfg_t next = make_cfg(int(1 + rng() % W), int(1 + rng() % H));
      next.clear_depth = rng() % 4 == 0 ? kDepthMax : rng() % 3 == 0 ? 0 : 1000 + rng() % 9000;
      clear(u, *fb, next);
      check_memory(u, *fb, all, what + ", cleared");
      cfg.clear_depth = next.clear_depth;  // the next batch's depths near it
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Stalls, DepthBench, ::testing::ValuesIn(stall_plans()), plan_name);

}  // namespace
}  // namespace rs::bench
