// StageChecker: compares the RTL's streams with the model's, beat for beat.
//
// Attached beside the RTL (CoreSim hands it every beat that rs_core_taps,
// the monitor bound into rs_core, reports: a method per tap line), it runs the
// model as far as the RTL has run, queues what the model says each stream
// between two units must carry, and checks each RTL beat against the front
// of its queue. The model's front end (rs_clipper to the span FIFO) runs on
// each triangle as the RTL takes it; its back end (rs_interp on) makes a
// span's fragments when the RTL's first beat of them comes. So the queues
// hold what the RTL has in flight plus at most one span's fragments, however
// large a triangle is: memory bounded by the pipeline, not by the scene
// (peak_queued_beats() tells how many). The first difference is reported with the stream,
// the beat number, the triangle (or the draw of a state token), the cycle
// and both values. Tokens are beats like any other: compared in order, bit
// for bit, at every boundary. Thrown at once,
// or, keeping going, kept while the run goes on to the end (the model still
// draws every triangle, so the two frames can be compared afterwards).
#pragma once

#include <algorithm>
#include <deque>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "host/texture.hpp"
#include "rs_core.hpp"

namespace rs {

// The triangle of a primitive (a fragment inside interp_frag_t).
template <typename P>
uint64_t prim_tri_id(const P& p) {
  if constexpr (requires { p.tri_id; }) return uint64_t(p.tri_id);
  else return uint64_t(p.frag.tri_id);
}
// The triangle of a beat, or, for a state token, its draw's id.
template <typename B>
uint64_t beat_tri_id(const B& b) {
  return b.kind == fmt::beat_kind_e::BeatPrim ? prim_tri_id(b.prim) : uint64_t(b.state.draw_id);
}
template <typename B>
std::string beat_what(const B& b) {
  return b.kind == fmt::beat_kind_e::BeatPrim ? "triangle " + std::to_string(prim_tri_id(b.prim))
                                              : "the state token of draw " + std::to_string(b.state.draw_id);
}

struct StageMismatch : std::runtime_error {
  std::string stage;
  uint64_t beat;
  uint64_t tri_id;  // the triangle; for a state token, its draw's id
  uint64_t cycle;
  StageMismatch(const std::string& m, std::string s, uint64_t b, uint64_t t, uint64_t c)
      : std::runtime_error(m), stage(std::move(s)), beat(b), tri_id(t), cycle(c) {}
};

class StageChecker : public StageSink {
 public:
  // cycle() tells the current RTL cycle for reports.
  enum class OnMismatch { Throw, KeepGoing };
  StageChecker(const fmt::cfg_t& cfg, std::function<uint64_t()> cycle, OnMismatch on = OnMismatch::Throw)
      : model_(cfg), cycle_(std::move(cycle)), on_(on) {
    model_.clear();
  }

  // A method per tap (RS_TAPS): the input goes to the model (after a
  // difference the model still draws, so that its counts stay whole, but
  // queues nothing: no beat is compared any more); every other stream's beat
  // is checked against the front of the model's queue for that stream.
#define RS_CHECK_TAP(name, type, from, to) \
  void name(const fmt::type& v) override { on_beat<fmt::Tap::name>(v, expect_.name##_q); }
  RS_TAPS(RS_CHECK_TAP)
#undef RS_CHECK_TAP
  // For tests of the checker: the model gets f(beat) instead of the RTL's input beat.
  // The textures of the stream, into the checker's model (as into the RTL's texel memory).
  void load_textures(const host::TexPacking& p) { model_.load_textures(p); }
  void set_model_input(std::function<fmt::clip_beat_t(fmt::clip_beat_t)> f) { model_input_ = std::move(f); }

  // At the end: every beat the model expects must have come. The model's
  // back end runs to its end here, a span at a time (so a run the RTL left
  // early holds no more than a span's beats), and its frame and counts are
  // whole afterwards.
  void finish() {
    while (true) {
#define RS_FINISH_TAP(name, type, from, to) missing(stage_name(fmt::Tap::name), expect_.name##_q, n_[size_t(fmt::Tap::name)]);
      RS_TAPS(RS_FINISH_TAP)
#undef RS_FINISH_TAP
      if (first_ || !model_.step(&expect_)) break;
    }
    while (model_.step(nullptr)) {}
  }

  // A stream's name in reports: "producer -> consumer" of its tap line.
  static std::string stage_name(fmt::Tap t) {
    const fmt::TapInfo& i = fmt::TAPS[size_t(t)];
    return std::string(i.producer) + " -> " + i.consumer;
  }

  // Keeping going: the first difference, if there was one. Beats after it
  // are not compared (the streams have parted; what follows is its echo).
  const std::optional<StageMismatch>& first_mismatch() const { return first_; }

  // The checker's model: its frame and counts are whole after finish().
  const ModelCore& model() const { return model_; }
  // The most beats the model's queues held at once, over every tap: the
  // checker's memory, bounded by the beats the RTL holds in flight, the
  // spans of the triangles it has taken and one span's fragments (the model
  // makes a span's fragments only when the RTL's first of them comes).
  uint64_t peak_queued_beats() const { return peak_queued_; }
  uint64_t beats_checked() const { return compared_; }  // beats compared with the model's

 private:
  // What the model says each stream carries, a queue per tap (the input's stays empty).
  struct Expect : StageSink {
#define RS_EXPECT_TAP(name, type, from, to)  \
  std::deque<fmt::type> name##_q;            \
  void name(const fmt::type& v) override {   \
    if (fmt::Tap::name != fmt::Tap::input) name##_q.push_back(v); \
  }
    RS_TAPS(RS_EXPECT_TAP)
#undef RS_EXPECT_TAP
  };

  // The model runs as far as the RTL has: its front end (to the span FIFO)
  // on each triangle the RTL takes, its back end (rs_interp on) a span at a
  // time when the RTL's beat on a back-end stream finds that stream's queue
  // empty. After a difference nothing is queued, and the model draws each
  // beat to its end.
  template <fmt::Tap T, typename B>
  void on_beat(const B& v, std::deque<B>& q) {
    if constexpr (T == fmt::Tap::input) {
      if (first_) {
        while (model_.step(nullptr)) {}
        model_.draw(model_input_ ? model_input_(v) : v, nullptr);
      } else {
        model_.take(model_input_ ? model_input_(v) : v, &expect_);
        note_queued();
      }
    } else {
      if constexpr (T > fmt::Tap::fifo) {
        if (!first_ && q.empty()) {
          while (q.empty() && model_.step(&expect_)) {}
          note_queued();
        }
      }
      check(stage_name(T), q, n_[size_t(T)], v);
    }
  }
  void note_queued() {
    uint64_t n = 0;
#define RS_QUEUED_TAP(name, type, from, to) n += expect_.name##_q.size();
    RS_TAPS(RS_QUEUED_TAP)
#undef RS_QUEUED_TAP
    peak_queued_ = std::max(peak_queued_, n);
  }

  void report(StageMismatch m) {
    if (on_ == OnMismatch::Throw) throw m;
    if (!first_) first_ = std::move(m);
  }

  template <typename T>
  void check(const std::string& stage, std::deque<T>& q, uint64_t& n, const T& got) {
    const uint64_t beat = n++;
    if (first_) return;  // parted already: compare no more
    ++compared_;
    if (q.empty())
      return report(StageMismatch(std::string(stage) + ": beat " + std::to_string(beat) + " at cycle " +
                              std::to_string(cycle_()) + " of " + beat_what(got) +
                              " is one the model does not produce:\n  rtl   " + got.describe(),
                          stage, beat, beat_tri_id(got), cycle_()));
    const T want = q.front();
    q.pop_front();
    if (!(want == got))
      report(StageMismatch(std::string(stage) + ": beat " + std::to_string(beat) + " at cycle " +
                              std::to_string(cycle_()) + " (" + beat_what(want) +
                              ") differs:\n  model " + want.describe() + "\n  rtl   " + got.describe(),
                          stage, beat, beat_tri_id(want), cycle_()));
  }
  template <typename T>
  void missing(const std::string& stage, const std::deque<T>& q, uint64_t n) {
    if (!q.empty() && !first_)
      report(StageMismatch(std::string(stage) + ": the RTL stopped after " + std::to_string(n) +
                              " beats; the model has " + std::to_string(q.size()) + " more, the next of " +
                              beat_what(q.front()) + ":\n  model " + q.front().describe(),
                          stage, n, beat_tri_id(q.front()), cycle_()));
  }

  ModelCore model_;
  std::function<fmt::clip_beat_t(fmt::clip_beat_t)> model_input_;
  Expect expect_;
  std::function<uint64_t()> cycle_;
  OnMismatch on_;
  std::optional<StageMismatch> first_;
  uint64_t compared_ = 0;
  uint64_t peak_queued_ = 0;
  uint64_t n_[fmt::NUM_TAPS] = {};  // beats seen per tap
};

}  // namespace rs
