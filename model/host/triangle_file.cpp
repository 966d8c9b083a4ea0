#include "host/triangle_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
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

// The whole token must be a finite float. A leading '+' is accepted (and
// std::from_chars alone would not); everything else follows from_chars.
float parse_float(std::string_view tok, const LineContext& ctx, const std::string& what) {
  std::string_view digits = tok;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
  float value = 0.0f;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  // Built by appending: "'" + std::string(tok) trips a false -Wrestrict in GCC 12.
  std::string quoted(1, '\'');
  quoted.append(tok);
  quoted += '\'';
  if (ec == std::errc::result_out_of_range) ctx.fail(what + " " + quoted + " is out of float range");
  if (ec != std::errc() || ptr != digits.data() + digits.size()) ctx.fail(what + " " + quoted + " is not a number");
  if (std::isnan(value)) ctx.fail(what + " is NaN");
  if (std::isinf(value)) ctx.fail(what + " is infinite");
  return value;
}

int parse_int(std::string_view tok, const LineContext& ctx, const std::string& what) {
  int value = 0;
  const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  if (ec != std::errc() || ptr != tok.data() + tok.size()) {
    ctx.fail(what + " '" + std::string(tok) + "' is not an integer");
  }
  return value;
}

}  // namespace

void write_triangle_file(const std::string& path, const ClipStream& stream) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error("cannot create '" + tmp + "': " + std::strerror(errno));

  bool ok = std::fprintf(f, "# rastersim clip-space triangles: %zu\nviewport %d %d\ncull %s\n",
                         stream.tris.size(), stream.width, stream.height,
                         stream.cull_back ? "back" : "none") > 0;
  for (const ClipTriangle& tri : stream.tris) {
    if (!ok) break;
    ok = std::fputs("tri", f) >= 0;
    for (const ClipVertex& v : tri.v) {
      for (int c = 0; c < 4; ++c) ok = ok && std::fprintf(f, " %.9g", static_cast<double>(v.pos[c])) > 0;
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
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(ok ? errno : saved_errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(rename_errno));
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
    const std::vector<std::string_view> tok = split_blanks(line);
    if (tok.empty() || tok[0][0] == '#') continue;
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
        ctx.fail("unknown cull mode '" + std::string(tok[1]) + "' (expected back or none)");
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
          tri.v[v].pos[c] = parse_float(tok[1 + 4 * v + c], ctx, what);
        }
      }
      if (nargs == 24) {
        for (int v = 0; v < 3; ++v) {
          for (int c = 0; c < 4; ++c) {
            const std::string what = "vertex " + std::to_string(v) + " colour " + kColName[c];
            const std::string_view t = tok[13 + 4 * v + c];
            const float x = parse_float(t, ctx, what);
            if (x < 0.0f || x > 1.0f) ctx.fail(what + " = " + std::string(t) + " outside [0, 1]");
            tri.v[v].rgba[c] = x;
          }
        }
      }
      stream.tris.push_back(tri);
    } else {
      ctx.fail("unknown keyword '" + std::string(key) + "' (expected viewport, cull or tri)");
    }
  }
  if (in.bad()) throw InputError(path + ":" + std::to_string(line_no) + ": read error");
  if (!have_viewport) {
    throw InputError(path + ":" + std::to_string(std::max(line_no, 1)) + ": missing 'viewport W H' line");
  }
  return stream;
}

}  // namespace rs
