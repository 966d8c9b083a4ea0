// The model of rtl/rs_core.sv: the units chained in the RTL's order, with a
// hook on every stream between two units. The host's conversion of its
// clip-space stream into the hardware's input is host/to_hardware.hpp.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <stdexcept>
#include <variant>
#include <vector>

#include "frame.hpp"
#include "rs_model.hpp"
#include "tex_memory.hpp"

namespace rs {

// The triangles of a hardware stream, without its tokens.
std::vector<fmt::clip_tri_t> triangles_of(const std::vector<fmt::clip_beat_t>& beats);
// Triangles as a stream of one draw in the reset state (no token).
std::vector<fmt::clip_beat_t> as_beats(const std::vector<fmt::clip_tri_t>& tris);

// Receives every beat of every stream between two units, in order: the
// primitives and the draws' state tokens.
// A method per tap line of rs_formats.def (RS_TAPS): input, clip, screen,
// cull, setup, span, fifo, interp, tex, frag, pass, color.
struct StageSink {
  virtual ~StageSink() = default;
#define RS_SINK_METHOD(name, type, from, to) \
  virtual void name(const fmt::type&) {}
  RS_TAPS(RS_SINK_METHOD)
#undef RS_SINK_METHOD
};

// What one draw did, counted the same way for model and RTL.
struct DrawCounts {
  fmt::draw_state_t state;      // its token's (the reset state for triangles before any token)
  uint64_t triangles_in = 0;
  uint64_t triangles_drawn = 0; // reached the span generator
  uint64_t culled = 0;          // zero area, or a face the cull mode drops
  uint64_t fragments = 0;
  uint64_t textured = 0;        // fragments through rs_texture's pipeline (the draw textures)
  uint64_t shaded = 0;          // fragments through rs_shade (the draw shades per pixel)
  uint64_t depth_pass = 0;
  uint64_t depth_fail = 0;
  uint64_t blended = 0;         // fragments through rs_rop's read-modify-write (the draw blends)
  bool operator==(const DrawCounts&) const = default;
};

// What happened in a render, counted the same way for model and RTL.
struct CoreCounts {
  uint64_t triangles_in = 0;
  uint64_t clip_accepted = 0;   // trivially accepted by the clipper
  uint64_t clip_rejected = 0;   // trivially rejected
  uint64_t clip_clipped = 0;    // went through the clipping engine
  uint64_t clip_emitted = 0;    // triangles leaving the clipper
  uint64_t dropped_range = 0;   // refused by the viewport unit
  uint64_t culled_zero = 0;     // zero area
  uint64_t culled_back = 0;     // faces the draw's cull mode drops (back, or front under CullFront)
  uint64_t dropped_box = 0;     // no pixel centre in the viewport
  uint64_t triangles_drawn = 0; // reached the span generator
  uint64_t rows = 0;            // scanlines walked
  uint64_t spans = 0;
  uint64_t fragments = 0;
  uint64_t textured = 0;        // fragments textured
  uint64_t shaded = 0;          // fragments shaded per pixel
  uint64_t texels = 0;          // texels read out of the texel memory's banks
  uint64_t depth_pass = 0;
  uint64_t depth_fail = 0;
  uint64_t blended = 0;         // passed fragments blended: each read its destination pixel
  std::vector<DrawCounts> draws;  // per draw, in stream order
  bool operator==(const CoreCounts&) const = default;
};

// Which draw of CoreCounts::draws each stream is in: a token on a stream
// opens the next draw there; a stream that starts with a primitive has an
// implicit first draw in the reset state. Model and RTL harness both count
// through it.
class DrawTracker {
 public:
  // The streams are the taps (fmt::Tap, the tap lines of rs_formats.def).
  // A beat on the input stream (a token makes a draw).
  void input(CoreCounts& c, bool token, const fmt::draw_state_t& st);
  // A token on another stream.
  void token(fmt::Tap s) { ++tokens_[size_t(s)]; }
  // The draw a stream's primitives belong to now.
  DrawCounts& at(CoreCounts& c, fmt::Tap s) {
    const size_t i = tokens_[size_t(s)] + (implicit_ ? 1 : 0);
    return c.draws[i == 0 ? 0 : i - 1];
  }

 private:
  size_t tokens_[fmt::NUM_TAPS] = {};
  bool implicit_ = false;
};

// Keeps the ID and overdraw images from the fragment streams, identically for both engines.
struct FrameMonitor {
  int width = 0, height = 0;
  std::vector<uint32_t> ids, overdraw;
  FrameMonitor(int w, int h) : width(w), height(h), ids(size_t(w) * h), overdraw(size_t(w) * h) {}
  void frag(const fmt::frag_t& f) { ++overdraw[size_t(f.y) * width + f.x]; }
  void pass(const fmt::frag_t& f) { ids[size_t(f.y) * width + f.x] = uint32_t(f.tri_id + 1); }
};

class ModelCore {
 public:
  explicit ModelCore(const fmt::cfg_t& cfg);
  // New clear values for the next clear; the viewport stays. The frame
  // buffer keeps its contents and the clear values of its last clear.
  void set_cfg(const fmt::cfg_t& cfg);
  const fmt::cfg_t& cfg() const { return cfg_; }
  void clear();
  // Loads the descriptor table and the texel memory, as CoreSim::load_textures().
  void load_textures(const TexPacking& p);
  // Runs one beat through every unit: a triangle, or a state token, which
  // each unit latches (the draw state of what follows) and passes on; beats
  // go to sink if given. take() and then step() until it returns false.
  void draw(const fmt::clip_beat_t& beat, StageSink* sink = nullptr) {
    take(beat, sink);
    while (step(sink)) {}
  }
  // The front end alone, for a checker that holds no more of the model's
  // beats than the RTL has in flight: the beat through rs_clipper, rs_viewport,
  // rs_cull, rs_setup and rs_span (its beats on the taps input to fifo go to
  // sink now); its spans, or a token, wait in order for step(). A triangle's
  // spans are at most one a row; its fragments, up to one a pixel, are made
  // only by step().
  void take(const fmt::clip_beat_t& beat, StageSink* sink = nullptr);
  // The back end: the oldest waiting span through rs_interp, rs_texture,
  // rs_shading, rs_depth, rs_rop and rs_color_write, its fragments' beats on
  // the taps interp to color to sink (or the oldest waiting token onto those
  // taps). False if nothing waits. The frame and the counts are whole once
  // nothing waits.
  bool step(StageSink* sink = nullptr);
  // Spans and tokens taken but not yet stepped.
  size_t waiting() const { return back_.size(); }
  // A triangle alone, in the draw state of the last token.
  void draw(const fmt::clip_tri_t& tri, StageSink* sink = nullptr) { draw(fmt::clip_beat_t::from_prim(tri), sink); }
  const fmt::draw_state_t& state() const { return state_; }
  Frame frame() const;
  const CoreCounts& counts() const { return counts_; }
  const FrameBuffer& fb() const { return fb_; }

 private:
  void draw_clipped(const fmt::clip_tri_t& tri, StageSink* sink);
  void step_span(const fmt::span_t& s, StageSink* sink);

  fmt::cfg_t cfg_;
  // The front end's draw state (the units up to rs_span) and the back end's
  // (rs_interp on): a token reaches the back end when step() takes it.
  fmt::draw_state_t state_ = draw_state_reset();
  fmt::draw_state_t back_state_ = draw_state_reset();
  // What waits between rs_span and rs_interp, in stream order: a span, or a token.
  std::deque<std::variant<fmt::span_t, fmt::draw_state_t>> back_;
  DrawTracker tracker_;
  FrameBuffer fb_;
  FrameMonitor mon_;
  CoreCounts counts_;
  std::vector<fmt::span_t> spans_;
  std::vector<fmt::interp_frag_t> frags_;
  std::unique_ptr<TexMemory> tex_;  // rs_texture's memory, made by the first load or textured draw (all 0)
};

// Reads a frame out of frame-buffer memories (colour, depth) plus the monitor's images.
Frame make_frame(const fmt::cfg_t& cfg, const std::vector<uint32_t>& color, const std::vector<uint32_t>& depth,
                 const FrameMonitor& mon);

}  // namespace rs
