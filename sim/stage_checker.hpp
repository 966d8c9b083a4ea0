// StageChecker: compares the RTL's streams with the model's, beat for beat.
//
// Attached beside the RTL (CoreSim reports every beat to it), it runs the
// model on each triangle as the RTL takes it, queues what the model says
// each stream between two units must carry, and checks each RTL beat against
// the front of its queue. The first difference is reported with the stream,
// the beat number, the triangle (or the draw of a state token), the cycle
// and both values. Tokens are beats like any other: compared in order, bit
// for bit, at every boundary. Thrown at once,
// or, keeping going, kept while the run goes on to the end (the model still
// draws every triangle, so the two frames can be compared afterwards).
#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "rs_core.hpp"

namespace rs {

// The triangle of a beat, or, for a state token, its draw's id.
template <typename B>
uint64_t beat_tri_id(const B& b) {
  return b.kind == fmt::beat_kind_e::BeatPrim ? uint64_t(b.prim.tri_id) : uint64_t(b.state.draw_id);
}
template <typename B>
std::string beat_what(const B& b) {
  return b.kind == fmt::beat_kind_e::BeatPrim ? "triangle " + std::to_string(b.prim.tri_id)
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

  // After a difference the model still draws (its counts stay whole) but
  // queues nothing: no beat is compared any more.
  void input(const fmt::clip_beat_t& t) override {
    model_.draw(model_input_ ? model_input_(t) : t, first_ ? nullptr : &expect_);
  }
  // For tests of the checker: the model gets f(beat) instead of the RTL's input beat.
  void set_model_input(std::function<fmt::clip_beat_t(fmt::clip_beat_t)> f) { model_input_ = std::move(f); }
  void clip(const fmt::clip_beat_t& v) override { check("rs_clipper -> rs_viewport", expect_.clip_q, n_[6], v); }
  void screen(const fmt::screen_beat_t& v) override { check("rs_viewport -> rs_cull", expect_.screen_q, n_[0], v); }
  void cull(const fmt::cull_beat_t& v) override { check("rs_cull -> rs_setup", expect_.cull_q, n_[1], v); }
  void setup(const fmt::setup_beat_t& v) override { check("rs_setup -> rs_span", expect_.setup_q, n_[2], v); }
  void span(const fmt::span_beat_t& v) override { check("rs_span -> rs_interp", expect_.span_q, n_[3], v); }
  void frag(const fmt::frag_beat_t& v) override { check("rs_interp -> rs_depth", expect_.frag_q, n_[4], v); }
  void pass(const fmt::frag_beat_t& v) override { check("rs_depth -> rs_color_write", expect_.pass_q, n_[5], v); }

  // At the end: every beat the model expects must have come.
  void finish() {
    missing("rs_clipper -> rs_viewport", expect_.clip_q, n_[6]);
    missing("rs_viewport -> rs_cull", expect_.screen_q, n_[0]);
    missing("rs_cull -> rs_setup", expect_.cull_q, n_[1]);
    missing("rs_setup -> rs_span", expect_.setup_q, n_[2]);
    missing("rs_span -> rs_interp", expect_.span_q, n_[3]);
    missing("rs_interp -> rs_depth", expect_.frag_q, n_[4]);
    missing("rs_depth -> rs_color_write", expect_.pass_q, n_[5]);
  }

  // Keeping going: the first difference, if there was one. Beats after it
  // are not compared (the streams have parted; what follows is its echo).
  const std::optional<StageMismatch>& first_mismatch() const { return first_; }

  const ModelCore& model() const { return model_; }
  uint64_t beats_checked() const { return compared_; }  // beats compared with the model's

 private:
  struct Expect : StageSink {
    std::deque<fmt::clip_beat_t> clip_q;
    std::deque<fmt::screen_beat_t> screen_q;
    std::deque<fmt::cull_beat_t> cull_q;
    std::deque<fmt::setup_beat_t> setup_q;
    std::deque<fmt::span_beat_t> span_q;
    std::deque<fmt::frag_beat_t> frag_q, pass_q;
    void clip(const fmt::clip_beat_t& v) override { clip_q.push_back(v); }
    void screen(const fmt::screen_beat_t& v) override { screen_q.push_back(v); }
    void cull(const fmt::cull_beat_t& v) override { cull_q.push_back(v); }
    void setup(const fmt::setup_beat_t& v) override { setup_q.push_back(v); }
    void span(const fmt::span_beat_t& v) override { span_q.push_back(v); }
    void frag(const fmt::frag_beat_t& v) override { frag_q.push_back(v); }
    void pass(const fmt::frag_beat_t& v) override { pass_q.push_back(v); }
  };


  void report(StageMismatch m) {
    if (on_ == OnMismatch::Throw) throw m;
    if (!first_) first_ = std::move(m);
  }

  template <typename T>
  void check(const char* stage, std::deque<T>& q, uint64_t& n, const T& got) {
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
  void missing(const char* stage, const std::deque<T>& q, uint64_t n) {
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
  uint64_t n_[7] = {};
};

}  // namespace rs
