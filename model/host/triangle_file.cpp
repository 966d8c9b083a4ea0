#include "host/triangle_file.hpp"

#include "host/input_file.hpp"
#include "host/reaction_diffusion.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

namespace rs {
namespace {

std::vector<std::string_view> split_blanks(std::string_view line) {
  std::vector<std::string_view> tokens;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

// Reports problems of one line as InputError("file:line: what").
class LineContext {
 public:
  LineContext(const std::string& path, int line) : path_(path), line_(line) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line_) + ": " + what);
  }

 private:
  const std::string& path_;
  int line_;
};

// A token for a message, quoted and escaped.
std::string in_quotes(std::string_view tok) {
  std::string q(1, '\'');
  q += printable(tok);
  q += '\'';
  return q;
}

// A leading '+', which std::from_chars does not take, before a digit or '.'.
std::string_view without_plus(std::string_view tok) {
  if (tok.size() > 1 && tok[0] == '+' && tok[1] != '-' && tok[1] != '+') tok.remove_prefix(1);
  return tok;
}

// The whole token must be a finite number; it is read as a double (the
// nearest double to the decimal). A value too small for a double's range
// reads as what it rounds to (0 or a subnormal): it is finite, and the
// hardware's input format holds nothing that small anyway. Too large a
// value is refused.
double parse_number(std::string_view tok, const LineContext& ctx, const std::string& what) {
  const std::string_view digits = without_plus(tok);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range && ptr == digits.data() + digits.size()) {
    // from_chars reports underflow and overflow alike; strtod tells them apart.
    const std::string s(digits);
    errno = 0;
    const double v = std::strtod(s.c_str(), nullptr);
    if (std::fabs(v) <= std::numeric_limits<double>::min()) return v;
    ctx.fail(what + " " + in_quotes(tok) + " is too large for a double");
  }
  if (ec != std::errc() || ptr != digits.data() + digits.size())
    ctx.fail(what + " " + in_quotes(tok) + " is not a number");
  if (std::isnan(value)) ctx.fail(what + " is NaN");
  if (std::isinf(value)) ctx.fail(what + " is infinite");
  return value;
}

int parse_int(std::string_view tok, const LineContext& ctx, const std::string& what) {
  const std::string_view digits = without_plus(tok);
  int value = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || ptr != digits.data() + digits.size()) {
    ctx.fail(what + " " + in_quotes(tok) + " is not an integer");
  }
  return value;
}

// The words of a draw line's values, in the order of their enums.
constexpr const char* kCullWords[] = {"none", "back", "front"};
constexpr const char* kDepthWords[] = {"never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"};
constexpr const char* kChannelLetters = "rgba";  // bit c of the colour write mask
constexpr const char* kCombineWords[] = {"off", "replace", "modulate"};
constexpr const char* kFilterWords[] = {"nearest", "bilinear", "nearest_mip_nearest", "bilinear_mip_nearest",
                                        "trilinear"};
constexpr const char* kWrapWords[] = {"repeat", "clamp", "mirror"};
constexpr const char* kProjWords[] = {"persp", "affine"};
// blend_factor_e's values in order.
constexpr const char* kFactorWords[] = {"zero", "one", "src_alpha", "one_minus_src_alpha", "dst_alpha",
                                        "one_minus_dst_alpha"};
constexpr const char* kShadeWords[] = {"gouraud", "phong", "toon"};  // shade_mode_e's values
constexpr const char* kDrawKeys =
    "cull, depth, zwrite, cwrite, attrs, tex, texture, filter, wrap, wrapu, wrapv, lod_bias, lod_min, lod_max, proj, "
    "blend, shade, kd, ks, ambient, le or shine";
// The 8.8 range of the level-of-detail values, in levels.
constexpr double kLodLow = -128.0;
constexpr double kLodHigh = 127.99609375;

std::string cull_word(fmt::cull_mode_e m) { return kCullWords[int(m)]; }

// The index of `val` among `words`, -1 if it is none of them.
template <size_t N>
int word_index(std::string_view val, const char* const (&words)[N]) {
  for (size_t k = 0; k < N; ++k)
    if (val == words[k]) return int(k);
  return -1;
}

// "a, b or c".
template <size_t N>
std::string word_list(const char* const (&words)[N]) {
  std::string l;
  for (size_t k = 0; k < N; ++k) l += std::string(k == 0 ? "" : k + 1 == N ? " or " : ", ") + words[k];
  return l;
}

// The word of an enum's value for the writer; a value outside the enum cannot be written.
template <size_t N, typename E>
std::string word_of(const char* const (&words)[N], E v, const char* what) {
  const auto k = static_cast<size_t>(v);
  if (k >= N) throw std::runtime_error(std::string(what) + " " + std::to_string(k) + " has no word in a triangle file");
  return words[k];
}

// blend=off|alpha|add|SRC,DST|SRC,DST,SRC_A,DST_A: two factors set R, G, B
// and A alike.
BlendDraw parse_blend(std::string_view val, const LineContext& ctx) {
  if (val == "off") return {};
  if (val == "alpha") return BlendDraw::alpha();
  if (val == "add") return BlendDraw::additive();
  std::vector<fmt::blend_factor_e> f;
  size_t start = 0;
  for (;;) {
    const size_t comma = val.find(',', start);
    const std::string_view w = val.substr(start, comma == std::string_view::npos ? val.npos : comma - start);
    const int m = word_index(w, kFactorWords);
    if (m < 0)
      ctx.fail("unknown blend factor " + in_quotes(w) + " in blend=" + printable(val) + " (expected " +
               word_list(kFactorWords) + ")");
    f.push_back(fmt::blend_factor_e(m));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (f.size() != 2 && f.size() != 4)
    ctx.fail("blend=" + printable(val) + " has " + std::to_string(f.size()) +
             " factors (expected off, alpha, add, SRC,DST or SRC,DST,SRC_A,DST_A)");
  return {true, f[0], f[1], f.size() == 4 ? f[2] : f[0], f.size() == 4 ? f[3] : f[1]};
}

// R,G,B: three numbers in [0, 1].
glm::vec3 parse_rgb(std::string_view key, std::string_view val, const LineContext& ctx) {
  glm::vec3 c(0.0f);
  size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const size_t comma = val.find(',', start);
    if ((k < 2) != (comma != std::string_view::npos))
      ctx.fail(std::string(key) + "=" + printable(val) + " is not three numbers R,G,B");
    const std::string_view t = val.substr(start, comma == std::string_view::npos ? val.npos : comma - start);
    const double x = parse_number(t, ctx, std::string(key) + " component " + std::to_string(k));
    if (!(x >= 0.0 && x <= 1.0)) ctx.fail(std::string(key) + " component " + printable(t) + " outside [0, 1]");
    c[k] = float(x);
    start = comma + 1;
  }
  return c;
}

std::string rgb_word(const glm::vec3& c) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g,%.9g,%.9g", double(c.r), double(c.g), double(c.b));
  return b;
}

// draw [cull=none|back|front] [depth=off|FUNC] [zwrite=0|1] [cwrite=rgba|none|...] [attrs=all|NAME,...]
//      [tex=off|replace|modulate] [texture=INDEX] [filter=...] [wrap=...|wrapu=... wrapv=...]
//      [lod_bias=X] [lod_min=X] [lod_max=X] [proj=persp|affine]
//      [blend=off|alpha|add|SRC,DST|SRC,DST,SRC_A,DST_A]
//      [shade=gouraud|phong|toon] [kd=base|R,G,B] [ks=R,G,B] [ambient=R,G,B] [le=R,G,B] [shine=N]
// `textures`: how many texture lines came before it.
DrawState parse_draw(const std::vector<std::string_view>& tok, const LineContext& ctx, size_t textures) {
  DrawState st;
  std::vector<std::string> seen;
  auto given = [&seen](const char* k) { return std::find(seen.begin(), seen.end(), k) != seen.end(); };
  for (size_t i = 1; i < tok.size(); ++i) {
    const std::string_view t = tok[i];
    const size_t eq = t.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == t.size())
      ctx.fail("draw setting " + in_quotes(t) + " is not KEY=VALUE (keys: " + kDrawKeys + ")");
    const std::string key(t.substr(0, eq));
    const std::string_view val = t.substr(eq + 1);
    if (given(key.c_str())) ctx.fail("draw setting " + in_quotes(key) + " given twice");
    seen.push_back(key);
    if (key == "cull") {
      int m = -1;
      for (int k = 0; k < 3; ++k)
        if (val == kCullWords[k]) m = k;
      if (m < 0) ctx.fail("unknown cull mode " + in_quotes(val) + " (expected none, back or front)");
      st.cull = fmt::cull_mode_e(m);
    } else if (key == "depth") {
      if (val == "off") {
        st.depth_test = false;
      } else {
        int f = -1;
        for (int k = 0; k < 8; ++k)
          if (val == kDepthWords[k]) f = k;
        if (f < 0)
          ctx.fail("unknown depth function " + in_quotes(val) +
                   " (expected off, never, less, equal, lequal, greater, notequal, gequal or always)");
        st.depth_test = true;
        st.depth_func = fmt::depth_func_e(f);
      }
    } else if (key == "zwrite") {
      if (val != "0" && val != "1") ctx.fail("zwrite " + in_quotes(val) + " is not 0 or 1");
      st.depth_write = val == "1";
    } else if (key == "cwrite") {
      st.color_write = 0;
      if (val != "none") {
        for (const char c : val) {
          const char* p = std::strchr(kChannelLetters, c);
          if (c == '\0' || !p) ctx.fail("colour write mask " + in_quotes(val) + " is not none or letters of rgba");
          const unsigned bit = 1u << (p - kChannelLetters);
          if (st.color_write & bit) ctx.fail("colour write mask " + in_quotes(val) + " names a channel twice");
          st.color_write |= bit;
        }
      }
    } else if (key == "attrs") {
      if (val != "all") {
        size_t start = 0;
        for (;;) {
          const size_t comma = val.find(',', start);
          const std::string_view name = val.substr(start, comma == std::string_view::npos ? val.npos : comma - start);
          if (name.empty()) ctx.fail("attribute list " + in_quotes(val) + " has an empty name");
          for (const char c : name)
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
              ctx.fail("attribute name " + in_quotes(name) + " is not a word");
          st.attrs.emplace_back(name);
          if (comma == std::string_view::npos) break;
          start = comma + 1;
        }
      }
    } else if (key == "tex") {
      const int m = word_index(val, kCombineWords);
      if (m < 0) ctx.fail("unknown texture combine " + in_quotes(val) + " (expected " + word_list(kCombineWords) + ")");
      st.tex.combine = fmt::tex_combine_e(m);
    } else if (key == "texture") {
      const int k = parse_int(val, ctx, "texture index");
      if (k < 0 || size_t(k) >= textures) {
        ctx.fail("texture=" + printable(val) + " names no texture (" +
                 (textures == 0 ? std::string("no texture line above")
                                : "the texture lines above define 0.." + std::to_string(textures - 1)) +
                 ")");
      }
      st.tex.texture = size_t(k);
    } else if (key == "filter") {
      const int m = word_index(val, kFilterWords);
      if (m < 0) ctx.fail("unknown texture filter " + in_quotes(val) + " (expected " + word_list(kFilterWords) + ")");
      st.tex.filter = fmt::tex_filter_e(m);
    } else if (key == "wrap" || key == "wrapu" || key == "wrapv") {
      if (key == "wrap" ? given("wrapu") || given("wrapv") : given("wrap"))
        ctx.fail("'wrap' sets both axes: give wrap, or wrapu and wrapv, not both");
      const int m = word_index(val, kWrapWords);
      if (m < 0) ctx.fail("unknown wrap mode " + in_quotes(val) + " (expected " + word_list(kWrapWords) + ")");
      if (key != "wrapv") st.tex.wrap_u = fmt::tex_wrap_e(m);
      if (key != "wrapu") st.tex.wrap_v = fmt::tex_wrap_e(m);
    } else if (key == "lod_bias" || key == "lod_min" || key == "lod_max") {
      const double x = parse_number(val, ctx, key);
      if (x < kLodLow || x > kLodHigh)
        ctx.fail(key + " " + printable(val) + " not in [-128, 127.99609375] (levels, 8.8)");
      (key == "lod_bias" ? st.tex.lod_bias : key == "lod_min" ? st.tex.lod_min : st.tex.lod_max) = x;
    } else if (key == "proj") {
      const int m = word_index(val, kProjWords);
      if (m < 0) ctx.fail("unknown projection " + in_quotes(val) + " (expected " + word_list(kProjWords) + ")");
      st.tex.affine = m == 1;
    } else if (key == "blend") {
      st.blend = parse_blend(val, ctx);
    } else if (key == "shade") {
      const int m = word_index(val, kShadeWords);
      if (m < 0) ctx.fail("unknown shading " + in_quotes(val) + " (expected " + word_list(kShadeWords) + ")");
      st.shade.mode = fmt::shade_mode_e(m);
    } else if (key == "kd") {
      st.shade.kd_from_base = val == "base";
      if (!st.shade.kd_from_base) st.shade.kd = parse_rgb(key, val, ctx);
    } else if (key == "ks" || key == "ambient" || key == "le") {
      (key == "ks" ? st.shade.ks : key == "le" ? st.shade.le : st.shade.ambient) = parse_rgb(key, val, ctx);
    } else if (key == "shine") {
      const int n = parse_int(val, ctx, "shine");
      if (n < 0 || n >= (1 << fmt::SHADE_SHINE_BITS))
        ctx.fail("shine " + printable(val) + " outside 0.." + std::to_string((1 << fmt::SHADE_SHINE_BITS) - 1));
      st.shade.shine = n;
    } else {
      ctx.fail("unknown draw setting " + in_quotes(key) + " (expected " + kDrawKeys + ")");
    }
  }
  if (st.tex.combine != fmt::tex_combine_e::TexOff && st.tex.texture >= textures) {
    ctx.fail("the draw textures (tex=" + std::string(kCombineWords[int(st.tex.combine)]) + ") with texture " +
             std::to_string(st.tex.texture) + ", which no texture line above defines");
  }
  return st;
}

// A texture line's colour: exactly 8 hex digits, the texel AABBGGRR (R in bits 7:0).
uint32_t parse_hex_colour(std::string_view tok, const LineContext& ctx) {
  uint32_t value = 0;
  const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value, 16);
  if (tok.size() != 8 || ec != std::errc() || ptr != tok.data() + tok.size())
    ctx.fail("checker colour " + in_quotes(tok) + " is not 8 hex digits (AABBGGRR: R in bits 7:0)");
  return value;
}

// texture INDEX checker LOG2W LOG2H CELL C0 C1 [levels=N] | texture INDEX file PATH [levels=N]
// | texture INDEX gray_scott LOG2 FEED KILL DA DB DT STEPS SEED C0 C1 [levels=N]
// (the index already checked): the texture, its source set. `path`: the triangle file's.
host::Texture parse_texture(const std::vector<std::string_view>& tok, const LineContext& ctx, const std::string& path) {
  std::vector<std::string_view> args(tok.begin() + 2, tok.end());  // the kind and its words
  int levels = 0;                                                  // the full pyramid
  if (args.size() > 1 && args.back().substr(0, 7) == "levels=") {
    levels = parse_int(args.back().substr(7), ctx, "texture levels");
    if (levels < 1) ctx.fail("texture levels=" + std::to_string(levels) + " is not at least 1");
    args.pop_back();
  }
  host::Texture t;
  try {
    if (args[0] == "checker") {
      if (args.size() != 6)
        ctx.fail("'texture INDEX checker' needs 5 values (LOG2W LOG2H CELL C0 C1), got " +
                 std::to_string(args.size() - 1));
      const int lw = parse_int(args[1], ctx, "checker width log2");
      const int lh = parse_int(args[2], ctx, "checker height log2");
      const int max = int(fmt::TEX_LOG2_MAX);
      if (lw < 0 || lw > max)
        ctx.fail("checker width log2 " + std::to_string(lw) + " not in 0.." + std::to_string(max));
      if (lh < 0 || lh > max)
        ctx.fail("checker height log2 " + std::to_string(lh) + " not in 0.." + std::to_string(max));
      const int cell = parse_int(args[3], ctx, "checker cell");
      if (cell < 1 || cell > (1 << max))
        ctx.fail("checker cell " + std::to_string(cell) + " not in 1.." + std::to_string(1 << max));
      const uint32_t c0 = parse_hex_colour(args[4], ctx), c1 = parse_hex_colour(args[5], ctx);
      t = host::checker_texture(lw, lh, cell, c0, c1, levels);
    } else if (args[0] == "gray_scott") {
      if (args.size() != 11)
        ctx.fail("'texture INDEX gray_scott' needs 10 values (LOG2 FEED KILL DA DB DT STEPS SEED C0 C1), got " +
                 std::to_string(args.size() - 1));
      const int lg = parse_int(args[1], ctx, "gray_scott size log2");
      if (lg < 1 || lg > int(fmt::TEX_LOG2_MAX))
        ctx.fail("gray_scott size log2 " + std::to_string(lg) + " not in 1.." + std::to_string(fmt::TEX_LOG2_MAX));
      host::GrayScottParams gp;
      float* const fields[5] = {&gp.feed, &gp.kill, &gp.diffusion_a, &gp.diffusion_b, &gp.dt};
      const char* const names[5] = {"feed", "kill", "diffusion_a", "diffusion_b", "dt"};
      for (int k = 0; k < 5; ++k) {
        const double x = parse_number(args[size_t(2 + k)], ctx, std::string("gray_scott ") + names[k]);
        if (!(x >= 0.0 && x <= 2.0)) ctx.fail(std::string("gray_scott ") + names[k] + " " + printable(args[size_t(2 + k)]) + " not in [0, 2]");
        *fields[k] = float(x);
      }
      gp.steps = parse_int(args[7], ctx, "gray_scott steps");
      if (gp.steps < 0 || gp.steps > 1000000) ctx.fail("gray_scott steps " + std::to_string(gp.steps) + " not in 0..1000000");
      const int seed = parse_int(args[8], ctx, "gray_scott seed");
      if (seed < 0) ctx.fail("gray_scott seed " + std::to_string(seed) + " is negative");
      gp.seed = uint64_t(seed);
      t = host::gray_scott_texture(lg, gp, parse_hex_colour(args[9], ctx), parse_hex_colour(args[10], ctx), levels);
    } else if (args[0] == "file") {
      if (args.size() != 2)
        ctx.fail("'texture INDEX file' needs one PATH (no blanks), got " + std::to_string(args.size() - 1) + " words");
      const std::filesystem::path p(args[1]);
      const std::filesystem::path file = p.is_absolute() ? p : std::filesystem::path(path).parent_path() / p;
      t = host::load_texture(file.string(), levels);
    } else {
      ctx.fail("unknown texture kind " + in_quotes(args[0]) + " (expected checker, gray_scott or file)");
    }
  } catch (const host::TextureError& e) {
    ctx.fail(printable(e.what()));
  }
  if (levels > int(t.levels.size())) {
    ctx.fail("texture levels=" + std::to_string(levels) + ": the full pyramid of a " + std::to_string(1 << t.log2_w) +
             " x " + std::to_string(1 << t.log2_h) + " texture has " + std::to_string(t.levels.size()));
  }
  return t;
}

// The words of texture `i`'s line after the index, from its source: a file's
// path made absolute (a dump need not lie in the folder the path was relative to).
std::string texture_words(size_t i, const host::Texture& t) {
  const std::string name = "texture " + std::to_string(i) + " (" + std::to_string(1 << t.log2_w) + " x " +
                           std::to_string(1 << t.log2_h) + ")";
  const std::string& s = t.source;
  if (s.rfind("checker ", 0) == 0 || s.rfind("gray_scott ", 0) == 0) return s;
  if (s.rfind("file ", 0) == 0) {
    std::string file = s.substr(5), tail;
    const size_t lv = file.rfind(" levels=");
    if (lv != std::string::npos) {
      tail = file.substr(lv);
      file.resize(lv);
    }
    const std::string abs = std::filesystem::absolute(file).string();
    if (abs.find_first_of(" \t\r\v\f#") != std::string::npos)
      throw std::runtime_error(name + ": its file " + in_quotes(abs) +
                               " has a blank or '#', which a triangle file cannot hold");
    return "file " + abs + tail;
  }
  throw std::runtime_error(name + " has no source a triangle file can name (" +
                           (s.empty() ? std::string("made neither by checker_texture nor by load_texture")
                                      : "unknown source " + in_quotes(s)) +
                           ")");
}

// A draw line for a state, every setting written out.
std::string draw_line(const DrawState& st) {
  std::string l = "draw cull=" + cull_word(st.cull) + " depth=" +
                  (st.depth_test ? kDepthWords[int(st.depth_func)] : "off") + " zwrite=" + (st.depth_write ? "1" : "0") +
                  " cwrite=";
  if (st.color_write == 0) l += "none";
  for (int c = 0; c < 4; ++c)
    if ((st.color_write >> c) & 1) l += kChannelLetters[c];
  l += " attrs=";
  if (st.attrs.empty()) l += "all";
  for (size_t i = 0; i < st.attrs.size(); ++i) l += (i ? "," : "") + st.attrs[i];
  // The texture settings only where they differ from the defaults.
  const TexDraw def{}, &x = st.tex;
  if (x.combine != def.combine) l += " tex=" + word_of(kCombineWords, x.combine, "texture combine");
  if (x.texture != def.texture) l += " texture=" + std::to_string(x.texture);
  if (x.filter != def.filter) l += " filter=" + word_of(kFilterWords, x.filter, "texture filter");
  if (x.wrap_u == x.wrap_v) {
    if (x.wrap_u != def.wrap_u) l += " wrap=" + word_of(kWrapWords, x.wrap_u, "wrap mode");
  } else {
    if (x.wrap_u != def.wrap_u) l += " wrapu=" + word_of(kWrapWords, x.wrap_u, "wrap mode");
    if (x.wrap_v != def.wrap_v) l += " wrapv=" + word_of(kWrapWords, x.wrap_v, "wrap mode");
  }
  const struct {
    const char* key;
    double value, def;
  } lods[] = {
      {"lod_bias", x.lod_bias, def.lod_bias}, {"lod_min", x.lod_min, def.lod_min}, {"lod_max", x.lod_max, def.lod_max}};
  for (const auto& lod : lods) {
    if (std::memcmp(&lod.value, &lod.def, sizeof lod.value) == 0) continue;  // a -0 bias is written: bit for bit
    char num[32];
    std::snprintf(num, sizeof num, "%.17g", lod.value);
    l += std::string(" ") + lod.key + "=" + num;
  }
  if (x.affine != def.affine) l += " proj=" + std::string(kProjWords[x.affine ? 1 : 0]);
  // Shading only for a draw that shades per pixel (Gouraud writes nothing: files stay as they were).
  const ShadeDraw& sh = st.shade;
  if (sh.mode != fmt::shade_mode_e::ShadeGouraud) {
    l += " shade=" + word_of(kShadeWords, sh.mode, "shading mode");
    l += " kd=" + (sh.kd_from_base ? std::string("base") : rgb_word(sh.kd));
    l += " ks=" + rgb_word(sh.ks) + " ambient=" + rgb_word(sh.ambient) + " le=" + rgb_word(sh.le) +
         " shine=" + std::to_string(sh.shine);
  }
  // Blending only where it is on (off writes nothing: files without blending stay as they were).
  const BlendDraw& b = st.blend;
  if (b.en)
    l += " blend=" + word_of(kFactorWords, b.src_rgb, "blend factor") + "," +
         word_of(kFactorWords, b.dst_rgb, "blend factor") + "," + word_of(kFactorWords, b.src_a, "blend factor") + "," +
         word_of(kFactorWords, b.dst_a, "blend factor");
  return l;
}

}  // namespace

std::string printable(std::string_view s) {
  static const char* hex = "0123456789abcdef";
  std::string r;
  r.reserve(s.size());
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\t') {
      r += "\\t";
    } else if (c >= 0x20 && c < 0x7f && c != '\\') {
      r += ch;
    } else if (c == '\\') {
      r += "\\\\";
    } else {
      r += "\\x";
      r += hex[c >> 4];
      r += hex[c & 15];
    }
  }
  return r;
}

void write_triangle_file(const std::string& path, const ClipStream& stream) {
  // What cannot be written is refused before the file is made.
  const std::vector<Draw> draws = stream.draw_list();
  std::vector<std::string> texture_lines, draw_lines;
  try {
    if (stream.textures.size() > size_t(fmt::TEX_DESCS))
      throw std::runtime_error(std::to_string(stream.textures.size()) + " textures: a triangle file holds at most " +
                               std::to_string(fmt::TEX_DESCS));
    for (size_t i = 0; i < stream.textures.size(); ++i) {
      if (!stream.textures[i]) throw std::runtime_error("texture " + std::to_string(i) + " is missing");
      texture_lines.push_back("texture " + std::to_string(i) + " " + texture_words(i, *stream.textures[i]));
    }
    for (size_t k = 0; k < draws.size(); ++k) {
      const TexDraw& x = draws[k].state.tex;
      if ((x.combine != fmt::tex_combine_e::TexOff || x.texture != TexDraw{}.texture) &&
          x.texture >= stream.textures.size())
        throw std::runtime_error("draw " + std::to_string(k) + " names texture " + std::to_string(x.texture) +
                                 ", but the stream has " + std::to_string(stream.textures.size()) + " textures");
      draw_lines.push_back(draw_line(draws[k].state));
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }

  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot create '" + path + "': " + std::strerror(errno));

  bool ok = std::fprintf(f, "# rastersim clip-space triangles: %zu\nviewport %d %d\n", stream.tris.size(), stream.width,
                         stream.height) > 0;
  for (const std::string& l : texture_lines) ok = ok && std::fprintf(f, "%s\n", l.c_str()) > 0;
  size_t next_draw = 0;
  for (size_t t = 0; t <= stream.tris.size(); ++t) {
    // The draws that start here (an empty draw is a line of its own).
    while (ok && next_draw < draws.size() && draws[next_draw].first == t)
      ok = std::fprintf(f, "%s\n", draw_lines[next_draw++].c_str()) > 0;
    if (!ok || t == stream.tris.size()) break;
    const ClipTriangle& tri = stream.tris[t];
    ok = std::fputs("tri", f) >= 0;
    for (const ClipVertex& v : tri.v) {
      for (int c = 0; c < 4; ++c) ok = ok && std::fprintf(f, " %.17g", v.pos[c]) > 0;
    }
    for (const ClipVertex& v : tri.v) {
      for (int c = 0; c < 4; ++c) ok = ok && std::fprintf(f, " %.9g", static_cast<double>(v.rgba[c])) > 0;
    }
    // The other per-vertex values, each group after its word (a float reads back exactly from %.9g).
    ok = ok && std::fputs(" uv", f) >= 0;
    for (const ClipVertex& v : tri.v)
      for (int c = 0; c < 2; ++c) ok = ok && std::fprintf(f, " %.9g", static_cast<double>(v.uv[c])) > 0;
    ok = ok && std::fputs(" normal", f) >= 0;
    for (const ClipVertex& v : tri.v)
      for (int c = 0; c < 3; ++c) ok = ok && std::fprintf(f, " %.9g", static_cast<double>(v.normal[c])) > 0;
    ok = ok && std::fputs(" generic", f) >= 0;
    for (const ClipVertex& v : tri.v)
      for (int c = 0; c < 3; ++c) ok = ok && std::fprintf(f, " %.9g", static_cast<double>(v.generic[c])) > 0;
    // The shading directions only where a vertex has other than the default (a
    // triangle not shaded per pixel writes as before they existed).
    for (const auto dir : {&ClipVertex::light, &ClipVertex::view}) {
      const ClipVertex def;
      bool given = false;
      for (const ClipVertex& v : tri.v) given = given || std::memcmp(&(v.*dir), &(def.*dir), sizeof def.light) != 0;
      if (!given) continue;
      ok = ok && std::fputs(dir == &ClipVertex::light ? " light" : " view", f) >= 0;
      for (const ClipVertex& v : tri.v)
        for (int c = 0; c < 3; ++c) ok = ok && std::fprintf(f, " %.9g", static_cast<double>((v.*dir)[c])) > 0;
    }
    ok = ok && std::fputc('\n', f) != EOF;
  }
  ok = ok && std::fflush(f) == 0 && !std::ferror(f);
  const int saved_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(path.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(ok ? errno : saved_errno));
  }
}

namespace {
// The words that open a 'tri' line's attribute groups.
constexpr const char* kGroupWords[] = {"uv", "normal", "generic", "light", "view"};
bool is_group_word(std::string_view t) {
  for (const char* w : kGroupWords)
    if (t == w) return true;
  return false;
}
// A token meant as a number: one that starts as numbers do (a sign, a digit,
// a '.'), or a word that reads as one (nan, inf). parse_number then says
// what is wrong with it; any other word ends a run of numbers.
bool is_number_token(std::string_view t) {
  if (t.empty()) return false;
  const char c = t[0];
  if (std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.') return true;
  double v = 0.0;
  return std::from_chars(t.data(), t.data() + t.size(), v).ptr == t.data() + t.size();
}
// Whether tok[i] is a word that ends a run of numbers without being a group's.
bool stray_word(const std::vector<std::string_view>& tok, std::size_t i) {
  return i < tok.size() && !is_group_word(tok[i]) && !is_number_token(tok[i]);
}
constexpr const char* kTriShape =
    "'tri' takes 12 numbers (x y z w per vertex) or 24 (then r g b a per vertex), then the groups uv, normal, "
    "generic, light or view, each a word and its numbers";
}  // namespace

ClipStream read_triangle_file(const std::string& path) {
  // A regular file, its size and line length bounded (host/input_file.hpp):
  // /dev/zero or a FIFO is refused before it is read.
  std::optional<InputFile> in;
  try {
    in.emplace(path, kTriangleFileInput);
  } catch (const InputFileError& e) {
    throw InputError(e.what());
  }
  auto next_line = [&](std::string& line) {
    try {
      return in->read_line(line);
    } catch (const InputFileError& e) {
      throw InputError(e.what());
    }
  };

  ClipStream stream;
  bool have_viewport = false;
  int viewport_line = 0;
  bool have_cull = false;
  bool have_draw = false;
  int line_no = 0;
  std::string line;
  while (next_line(line)) {
    ++line_no;
    const LineContext ctx(path, line_no);
    std::string_view text = line;
    if (line_no == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
    text = text.substr(0, text.find('#'));  // a comment runs to the end of the line
    const std::vector<std::string_view> tok = split_blanks(text);
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    const std::size_t nargs = tok.size() - 1;

    if (key == "viewport") {
      if (have_viewport) ctx.fail("duplicate 'viewport' line (first on line " + std::to_string(viewport_line) + ")");
      if (nargs != 2) ctx.fail("'viewport' needs 2 numbers (W H), got " + std::to_string(nargs));
      const int w = parse_int(tok[1], ctx, "viewport width");
      const int h = parse_int(tok[2], ctx, "viewport height");
      if (w < 1 || w > 4096) ctx.fail("viewport width " + std::to_string(w) + " not in 1..4096");
      if (h < 1 || h > 4096) ctx.fail("viewport height " + std::to_string(h) + " not in 1..4096");
      stream.width = w;
      stream.height = h;
      have_viewport = true;
      viewport_line = line_no;
    } else if (key == "cull") {
      if (have_cull) ctx.fail("duplicate 'cull' line");
      if (!stream.tris.empty()) ctx.fail("'cull' must come before the first triangle");
      if (have_draw) ctx.fail("'cull' cannot follow a 'draw' line (give the draw cull=back or cull=none)");
      if (nargs != 1) ctx.fail("'cull' needs one word (back or none), got " + std::to_string(nargs));
      if (tok[1] == "back") {
        stream.first_state().cull = fmt::cull_mode_e::CullBack;
      } else if (tok[1] == "none") {
        stream.first_state().cull = fmt::cull_mode_e::CullNone;
      } else {
        ctx.fail("unknown cull mode " + in_quotes(tok[1]) + " (expected back or none)");
      }
      have_cull = true;
    } else if (key == "draw") {
      if (have_cull) ctx.fail("'draw' cannot follow a 'cull' line (put cull=... on the draw lines instead)");
      const DrawState st = parse_draw(tok, ctx, stream.textures.size());
      // Triangles before the first draw line form a draw of the default state.
      if (!have_draw && !stream.tris.empty()) stream.first_state();
      stream.begin_draw(st);
      have_draw = true;
    } else if (key == "tri") {
      if (!have_viewport) ctx.fail("missing 'viewport W H' line before the first triangle");
      // The numbers before the first attribute group (uv, normal, generic, light, view): 12 or 24.
      // A word other than a group's ends them: after 12 or 24 numbers it is a
      // misnamed group ("color"), elsewhere a number that is not one.
      std::size_t nnum = 0;
      while (nnum < nargs && is_number_token(tok[1 + nnum])) ++nnum;
      if (stray_word(tok, 1 + nnum)) {
        const std::string w = in_quotes(tok[1 + nnum]), n = std::to_string(nnum);
        if (nnum == 12 || nnum == 24) ctx.fail("unknown word " + w + " after " + n + " numbers (" + kTriShape + ")");
        static const char* kName[8] = {"x", "y", "z", "w", "colour r", "colour g", "colour b", "colour a"};
        const std::string at = nnum < 24 ? "vertex " + std::to_string(nnum % 12 / 4) + " " +
                                               kName[nnum % 4 + (nnum < 12 ? 0 : 4)] + " "
                                         : "";
        ctx.fail(at + w + " is not a number (after " + n + " numbers; " + kTriShape + ")");
      }
      if (nnum < 12) ctx.fail("missing numbers: 'tri' needs 12 (or 24 with colours), got " + std::to_string(nnum));
      if (nnum > 12 && nnum < 24) {
        ctx.fail("missing colour numbers: 'tri' with colours needs 24 numbers, got " + std::to_string(nnum));
      }
      if (nnum > 24) ctx.fail("extra numbers: 'tri' takes 12 or 24, got " + std::to_string(nnum));
      ClipTriangle tri;
      static const char* kPosName[4] = {"x", "y", "z", "w"};
      static const char* kColName[4] = {"r", "g", "b", "a"};
      for (int v = 0; v < 3; ++v) {
        for (int c = 0; c < 4; ++c) {
          const std::string what = "vertex " + std::to_string(v) + " " + kPosName[c];
          tri.v[v].pos[c] = parse_number(tok[1 + 4 * v + c], ctx, what);
        }
      }
      if (nnum == 24) {
        for (int v = 0; v < 3; ++v) {
          for (int c = 0; c < 4; ++c) {
            const std::string what = "vertex " + std::to_string(v) + " colour " + kColName[c];
            const std::string_view t = tok[13 + 4 * v + c];
            const double x = parse_number(t, ctx, what);
            if (x < 0.0 || x > 1.0) ctx.fail(what + " = " + printable(t) + " outside [0, 1]");
            tri.v[v].rgba[c] = float(x);
          }
        }
      }
      // Values a group does not give are a fixed function of the position, as before the groups.
      for (ClipVertex& v : tri.v) derive_surface_values(v);
      bool seen[5] = {false, false, false, false, false};
      for (std::size_t i = 1 + nnum; i < tok.size();) {
        const std::string_view word = tok[i];
        const int g = word_index(word, kGroupWords);
        if (g < 0)
          ctx.fail("unknown word " + in_quotes(word) + " after the numbers (expected " + word_list(kGroupWords) + ")");
        if (seen[g]) ctx.fail("'" + std::string(word) + "' appears twice");
        seen[g] = true;
        const int per = g == 0 ? 2 : 3;  // components per vertex
        std::size_t n = 0;
        while (i + 1 + n < tok.size() && is_number_token(tok[i + 1 + n])) ++n;
        if (n != std::size_t(3 * per)) {
          const std::string need = "'" + std::string(word) + "' needs " + std::to_string(3 * per) + " numbers (" +
                                   std::to_string(per) + " per vertex), got " + std::to_string(n);
          if (stray_word(tok, i + 1 + n)) ctx.fail(in_quotes(tok[i + 1 + n]) + " is not a number (" + need + " before it)");
          ctx.fail(need);
        }
        // Texture coordinates in [-16, 16) (the rows' range), directions in [-1, 1], generic values in [0, 1].
        const double lo = g == 0 ? -16.0 : g == 2 ? 0.0 : -1.0;
        const double hi = g == 0 ? 16.0 : 1.0;
        for (int v = 0; v < 3; ++v)
          for (int c = 0; c < per; ++c) {
            const std::string what = "vertex " + std::to_string(v) + " " + std::string(word) + " " + std::to_string(c);
            const std::string_view t = tok[i + 1 + std::size_t(per * v + c)];
            const double x = parse_number(t, ctx, what);
            if (x < lo || (g == 0 ? x >= hi : x > hi)) {
              ctx.fail(what + " = " + printable(t) + (g == 0 ? " outside [-16, 16)" : g == 2 ? " outside [0, 1]" : " outside [-1, 1]"));
            }
            if (g == 0) tri.v[v].uv[c] = float(x);
            if (g == 1) tri.v[v].normal[c] = float(x);
            if (g == 2) tri.v[v].generic[c] = float(x);
            if (g == 3) tri.v[v].light[c] = float(x);
            if (g == 4) tri.v[v].view[c] = float(x);
          }
        i += 1 + n;
      }
      stream.tris.push_back(tri);
    } else if (key == "texture") {
      if (!stream.tris.empty()) ctx.fail("'texture' lines come before the first triangle");
      if (nargs < 2)
        ctx.fail("'texture' needs an index and a kind (texture INDEX checker LOG2W LOG2H CELL C0 C1, "
                 "or texture INDEX file PATH)");
      const int index = parse_int(tok[1], ctx, "texture index");
      const size_t next = stream.textures.size();
      if (next >= size_t(fmt::TEX_DESCS))
        ctx.fail("too many textures: at most " + std::to_string(fmt::TEX_DESCS) + " (indices 0.." +
                 std::to_string(fmt::TEX_DESCS - 1) + ")");
      if (index < 0 || size_t(index) != next)
        ctx.fail("texture index " + std::to_string(index) + " out of order: expected " + std::to_string(next) +
                 " (textures are numbered 0, 1, 2, ... in order)");
      stream.textures.push_back(std::make_shared<const host::Texture>(parse_texture(tok, ctx, path)));
    } else {
      ctx.fail("unknown keyword " + in_quotes(key) + " (expected viewport, cull, draw, texture or tri)");
    }
  }
  if (!have_viewport) {
    throw InputError(path + ":" + std::to_string(std::max(line_no, 1)) + ": missing 'viewport W H' line");
  }
  return stream;
}

}  // namespace rs
