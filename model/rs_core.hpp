// The model of rtl/rs_core.sv: the units chained in the RTL's order, with a
// hook on every stream between two units, plus the host-side conversion of a
// float clip-space stream into the hardware's fixed-point input.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/clip_stream.hpp"
#include "rs_model.hpp"

namespace rs {

// A stream that cannot be given to the hardware (names the triangle and why).
struct InputRangeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The render state of a stream: viewport, culling, depth test LESS, clear values.
fmt::cfg_t make_cfg(const ClipStream& s);

// Clip space to the CLIP_FRAC_BITS fixed point of clip_tri_t, exactly rounded
// to the nearest step (ties up). Every SrcVertex row k of the attribute table
// gets its group's value at component ATTR_COMP[k] (colour rgba, texture
// coordinate uv, normal biased to (n + 1) / 2, generic), clamped to [0, 1] and
// rounded to nearest in its vertex format (1.0 = (2^out_bits - 1) 2^vtx_frac:
// colours 8.16); SrcViewport rows get 0. Throws InputRangeError naming
// the triangle for NaN or Inf, or a coordinate outside the accepted clip-space
// range (-CLIP_INPUT_LIMIT, CLIP_INPUT_LIMIT) once rounded; everything else, vertices behind
// the eye included, is the clipper's.
inline constexpr double CLIP_INPUT_LIMIT = double(int64_t(1) << (fmt::CLIP_BITS - 2 - fmt::CLIP_FRAC_BITS));
std::vector<fmt::clip_tri_t> to_hardware(const ClipStream& s, const fmt::cfg_t& cfg);

// Receives every beat of every stream between two units, in order.
struct StageSink {
  virtual ~StageSink() = default;
  virtual void input(const fmt::clip_tri_t&) {}
  virtual void clip(const fmt::clip_tri_t&) {}
  virtual void screen(const fmt::screen_tri_t&) {}
  virtual void cull(const fmt::cull_tri_t&) {}
  virtual void setup(const fmt::setup_tri_t&) {}
  virtual void span(const fmt::span_t&) {}
  virtual void frag(const fmt::frag_t&) {}
  virtual void pass(const fmt::frag_t&) {}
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
  uint64_t culled_back = 0;     // back faces
  uint64_t dropped_box = 0;     // no pixel centre in the viewport
  uint64_t triangles_drawn = 0; // reached the span generator
  uint64_t rows = 0;            // scanlines walked
  uint64_t spans = 0;
  uint64_t fragments = 0;
  uint64_t depth_pass = 0;
  uint64_t depth_fail = 0;
  bool operator==(const CoreCounts&) const = default;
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
  // A new render state (clear values, culling, depth test and write) for
  // what follows, the next clear included; the viewport stays. The frame
  // buffer keeps its contents and the clear values of its last clear.
  void set_cfg(const fmt::cfg_t& cfg);
  const fmt::cfg_t& cfg() const { return cfg_; }
  void clear();
  // Runs one triangle through every unit; beats go to sink if given.
  void draw(const fmt::clip_tri_t& tri, StageSink* sink = nullptr);
  Frame frame() const;
  const CoreCounts& counts() const { return counts_; }
  const FrameBuffer& fb() const { return fb_; }

 private:
  void draw_clipped(const fmt::clip_tri_t& tri, StageSink* sink);

  fmt::cfg_t cfg_;
  FrameBuffer fb_;
  FrameMonitor mon_;
  CoreCounts counts_;
  std::vector<fmt::span_t> spans_;
  std::vector<fmt::frag_t> frags_;
};

// Reads a frame out of frame-buffer memories (colour, depth) plus the monitor's images.
Frame make_frame(const fmt::cfg_t& cfg, const std::vector<uint32_t>& color, const std::vector<uint32_t>& depth,
                 const FrameMonitor& mon);

}  // namespace rs
