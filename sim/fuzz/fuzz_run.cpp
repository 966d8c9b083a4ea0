// A fuzzer's stream through both engines, and the shrinker (fuzz_run.hpp).
#include "fuzz/fuzz_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

#include "host/splitmix.hpp"
#include "host/to_hardware.hpp"
#include "stage_checker.hpp"

namespace rs::fuzz {

namespace {

// The first pixel at which two planes differ, or nothing.
std::optional<std::string> plane_diff(const char* plane, const Frame& f, const std::vector<uint32_t>& rtl,
                                      const std::vector<uint32_t>& model) {
  for (size_t i = 0; i < rtl.size() && i < model.size(); ++i)
    if (rtl[i] != model[i]) {
      std::ostringstream m;
      m << "frame: " << plane << " differs at (" << i % size_t(f.width) << ", " << i / size_t(f.width)
        << "): RTL 0x" << std::hex << rtl[i] << ", model 0x" << model[i];
      return m.str();
    }
  if (rtl.size() != model.size()) return std::string("frame: ") + plane + " sizes differ";
  return std::nullopt;
}

}  // namespace

namespace {

// A stream as the hardware takes it, made before any core is built or
// restarted (to_hardware() refuses what the input cannot hold).
struct Input {
  fmt::cfg_t cfg;
  std::vector<fmt::clip_beat_t> beats;
  host::TexPacking tex;
  explicit Input(const ClipStream& s) : cfg(make_cfg(s)), beats(to_hardware(s, cfg)), tex(texture_packing(s)) {}
};

Outcome run_on(CoreSim& sim, const Input& in, const StallPlan& stalls, const ModelInput& model_input) {
  const fmt::cfg_t& cfg = in.cfg;
  const auto& beats = in.beats;
  const host::TexPacking& tex = in.tex;
  Outcome o;
  for (const auto& b : beats) o.triangles += b.kind == fmt::beat_kind_e::BeatPrim;
  if (!tex.writes.empty()) sim.load_textures(tex);
  sim.clear();
  StageChecker checker(cfg, [&sim] { return sim.cycle(); });
  if (!tex.writes.empty()) checker.load_textures(tex);
  if (model_input) checker.set_model_input(model_input);
  try {
    o.cycles = sim.draw(beats, &checker, stalls);
    checker.finish();
  } catch (const StageMismatch& e) {
    o.failure = e.what();
  } catch (const AssertionError& e) {
    o.failure = std::string("RTL assertion: ") + e.what();
  } catch (const WatchdogError& e) {
    o.failure = std::string("watchdog: ") + e.what();
  }
  o.beats = checker.beats_checked();
  o.fragments = sim.counts().fragments;
  if (o.failure) return o;
  const Frame rtl = sim.frame(), model = checker.model().frame();
  if (auto d = plane_diff("colour", rtl, rtl.color, model.color)) o.failure = d;
  else if (auto e = plane_diff("depth", rtl, rtl.depth, model.depth)) o.failure = e;
  else if (sim.counts() != checker.model().counts()) o.failure = "counts: the RTL's and the model's differ";
  return o;
}

}  // namespace

Outcome run_stream(const ClipStream& s, const StallPlan& stalls, const ModelInput& model_input) {
  const Input in(s);
  CoreSim sim(in.cfg);
  return run_on(sim, in, stalls, model_input);
}

Outcome StreamRunner::run(const ClipStream& s, const StallPlan& stalls, const ModelInput& model_input) {
  const Input in(s);
  if (sim_) sim_->restart(in.cfg);
  else sim_ = std::make_unique<CoreSim>(in.cfg);
  // (A run that failed leaves the core mid-draw; the next restart resets it.)
  return run_on(*sim_, in, stalls, model_input);
}

ModelInput self_check_mutation() {
  auto blending = std::make_shared<bool>(false);
  return [blending](const fmt::clip_beat_t& b) {
    if (b.kind != fmt::beat_kind_e::BeatPrim) {
      *blending = b.state.blend.en != 0;
      return b;
    }
    fmt::clip_beat_t m = b;
    auto& v0 = m.prim.v[0];
    constexpr uint64_t top = (uint64_t(1) << fmt::VTX_ATTR_BITS) - 1;
    if (*blending && v0.x > 0 && v0.attr[fmt::ATTR_R] < top) ++v0.attr[fmt::ATTR_R];
    return m;
  };
}

namespace {

// The stream without triangles [a, b): draws keep their order, a draw left
// without triangles goes (and so does one that had none).
ClipStream without_tris(const ClipStream& s, size_t a, size_t b) {
  ClipStream t = s;
  t.tris.erase(t.tris.begin() + std::ptrdiff_t(a), t.tris.begin() + std::ptrdiff_t(b));
  const auto list = s.draw_list();
  t.draws.clear();
  const size_t cut = b - a;
  for (size_t k = 0; k < list.size(); ++k) {
    auto [first, end] = s.draw_range(list, k);
    const auto keep = [&](size_t i) { return i < a ? i : i >= b ? i - cut : a; };
    const size_t nf = keep(first), ne = keep(end);
    if (ne > nf) t.draws.push_back({list[k].state, nf});
  }
  return t;
}

// The stream without draw k (and its triangles).
ClipStream without_draw(const ClipStream& s, size_t k) {
  const auto list = s.draw_list();
  auto [first, end] = s.draw_range(list, k);
  return without_tris(s, first, end);  // (a draw without triangles goes in any case)
}

// The textures no draw uses go, the others keep their order (the draws' indices follow).
ClipStream without_unused_textures(const ClipStream& s) {
  std::vector<bool> used(s.textures.size(), false);
  for (const auto& d : s.draws)
    if (d.state.tex.combine != fmt::tex_combine_e::TexOff && d.state.tex.texture < used.size())
      used[d.state.tex.texture] = true;
  ClipStream t = s;
  t.textures.clear();
  std::vector<size_t> index(s.textures.size(), 0);
  for (size_t i = 0; i < s.textures.size(); ++i)
    if (used[i]) {
      index[i] = t.textures.size();
      t.textures.push_back(s.textures[i]);
    }
  for (auto& d : t.draws)
    if (d.state.tex.combine != fmt::tex_combine_e::TexOff) d.state.tex.texture = index[d.state.tex.texture];
  return t;
}

// A position rounded to multiples of 2^-bits (bits may be negative: coarser than 1).
double coarser(double v, int bits) { return std::ldexp(std::round(std::ldexp(v, bits)), -bits); }

}  // namespace

ClipStream shrink(ClipStream s, const std::function<bool(const ClipStream&)>& fails, ShrinkLog& log,
                  const std::function<void(const std::string&)>& progress) {
  log.draws_before = s.draw_list().size();
  log.triangles_before = s.tris.size();
  const auto attempt = [&](const ClipStream& t, const std::string& what) {
    ++log.runs;
    bool f = false;
    try {
      f = fails(t);
    } catch (const InputRangeError&) {
      f = false;  // a simplification the hardware cannot take is no simplification
    }
    if (f) {
      s = t;
      if (progress) progress(what);
    }
    return f;
  };
  for (bool changed = true; changed;) {
    changed = false;
    // Draws, from the last: each one that can go, with its triangles.
    for (size_t k = s.draw_list().size(); k-- > 0 && s.draw_list().size() > 1;)
      if (attempt(without_draw(s, k), "dropped draw " + std::to_string(k))) changed = true;
    // Triangles: chunks of half the stream, then quarters, ... then one at a time.
    for (size_t chunk = std::max<size_t>(s.tris.size() / 2, 1); chunk >= 1; chunk /= 2) {
      for (size_t a = 0; a < s.tris.size() && s.tris.size() > 1;) {
        const size_t b = std::min(a + chunk, s.tris.size());
        if (b - a < s.tris.size() && attempt(without_tris(s, a, b), "dropped triangles " + std::to_string(a) +
                                                                         ".." + std::to_string(b - 1)))
          changed = true;
        else
          a = b;
      }
      if (chunk == 1) break;
    }
    // Each draw's state towards the defaults, a field at a time.
    for (size_t k = 0; k < s.draws.size(); ++k) {
      const DrawState def{};
      const auto field = [&](const char* name, auto set) {
        ClipStream t = s;
        set(t.draws[k].state);
        if (!(t.draws[k].state == s.draws[k].state) &&
            attempt(t, std::string("draw ") + std::to_string(k) + ": default " + name))
          changed = true;
      };
      field("cull", [&](DrawState& d) { d.cull = def.cull; });
      field("depth test", [&](DrawState& d) { d.depth_test = def.depth_test; d.depth_func = def.depth_func; });
      field("depth write", [&](DrawState& d) { d.depth_write = def.depth_write; });
      field("colour write", [&](DrawState& d) { d.color_write = def.color_write; });
      field("attributes", [&](DrawState& d) { d.attrs = def.attrs; });
      field("texturing", [&](DrawState& d) { d.tex = def.tex; });
      field("filter", [&](DrawState& d) { d.tex.filter = def.tex.filter; });
      field("wraps", [&](DrawState& d) { d.tex.wrap_u = def.tex.wrap_u; d.tex.wrap_v = def.tex.wrap_v; });
      field("level of detail", [&](DrawState& d) {
        d.tex.lod_bias = def.tex.lod_bias, d.tex.lod_min = def.tex.lod_min, d.tex.lod_max = def.tex.lod_max;
      });
      field("projection", [&](DrawState& d) { d.tex.affine = def.tex.affine; });
      field("blending", [&](DrawState& d) { d.blend = def.blend; });
      field("shading", [&](DrawState& d) { d.shade = def.shade; });
    }
    {
      ClipStream t = without_unused_textures(s);
      if (t.textures.size() < s.textures.size() && attempt(t, "dropped unused textures")) changed = true;
    }
    // Each vertex's values towards the defaults, its position to fewer bits.
    for (size_t i = 0; i < s.tris.size(); ++i)
      for (int j = 0; j < 3; ++j) {
        const ClipVertex def{};
        const auto value = [&](const std::string& name, auto set) {
          ClipStream t = s;
          ClipVertex& v = t.tris[i].v[j];
          set(v);
          if (std::memcmp(&v, &s.tris[i].v[j], sizeof v) == 0) return false;
          if (!attempt(t, "triangle " + std::to_string(i) + " vertex " + std::to_string(j) + ": " + name)) return false;
          changed = true;
          return true;
        };
        value("default colour", [&](ClipVertex& v) { v.rgba = def.rgba; });
        value("default uv", [&](ClipVertex& v) { v.uv = def.uv; });
        value("default normal", [&](ClipVertex& v) { v.normal = def.normal; });
        value("default generic", [&](ClipVertex& v) { v.generic = def.generic; });
        value("default light and view", [&](ClipVertex& v) { v.light = def.light, v.view = def.view; });
        // The position to the fewest fraction bits that still fail, from whole numbers up.
        for (int bits : {0, 2, 4, 8, 12, 16})
          if (value("position to steps of 2^-" + std::to_string(bits), [&](ClipVertex& v) {
                for (int c = 0; c < 4; ++c) v.pos[c] = coarser(v.pos[c], bits);
              }))
            break;
      }
  }
  log.draws_after = s.draw_list().size();
  log.triangles_after = s.tris.size();
  return s;
}

StallPlan stream_stalls(uint64_t seed) {
  SplitMix64 g(seed ^ 0x5741'4C4C'5354'414Cull);
  StallPlan p;
  p.seed = uint32_t(g.next());
  if (g.uniform() < 1.0 / 3) return p;
  p.input_gap = g.uniform(0.0, 0.6);
  p.output_stall = g.uniform(0.0, 0.6);
  if (g.uniform() < 0.5) p.tap_stall = g.uniform(0.0, 0.4);
  return p;
}

}  // namespace rs::fuzz
