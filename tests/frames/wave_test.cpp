// Waveform windows: --wave-span TRI:Y and --wave-cycles A:B write an FST file
// covering exactly the requested cycles, only when the window happens, and
// tracing changes nothing about the frame. The files are read back with the
// FST reader that Verilator ships (compiled into rs_vcore).
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <sstream>
#include <set>

#include <gtkwave/fstapi.h>

#include "frames_common.hpp"
#include "wave_view.hpp"

namespace rs::test {
namespace {

namespace fs = std::filesystem;

// A StageChecker that also notes when the span TRI:Y passed and when its
// last fragment did.
struct SpanClock : StageChecker {
  const CoreSim& sim;
  uint64_t tri, y;
  std::optional<uint64_t> span_cycle, last_frag_cycle;
  SpanClock(const fmt::cfg_t& cfg, const CoreSim& s, uint64_t t, uint64_t yy)
      : StageChecker(cfg, [&s] { return s.cycle(); }), sim(s), tri(t), y(yy) {}
  void span(const fmt::span_beat_t& v) override {
    StageChecker::span(v);
    if (v.kind == fmt::beat_kind_e::BeatPrim && v.prim.tri_id == tri && v.prim.y == y) span_cycle = sim.cycle();
  }
  void frag(const fmt::frag_beat_t& v) override {
    StageChecker::frag(v);
    if (v.kind == fmt::beat_kind_e::BeatPrim && v.prim.tri_id == tri && v.prim.y == y) last_frag_cycle = sim.cycle();
  }
};

struct FstInfo {
  uint64_t start = 0, end = 0, vars = 0;
};

// CoreSim traces 10 time units a clock: cycle c at 10c + 5 (before its
// rising edge) and 10c + 10 (after it).
uint64_t t_first(uint64_t cycle) { return wave_time_of_cycle(cycle); }
uint64_t t_last(uint64_t cycle) { return wave_time_of_cycle(cycle) + 5; }

std::optional<FstInfo> read_fst(const std::string& path) {
  void* ctx = fstReaderOpen(path.c_str());
  if (!ctx) return std::nullopt;
  FstInfo i{fstReaderGetStartTime(ctx), fstReaderGetEndTime(ctx), fstReaderGetVarCount(ctx)};
  fstReaderClose(ctx);
  return i;
}

struct WaveRun {
  Frame frame;
  bool written = false;
  uint64_t clear_cycles = 0, end_cycle = 0;
  std::optional<uint64_t> span_cycle, last_frag_cycle;
  std::optional<uint64_t> first_fragment, last_fragment;  // as CoreSim noted them for the save file
};

WaveRun run_with_wave(const Input& in, const WaveWindow& w, uint64_t tri = ~0ull, uint64_t y = ~0ull) {
  WaveRun r;
  {
    CoreSim sim(in.cfg, w);
    r.clear_cycles = sim.clear();
    SpanClock clock(in.cfg, sim, tri, y);
    try {
      sim.draw(in.beats, &clock);
      clock.finish();
    } catch (const StageMismatch& m) {
      ADD_FAILURE() << m.what();
    }
    r.end_cycle = sim.cycle();
    r.frame = sim.frame();
    r.written = sim.wave_written();
    r.span_cycle = clock.span_cycle;
    r.last_frag_cycle = clock.last_frag_cycle;
    r.first_fragment = sim.wave_span_first_fragment();
    r.last_fragment = sim.wave_span_last_fragment();
  }  // the FST file is complete once the CoreSim is gone
  return r;
}

// The triangle visible at the centre of the model's frame, and the centre row.
std::pair<uint64_t, uint64_t> centre_span(const Input& in, const Frame& model) {
  const int cx = int(in.cfg.fb_w / 2), cy = int(in.cfg.fb_h / 2);
  const uint32_t id = model.ids[model.index(cx, cy)];
  EXPECT_NE(id, 0u);
  return {id - 1, uint64_t(cy)};
}

TEST(FramesWave, SpanWindowIsTracedAndOnlyIt) {
  TempDir dir;
  const Input in = scene_input("sphere", 160, 120);
  const Result model = run_model(in);
  const auto [tri, y] = centre_span(in, model.frame);
  WaveWindow w;
  w.path = dir.file("span.fst");
  w.span_tri = tri;
  w.span_y = y;
  const WaveRun r = run_with_wave(in, w, tri, y);
  expect_same_frame(model.frame, r.frame);  // tracing changes nothing
  ASSERT_TRUE(r.span_cycle.has_value());
  ASSERT_TRUE(r.last_frag_cycle.has_value());
  EXPECT_TRUE(r.written);
  ASSERT_TRUE(fs::exists(w.path));
  EXPECT_GT(fs::file_size(w.path), 0u);
  const auto fst = read_fst(w.path);
  ASSERT_TRUE(fst.has_value()) << "not an FST file: " << w.path;
  EXPECT_GT(fst->vars, 0u);
  // The span's beat is the first traced clock, and the trace ends `margin`
  // clocks after the span's last fragment.
  EXPECT_EQ(fst->start, t_first(*r.span_cycle));
  EXPECT_EQ(fst->end, t_last(*r.last_frag_cycle + w.margin));
}

// The save file of a span trace: every signal it names is in the trace; one
// register row per attribute, named from the attribute table; markers at
// the span's first and last fragment; the view opens on the trace.
TEST(FramesWave, SaveFileNamesTheTracesSignalsAndMarksTheSpan) {
  TempDir dir;
  const Input in = scene_input("sphere", 160, 120);
  const Result model = run_model(in);
  const auto [tri, y] = centre_span(in, model.frame);
  WaveWindow w;
  w.path = dir.file("span.fst");
  w.span_tri = tri;
  w.span_y = y;
  const WaveRun run = run_with_wave(in, w, tri, y);
  const std::optional<uint64_t> first = run.first_fragment, last = run.last_fragment;
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(*last, *run.last_frag_cycle);
  ASSERT_TRUE(first.has_value());
  const std::vector<std::string> signals = fst_signal_names(w.path);
  const auto [t0, t1] = fst_time_range(w.path);
  WaveView view{w.path, t0, t1, wave_time_of_cycle(*first), wave_time_of_cycle(*last)};
  const std::string text = span_save_file(signals, view);
  const std::set<std::string> have(signals.begin(), signals.end());
  std::istringstream lines(text);
  std::string line;
  int traced = 0;
  std::set<std::string> aliases;
  std::optional<uint64_t> timestart, marker_a, marker_b;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '[' || line[0] == '@' || line[0] == '-') {
      if (line.rfind("[timestart] ", 0) == 0) timestart = std::stoull(line.substr(12));
      continue;
    }
    if (line[0] == '*') {  // zoom, primary marker, named markers A, B, ...
      std::istringstream f(line.substr(1));
      double zoom;
      int64_t primary, a, b;
      f >> zoom >> primary >> a >> b;
      marker_a = uint64_t(a), marker_b = uint64_t(b);
      continue;
    }
    std::string sig = line;
    if (line.rfind("+{", 0) == 0) {
      const size_t close = line.find("} ");
      ASSERT_NE(close, std::string::npos) << line;
      aliases.insert(line.substr(2, close - 2));
      sig = line.substr(close + 2);
    }
    EXPECT_TRUE(have.count(sig)) << "the save file names " << sig << ", which the trace does not have";
    ++traced;
  }
  EXPECT_GT(traced, 20);
  for (const char* name : fmt::ATTR_NAME) {
    EXPECT_TRUE(aliases.count(name)) << "no register row named " << name;
    EXPECT_TRUE(aliases.count(std::string("d") + name + "/dx")) << "no gradient row for " << name;
  }
  ASSERT_TRUE(marker_a && marker_b && timestart);
  EXPECT_EQ(*marker_a, wave_time_of_cycle(*first));
  EXPECT_EQ(*marker_b, wave_time_of_cycle(*last));
  EXPECT_LE(*timestart, *marker_a);
  EXPECT_GE(*marker_a, t0);
  EXPECT_LE(*marker_b, t1);
  EXPECT_LE(*marker_a, *marker_b);
}

// The last span of the frame: the trace must not run on into the read-back.
TEST(FramesWave, SpanWindowAtTheEndStopsWithTheDraw) {
  TempDir dir;
  const Input in = scene_input("fan", 160, 120);
  // Fan triangle 63 is the last one; find its last row from the model's spans.
  struct LastSpan : StageSink {
    fmt::span_t last;
    void span(const fmt::span_beat_t& s) override {
      if (s.kind == fmt::beat_kind_e::BeatPrim) last = s.prim;
    }
  } spy;
  {
    ModelCore m(in.cfg);
    m.clear();
    for (const auto& t : in.beats) m.draw(t, &spy);
  }
  WaveWindow w;
  w.path = dir.file("end.fst");
  w.span_tri = spy.last.tri_id;
  w.span_y = spy.last.y;
  const WaveRun r = run_with_wave(in, w, spy.last.tri_id, spy.last.y);
  ASSERT_TRUE(r.written);
  const auto fst = read_fst(w.path);
  ASSERT_TRUE(fst.has_value());
  EXPECT_EQ(fst->start, t_first(*r.span_cycle));
  EXPECT_LE(fst->end, t_last(r.end_cycle)) << "read-back cycles were traced";
}

TEST(FramesWave, SpanWindowNeverHitWritesNothing) {
  TempDir dir;
  const Input in = scene_input("sphere", 160, 120);
  WaveWindow w;
  w.path = dir.file("never.fst");
  w.span_tri = 100000;  // no such triangle
  w.span_y = 60;
  const WaveRun r = run_with_wave(in, w);
  EXPECT_FALSE(r.written);
  EXPECT_FALSE(fs::exists(w.path)) << "a waveform file for a window that never happened";
  // A row the triangle does not cover.
  const Result model = run_model(in);
  const auto [tri, y] = centre_span(in, model.frame);
  (void)y;
  w.span_tri = tri;
  w.span_y = in.cfg.fb_h + 5;
  EXPECT_FALSE(run_with_wave(in, w).written);
  EXPECT_FALSE(fs::exists(w.path));
}

TEST(FramesWave, CycleWindowIsTracedExactly) {
  TempDir dir;
  const Input in = scene_input("sphere", 160, 120);
  const Result model = run_model(in);
  // Cycles count from the end of reset, clear included; put the window in the draw.
  WaveWindow w;
  w.path = dir.file("cycles.fst");
  w.first = fast_clear_cycles(160, 120) + 100;
  w.last = fast_clear_cycles(160, 120) + 300;
  const WaveRun r = run_with_wave(in, w);
  ASSERT_LT(*w.last, r.end_cycle);
  EXPECT_GE(*w.first, r.clear_cycles);
  expect_same_frame(model.frame, r.frame);
  EXPECT_TRUE(r.written);
  ASSERT_TRUE(fs::exists(w.path));
  EXPECT_GT(fs::file_size(w.path), 0u);
  const auto fst = read_fst(w.path);
  ASSERT_TRUE(fst.has_value());
  EXPECT_EQ(fst->start, t_first(*w.first));
  EXPECT_EQ(fst->end, t_last(*w.last));
}

TEST(FramesWave, CycleWindowPastTheEndWritesNothing) {
  TempDir dir;
  const Input in = scene_input("fan", 160, 120);
  WaveWindow w;
  w.path = dir.file("late.fst");
  w.first = 1'000'000'000;
  w.last = 1'000'000'010;
  const WaveRun r = run_with_wave(in, w);
  EXPECT_FALSE(r.written);
  EXPECT_FALSE(fs::exists(w.path));
}

// A window that stays open to the end of the draw stops there: the
// read-back is not traced.
TEST(FramesWave, CycleWindowExcludesReadBack) {
  TempDir dir;
  const Input in = scene_input("fan", 160, 120);
  WaveWindow w;
  w.path = dir.file("all.fst");
  w.first = 0;
  w.last = 1'000'000'000;
  const WaveRun r = run_with_wave(in, w);
  ASSERT_TRUE(r.written);
  const auto fst = read_fst(w.path);
  ASSERT_TRUE(fst.has_value());
  EXPECT_EQ(fst->start, t_first(0));  // the first cycle after reset (reset is not traced)
  // The draw ends at cycle end_cycle - 1; read-back cycles are not traced.
  EXPECT_EQ(fst->end, t_last(r.end_cycle - 1));
}

// A waveform that cannot be written is an error, not a silent success.
TEST(FramesWave, UnwritableWaveFileThrows) {
  TempDir dir;
  const Input in = scene_input("fan", 16, 16);
  WaveWindow w;
  w.path = dir.file("no/such/dir/w.fst");
  w.first = 0;
  w.last = 10;
  try {
    CoreSim sim(in.cfg, w);
    FAIL() << "CoreSim accepted a waveform path it cannot write";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(w.path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rs::test
