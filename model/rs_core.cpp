// Model of rtl/rs_core.sv: the units chained in the RTL's order, every stream
// between two of them to a StageSink, the counts of both engines.
#include "rs_core.hpp"

namespace rs {

std::vector<fmt::clip_tri_t> triangles_of(const std::vector<fmt::clip_beat_t>& beats) {
  std::vector<fmt::clip_tri_t> t;
  for (const auto& b : beats)
    if (b.kind == fmt::beat_kind_e::BeatPrim) t.push_back(b.prim);
  return t;
}

std::vector<fmt::clip_beat_t> as_beats(const std::vector<fmt::clip_tri_t>& tris) {
  std::vector<fmt::clip_beat_t> b;
  b.reserve(tris.size());
  for (const auto& t : tris) b.push_back(fmt::clip_beat_t::from_prim(t));
  return b;
}

ModelCore::ModelCore(const fmt::cfg_t& cfg) : cfg_(cfg), fb_(cfg.fb_h), mon_(int(cfg.fb_w), int(cfg.fb_h)) {}

void ModelCore::set_cfg(const fmt::cfg_t& cfg) {
  if (cfg.fb_w != cfg_.fb_w || cfg.fb_h != cfg_.fb_h)
    throw std::invalid_argument("ModelCore::set_cfg: the viewport cannot change");
  cfg_ = cfg;
}

void ModelCore::clear() {
  if (!back_.empty()) throw std::logic_error("ModelCore::clear with spans taken but not stepped");
  rs_clear(cfg_, fb_);
  mon_ = FrameMonitor(int(cfg_.fb_w), int(cfg_.fb_h));  // the ID and overdraw images belong to the frame
}

void ModelCore::load_textures(const TexPacking& p) {
  if (!tex_) tex_ = std::make_unique<TexMemory>();
  rs::load_textures(*tex_, p);
}

void DrawTracker::input(CoreCounts& c, bool token, const fmt::draw_state_t& st) {
  if (token) {
    ++tokens_[size_t(fmt::Tap::input)];
    c.draws.push_back({});
    c.draws.back().state = st;
  } else if (c.draws.empty()) {
    implicit_ = true;  // triangles before any token: the reset state's
    c.draws.push_back({});
    c.draws.back().state = draw_state_reset();
  }
}

void ModelCore::take(const fmt::clip_beat_t& beat, StageSink* sink) {
  using fmt::beat_kind_e;
  const bool token = beat.kind == beat_kind_e::BeatState;
  tracker_.input(counts_, token, beat.state);
  if (sink) sink->input(beat);
  if (token) {
    // Every unit latches it as it passes, and passes it on: in order on
    // every stream, and the state of everything behind it. The front end's
    // units now; the back end's when step() reaches it, behind the spans
    // that came before it.
    state_ = beat.state;
    if (sink) {
#define RS_TOKEN_ON(name, type, from, to) \
  if (fmt::Tap::name != fmt::Tap::input && fmt::Tap::name <= fmt::Tap::fifo) sink->name(fmt::type::from_state(state_));
      RS_TAPS(RS_TOKEN_ON)
#undef RS_TOKEN_ON
    }
    for (int s = 1; s <= int(fmt::Tap::fifo); ++s) tracker_.token(fmt::Tap(s));
    back_.emplace_back(beat.state);
    return;
  }
  DrawCounts& d = tracker_.at(counts_, fmt::Tap::input);
  ++counts_.triangles_in;
  ++d.triangles_in;
  const ClipOutcome clipped = rs_clipper(beat.prim, state_, !cfg_.no_trivial);
  switch (clipped.kind) {
    case ClipKind::Accepted: ++counts_.clip_accepted; break;
    case ClipKind::Rejected: ++counts_.clip_rejected; break;
    case ClipKind::Clipped: ++counts_.clip_clipped; break;
  }
  for (const fmt::clip_tri_t& t : clipped.tris) {
    ++counts_.clip_emitted;
    if (sink) sink->clip(fmt::clip_beat_t::from_prim(t));
    draw_clipped(t, sink);
  }
}

void ModelCore::draw_clipped(const fmt::clip_tri_t& tri, StageSink* sink) {
  auto screen = rs_viewport(cfg_, tri, state_.tex.proj == fmt::tex_proj_e::TexAffine);
  if (!screen) {
    ++counts_.dropped_range;
    return;
  }
  if (sink) sink->screen(fmt::screen_beat_t::from_prim(*screen));
  CullResult why;
  auto culled = rs_cull(state_, *screen, &why);
  if (!culled) {
    ++(why == CullResult::ZeroArea ? counts_.culled_zero : counts_.culled_back);
    ++tracker_.at(counts_, fmt::Tap::screen).culled;
    return;
  }
  if (sink) sink->cull(fmt::cull_beat_t::from_prim(*culled));
  auto set = rs_setup(cfg_, *culled, uint64_t(state_.attr_en));
  if (!set) {
    ++counts_.dropped_box;
    return;
  }
  if (sink) sink->setup(fmt::setup_beat_t::from_prim(*set));
  ++counts_.triangles_drawn;
  ++tracker_.at(counts_, fmt::Tap::setup).triangles_drawn;
  spans_.clear();
  counts_.rows += rs_span(*set, spans_, state_);
  for (const fmt::span_t& s : spans_) {
    ++counts_.spans;
    if (sink) {
      sink->span(fmt::span_beat_t::from_prim(s));
      sink->fifo(fmt::span_beat_t::from_prim(s));  // the span FIFO passes every span unchanged
    }
    back_.emplace_back(s);
  }
}

bool ModelCore::step(StageSink* sink) {
  if (back_.empty()) return false;
  if (const auto* st = std::get_if<fmt::draw_state_t>(&back_.front())) {
    back_state_ = *st;
    if (sink) {
#define RS_TOKEN_ON(name, type, from, to) \
  if (fmt::Tap::name > fmt::Tap::fifo) sink->name(fmt::type::from_state(back_state_));
      RS_TAPS(RS_TOKEN_ON)
#undef RS_TOKEN_ON
    }
    for (int s = int(fmt::Tap::fifo) + 1; s < fmt::NUM_TAPS; ++s) tracker_.token(fmt::Tap(s));
  } else {
    step_span(std::get<fmt::span_t>(back_.front()), sink);
  }
  back_.pop_front();
  return true;
}

void ModelCore::step_span(const fmt::span_t& s, StageSink* sink) {
  const fmt::draw_state_t& st = back_state_;
  DrawCounts& d = tracker_.at(counts_, fmt::Tap::interp);
  frags_.clear();
  rs_interp(s, frags_, st);
  const bool textured = st.tex_combine != fmt::tex_combine_e::TexOff;
  const bool shaded = shades_per_pixel(st);
  if (textured && !tex_) tex_ = std::make_unique<TexMemory>();
  for (const fmt::interp_frag_t& in : frags_) {
    if (sink) sink->interp(fmt::interp_beat_t::from_prim(in));
    TexSample ts;
    const fmt::frag_t t = textured ? rs_texture(st, in, *tex_, &ts) : in.frag;
    if (sink) sink->tex(fmt::frag_beat_t::from_prim(t));
    const fmt::frag_t f = shaded ? rs_shading(st, t) : t;
    if (shaded) {
      ++counts_.shaded;
      ++d.shaded;
    }
    if (textured) {
      ++counts_.textured;
      ++d.textured;
      counts_.texels += ts.texels;
    }
    ++counts_.fragments;
    ++d.fragments;
    mon_.frag(f);
    if (sink) sink->frag(fmt::frag_beat_t::from_prim(f));
    if (rs_depth(st, f, fb_)) {
      ++counts_.depth_pass;
      ++d.depth_pass;
      mon_.pass(f);
      if (sink) sink->pass(fmt::frag_beat_t::from_prim(f));
      const fmt::frag_t c = rs_rop(st, f, fb_);
      if (st.blend.en) {
        ++counts_.blended;
        ++d.blended;
      }
      if (sink) sink->color(fmt::frag_beat_t::from_prim(c));
      rs_color_write(c, fb_, st);
    } else {
      ++counts_.depth_fail;
      ++d.depth_fail;
    }
  }
}

Frame make_frame(const fmt::cfg_t& cfg, const std::vector<uint32_t>& color, const std::vector<uint32_t>& depth,
                 const FrameMonitor& mon) {
  Frame f(int(cfg.fb_w), int(cfg.fb_h));
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      f.color[f.index(x, y)] = color[FrameBuffer::addr(uint64_t(x), uint64_t(y))];
      f.depth[f.index(x, y)] = depth[FrameBuffer::addr(uint64_t(x), uint64_t(y))];
    }
  f.ids = mon.ids;
  f.overdraw = mon.overdraw;
  return f;
}

// What the read-back port gives: clear values where a pixel was not written since the clear.
Frame ModelCore::frame() const {
  if (!back_.empty()) throw std::logic_error("ModelCore::frame with spans taken but not stepped");
  Frame f(int(cfg_.fb_w), int(cfg_.fb_h));
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const size_t a = FrameBuffer::addr(uint64_t(x), uint64_t(y));
      f.color[f.index(x, y)] = fb_.color_at(a);
      f.depth[f.index(x, y)] = fb_.depth_at(a);
    }
  f.ids = mon_.ids;
  f.overdraw = mon_.overdraw;
  return f;
}

}  // namespace rs
