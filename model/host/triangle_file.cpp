#include "host/triangle_file.hpp"

#include <algorithm>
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

  bool ok = std::fprintf(f, "# rastersim clip-space triangles: %zu\nviewport %d %d\ncull %s\n",
                         stream.tris.size(), stream.width, stream.height,
                         stream.cull_back ? "back" : "none") > 0;
  for (const ClipTriangle& tri : stream.tris) {
    if (!ok) break;
    ok = std::fputs("tri", f) >= 0;
    for (const ClipVertex& v : tri.v) {
      for (int c = 0; c < 4; ++c) ok = ok && std::fprintf(f, " %.17g", v.pos[c]) > 0;
    }
    for (const ClipVertex& v : tri.v) {
      for (int c = 0; c < 4; ++c) ok = ok && std::fprintf(f, " %.9g", static_cast<double>(v.rgba[c])) > 0;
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

ClipStream read_triangle_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");

  ClipStream stream;
  bool have_viewport = false;
  int viewport_line = 0;
  bool have_cull = false;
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
      if (nargs != 1) ctx.fail("'cull' needs one word (back or none), got " + std::to_string(nargs));
      if (tok[1] == "back") {
        stream.cull_back = true;
      } else if (tok[1] == "none") {
        stream.cull_back = false;
      } else {
        ctx.fail("unknown cull mode " + quoted(tok[1]) + " (expected back or none)");
      }
      have_cull = true;
    } else if (key == "tri") {
      if (!have_viewport) ctx.fail("missing 'viewport W H' line before the first triangle");
      if (nargs < 12) ctx.fail("missing numbers: 'tri' needs 12 (or 24 with colours), got " + std::to_string(nargs));
      if (nargs > 12 && nargs < 24) {
        ctx.fail("missing colour numbers: 'tri' with colours needs 24 numbers, got " + std::to_string(nargs));
      }
      if (nargs > 24) ctx.fail("extra numbers: 'tri' takes 12 or 24, got " + std::to_string(nargs));
      ClipTriangle tri;
      static const char* kPosName[4] = {"x", "y", "z", "w"};
      static const char* kColName[4] = {"r", "g", "b", "a"};
      for (int v = 0; v < 3; ++v) {
        for (int c = 0; c < 4; ++c) {
          const std::string what = "vertex " + std::to_string(v) + " " + kPosName[c];
          tri.v[v].pos[c] = parse_number(tok[1 + 4 * v + c], ctx, what);
        }
      }
      if (nargs == 24) {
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
      for (ClipVertex& v : tri.v) derive_surface_values(v);  // the file has no columns for them (yet)
      stream.tris.push_back(tri);
    } else {
      ctx.fail("unknown keyword " + quoted(key) + " (expected viewport, cull or tri)");
    }
  }
  if (in.bad()) throw InputError(path + ":" + std::to_string(line_no) + ": read error");
  if (!have_viewport) {
    throw InputError(path + ":" + std::to_string(std::max(line_no, 1)) + ": missing 'viewport W H' line");
  }
  return stream;
}

}  // namespace rs
