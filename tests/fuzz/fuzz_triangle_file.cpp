// Fuzz target: the triangle-file parser (read_triangle_file), then the writer
// on what it read: reading the written file back must give the same text
// (the writer's promise that every value reads back bit-exactly).
//
// Guards (fuzz_common.hpp): no '/' in the input, so that a texture line's
// PATH names a file of the private folder (t.ppm); a gray_scott texture
// within kGrayScottBudget (the parser takes up to 2^31 texel steps, seconds
// an input; to keep the run fast).
#include "fuzz_common.hpp"

#include "host/triangle_file.hpp"

#include <charconv>
#include <cstdio>
#include <vector>

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The blank-separated words of a line, as the parser splits them.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> w;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const size_t b = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > b) w.push_back(line.substr(b, i - b));
  }
  return w;
}

// Whether a gray_scott texture line asks for more than the budget (a number
// that does not parse is left to the parser to refuse).
bool too_much_work(std::string_view text) {
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    line = line.substr(0, line.find('#'));
    const std::vector<std::string_view> w = words(line);
    if (w.size() < 10 || w[0] != "texture" || w[2] != "gray_scott") continue;
    auto number = [](std::string_view s) {
      if (!s.empty() && s[0] == '+') s.remove_prefix(1);
      long long v = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      return r.ec == std::errc() ? v : 0;
    };
    const long long lg = number(w[3]), steps = number(w[9]);
    if (lg > 0 && lg < 32 && double(1ll << (2 * lg)) * double(steps) > rs::fuzz::kGrayScottBudget) return true;
  }
  return false;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (text.find('/') != std::string_view::npos || too_much_work(text)) return -1;
  rs::fuzz::put_named_files();
  const std::string in = rs::fuzz::write_file("in.tri", text);
  rs::ClipStream stream;
  try {
    stream = rs::read_triangle_file(in);
  } catch (const rs::InputError&) {
    return 0;  // refused with a message: what a malformed file should get
  }
  // What was read, written and read again, writes the same text.
  const std::string once = (rs::fuzz::work_dir() / "once.tri").string();
  const std::string twice = (rs::fuzz::work_dir() / "twice.tri").string();
  rs::write_triangle_file(once, stream);
  rs::write_triangle_file(twice, rs::read_triangle_file(once));
  if (file_text(once) != file_text(twice)) {
    std::fprintf(stderr, "fuzz_triangle_file: a written stream reads back differently\n");
    std::abort();
  }
  return 0;
}
