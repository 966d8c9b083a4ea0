#include "host/triangle_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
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
std::string quoted(std::string_view tok) {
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
    ctx.fail(what + " " + quoted(tok) + " is too large for a double");
  }
  if (ec != std::errc() || ptr != digits.data() + digits.size()) ctx.fail(what + " " + quoted(tok) + " is not a number");
  if (std::isnan(value)) ctx.fail(what + " is NaN");
  if (std::isinf(value)) ctx.fail(what + " is infinite");
  return value;
}

int parse_int(std::string_view tok, const LineContext& ctx, const std::string& what) {
  const std::string_view digits = without_plus(tok);
  int value = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || ptr != digits.data() + digits.size()) {
    ctx.fail(what + " " + quoted(tok) + " is not an integer");
  }
  return value;
}

// The words of a draw line's values, in the order of their enums.
constexpr const char* kCullWords[] = {"none", "back", "front"};
constexpr const char* kDepthWords[] = {"never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"};
constexpr const char* kChannelLetters = "rgba";  // bit c of the colour write mask

std::string cull_word(fmt::cull_mode_e m) { return kCullWords[int(m)]; }

// draw [cull=none|back|front] [depth=off|FUNC] [zwrite=0|1] [cwrite=rgba|none|...] [attrs=all|NAME,...]
DrawState parse_draw(const std::vector<std::string_view>& tok, const LineContext& ctx) {
  DrawState st;
  std::vector<std::string> seen;
  for (size_t i = 1; i < tok.size(); ++i) {
    const std::string_view t = tok[i];
    const size_t eq = t.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == t.size())
      ctx.fail("draw setting " + quoted(t) + " is not KEY=VALUE (keys: cull, depth, zwrite, cwrite, attrs)");
    const std::string key(t.substr(0, eq));
    const std::string_view val = t.substr(eq + 1);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) ctx.fail("draw setting " + quoted(key) + " given twice");
    seen.push_back(key);
    if (key == "cull") {
      int m = -1;
      for (int k = 0; k < 3; ++k)
        if (val == kCullWords[k]) m = k;
      if (m < 0) ctx.fail("unknown cull mode " + quoted(val) + " (expected none, back or front)");
      st.cull = fmt::cull_mode_e(m);
    } else if (key == "depth") {
      if (val == "off") {
        st.depth_test = false;
      } else {
        int f = -1;
        for (int k = 0; k < 8; ++k)
          if (val == kDepthWords[k]) f = k;
        if (f < 0)
          ctx.fail("unknown depth function " + quoted(val) +
                   " (expected off, never, less, equal, lequal, greater, notequal, gequal or always)");
        st.depth_test = true;
        st.depth_func = fmt::depth_func_e(f);
      }
    } else if (key == "zwrite") {
      if (val != "0" && val != "1") ctx.fail("zwrite " + quoted(val) + " is not 0 or 1");
      st.depth_write = val == "1";
    } else if (key == "cwrite") {
      st.color_write = 0;
      if (val != "none") {
        for (const char c : val) {
          const char* p = std::strchr(kChannelLetters, c);
          if (c == '\0' || !p) ctx.fail("colour write mask " + quoted(val) + " is not none or letters of rgba");
          const unsigned bit = 1u << (p - kChannelLetters);
          if (st.color_write & bit) ctx.fail("colour write mask " + quoted(val) + " names a channel twice");
          st.color_write |= bit;
        }
      }
    } else if (key == "attrs") {
      if (val != "all") {
        size_t start = 0;
        for (;;) {
          const size_t comma = val.find(',', start);
          const std::string_view name = val.substr(start, comma == std::string_view::npos ? val.npos : comma - start);
          if (name.empty()) ctx.fail("attribute list " + quoted(val) + " has an empty name");
          for (const char c : name)
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
              ctx.fail("attribute name " + quoted(name) + " is not a word");
          st.attrs.emplace_back(name);
          if (comma == std::string_view::npos) break;
          start = comma + 1;
        }
      }
    } else {
      ctx.fail("unknown draw setting " + quoted(key) + " (expected cull, depth, zwrite, cwrite or attrs)");
    }
  }
  return st;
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
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot create '" + path + "': " + std::strerror(errno));

  bool ok = std::fprintf(f, "# rastersim clip-space triangles: %zu\nviewport %d %d\n", stream.tris.size(), stream.width,
                         stream.height) > 0;
  const std::vector<Draw> draws = stream.draw_list();
  size_t next_draw = 0;
  for (size_t t = 0; t <= stream.tris.size(); ++t) {
    // The draws that start here (an empty draw is a line of its own).
    while (ok && next_draw < draws.size() && draws[next_draw].first == t)
      ok = std::fprintf(f, "%s\n", draw_line(draws[next_draw++].state).c_str()) > 0;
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
bool is_group_word(std::string_view t) { return t == "uv" || t == "normal" || t == "generic"; }
}  // namespace

ClipStream read_triangle_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");

  ClipStream stream;
  bool have_viewport = false;
  int viewport_line = 0;
  bool have_cull = false;
  bool have_draw = false;
  int line_no = 0;
  std::string line;
  while (std::getline(in, line)) {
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
        ctx.fail("unknown cull mode " + quoted(tok[1]) + " (expected back or none)");
      }
      have_cull = true;
    } else if (key == "draw") {
      if (have_cull) ctx.fail("'draw' cannot follow a 'cull' line (put cull=... on the draw lines instead)");
      const DrawState st = parse_draw(tok, ctx);
      // Triangles before the first draw line form a draw of the default state.
      if (!have_draw && !stream.tris.empty()) stream.first_state();
      stream.begin_draw(st);
      have_draw = true;
    } else if (key == "tri") {
      if (!have_viewport) ctx.fail("missing 'viewport W H' line before the first triangle");
      // The numbers before the first attribute group (uv, normal, generic): 12 or 24.
      std::size_t nnum = 0;
      while (nnum < nargs && !is_group_word(tok[1 + nnum])) ++nnum;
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
      bool seen[3] = {false, false, false};
      for (std::size_t i = 1 + nnum; i < tok.size();) {
        const std::string_view word = tok[i];
        const int g = word == "uv" ? 0 : word == "normal" ? 1 : word == "generic" ? 2 : -1;
        if (g < 0) ctx.fail("unknown word " + quoted(word) + " after the numbers (expected uv, normal or generic)");
        if (seen[g]) ctx.fail("'" + std::string(word) + "' appears twice");
        seen[g] = true;
        const int per = g == 0 ? 2 : 3;  // components per vertex
        std::size_t n = 0;
        while (i + 1 + n < tok.size() && !is_group_word(tok[i + 1 + n])) ++n;
        if (n != std::size_t(3 * per)) {
          ctx.fail("'" + std::string(word) + "' needs " + std::to_string(3 * per) + " numbers (" + std::to_string(per) +
                   " per vertex), got " + std::to_string(n));
        }
        // Texture coordinates in [-16, 16) (the rows' range), normals in [-1, 1], generic values in [0, 1].
        const double lo = g == 0 ? -16.0 : g == 1 ? -1.0 : 0.0;
        const double hi = g == 0 ? 16.0 : 1.0;
        for (int v = 0; v < 3; ++v)
          for (int c = 0; c < per; ++c) {
            const std::string what = "vertex " + std::to_string(v) + " " + std::string(word) + " " + std::to_string(c);
            const std::string_view t = tok[i + 1 + std::size_t(per * v + c)];
            const double x = parse_number(t, ctx, what);
            if (x < lo || (g == 0 ? x >= hi : x > hi)) {
              ctx.fail(what + " = " + printable(t) + (g == 0 ? " outside [-16, 16)" : g == 1 ? " outside [-1, 1]" : " outside [0, 1]"));
            }
            if (g == 0) tri.v[v].uv[c] = float(x);
            if (g == 1) tri.v[v].normal[c] = float(x);
            if (g == 2) tri.v[v].generic[c] = float(x);
          }
        i += 1 + n;
      }
      stream.tris.push_back(tri);
    } else {
      ctx.fail("unknown keyword " + quoted(key) + " (expected viewport, cull, draw or tri)");
    }
  }
  if (in.bad()) throw InputError(path + ":" + std::to_string(line_no) + ": read error");
  if (!have_viewport) {
    throw InputError(path + ":" + std::to_string(std::max(line_no, 1)) + ": missing 'viewport W H' line");
  }
  return stream;
}

}  // namespace rs
