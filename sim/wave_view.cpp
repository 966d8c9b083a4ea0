#include "wave_view.hpp"

#include <gtkwave/fstapi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "rs_formats.hpp"

namespace rs {

namespace {

struct FstReader {
  void* ctx;
  explicit FstReader(const std::string& path) : ctx(fstReaderOpen(path.c_str())) {
    if (!ctx) throw std::runtime_error("cannot read the waveform " + path);
  }
  ~FstReader() { fstReaderClose(ctx); }
  FstReader(const FstReader&) = delete;
  FstReader& operator=(const FstReader&) = delete;
};

// GTKWave's trace flags (its analyzer.h): a save file line "@HEX" applies them
// to the traces that follow.
constexpr uint64_t kHex = 1u << 1, kDec = 1u << 2, kBin = 1u << 3, kRjustify = 1u << 5, kBlank = 1u << 9,
                   kSigned = 1u << 10, kFpDecShift = uint64_t(1) << 30;

}  // namespace

std::vector<std::string> fst_signal_names(const std::string& fst_path) {
  FstReader r(fst_path);
  std::vector<std::string> out, scope;
  while (fstHier* h = fstReaderIterateHier(r.ctx)) {
    if (h->htyp == FST_HT_SCOPE) {
      scope.emplace_back(h->u.scope.name);
    } else if (h->htyp == FST_HT_UPSCOPE) {
      if (!scope.empty()) scope.pop_back();
    } else if (h->htyp == FST_HT_VAR) {
      std::string name;
      for (const std::string& s : scope) name += s + ".";
      // Verilator names a vector "x [7:0]"; GTKWave's traces are "x[7:0]".
      for (const char* c = h->u.var.name; *c; ++c)
        if (*c != ' ') name += *c;
      out.push_back(name);
    }
  }
  return out;
}

std::pair<uint64_t, uint64_t> fst_time_range(const std::string& fst_path) {
  FstReader r(fst_path);
  return {fstReaderGetStartTime(r.ctx), fstReaderGetEndTime(r.ctx)};
}

std::string span_save_file(const std::vector<std::string>& signals, const WaveView& view) {
  const std::set<std::string> have(signals.begin(), signals.end());
  const std::string core = "rs_core.rs_core.", interp = core + "u_interp.";
  // A signal's name without its bit range, for matching.
  auto base = [](const std::string& s) {
    const size_t b = s.rfind('[');
    return b != std::string::npos && s.back() == ']' && s.find(':', b) != std::string::npos ? s.substr(0, b) : s;
  };
  auto find = [&](const std::string& name) -> std::string {
    for (const std::string& s : signals)
      if (base(s) == name) return s;
    return "";
  };
  // Attribute k's name from the table, for an element "...name[k]".
  auto attr_alias = [&](const std::string& s, const std::string& stem, const std::string& prefix) -> std::string {
    const std::string b = base(s);
    if (b.size() <= stem.size() + 2 || b.compare(0, stem.size() + 1, stem + "[") != 0 || b.back() != ']') return "";
    const std::string idx = b.substr(stem.size() + 1, b.size() - stem.size() - 2);
    if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos) return "";
    const size_t k = std::stoul(idx);
    if (k >= size_t(fmt::NUM_ATTRS)) return "";
    return prefix + fmt::ATTR_NAME[k];
  };

  std::ostringstream o;
  uint64_t flags = ~uint64_t(0);
  auto set_flags = [&](uint64_t f) {
    if (f != flags) o << "@" << std::hex << f << std::dec << "\n";
    flags = f;
  };
  auto comment = [&](const std::string& text) {
    set_flags(kBlank);
    o << "-" << text << "\n";
  };
  auto trace = [&](const std::string& sig, uint64_t f, const std::string& alias = "") {
    if (sig.empty() || !have.count(sig)) return;
    set_flags(f);
    if (!alias.empty()) o << "+{" << alias << "} ";
    o << sig << "\n";
  };
  const uint64_t bit = kBin | kRjustify, hex = kHex | kRjustify, dec = kDec | kRjustify;
  const uint64_t plane = kSigned | kDec | kRjustify | kFpDecShift;  // signed, ATTR_FRAC_BITS fraction bits

  // View: GTKWave shows 2^-zoom time units per 200 pixels; the wave pane of
  // a 1600-pixel window beside the hierarchy and the names is about 780 pixels
  // wide. It shows the span from its first fragment to its last with an eighth
  // of its length either side (the trace begins earlier: the span waits in the
  // FIFO behind the spans before it), or the whole trace without markers.
  uint64_t lo = view.t_start, hi = view.t_end;
  if (view.first_fragment && view.last_fragment && *view.first_fragment <= *view.last_fragment) {
    const uint64_t margin = (*view.last_fragment - *view.first_fragment) / 8 + 20;
    lo = std::max(view.t_start, *view.first_fragment >= margin ? *view.first_fragment - margin : 0);
    hi = std::min(view.t_end, *view.last_fragment + margin);
  }
  const double span = double(std::max<uint64_t>(hi > lo ? hi - lo : 0, 10));
  const double zoom = -std::log2(span / 3.9);
  const uint64_t t0 = lo;

  o << "[*]\n[*] rastersim: the span interpolator (rs_interp), the lecture's Z-interpolation hardware.\n"
    << "[*] Generated with the trace from the attribute table: one row per attribute by name; plane values\n"
    << "[*] in output LSBs with " << fmt::ATTR_FRAC_BITS << " fraction bits. Marker A: the span's first fragment, "
    << "B: its last.\n[*]\n";
  o << "[dumpfile] \"" << view.dump_file << "\"\n";
  o << "[timestart] " << t0 << "\n[size] 1600 900\n[pos] -1 -1\n";
  char zbuf[32];
  std::snprintf(zbuf, sizeof zbuf, "%f", zoom);
  o << "*" << zbuf << " " << (view.first_fragment ? int64_t(*view.first_fragment) : int64_t(-1));
  for (int m = 0; m < 26; ++m) {
    const std::optional<uint64_t>& t = m == 0 ? view.first_fragment : m == 1 ? view.last_fragment : std::nullopt;
    o << " " << (t ? int64_t(*t) : int64_t(-1));
  }
  o << "\n";
  if (view.first_fragment) o << "[markername] Afirst fragment\n";
  if (view.last_fragment) o << "[markername] Blast fragment\n";
  o << "[treeopen] rs_core.\n[treeopen] rs_core.rs_core.\n[treeopen] " << interp << "\n";
  o << "[sst_width] 260\n[signals_width] 320\n[sst_expanded] 1\n[sst_vpaned_height] 260\n";
  o << "[fpshift_count] " << fmt::ATTR_FRAC_BITS << "\n";

  trace(find(core + "clk_i"), bit);
  comment("span in (from the span FIFO)");
  trace(find(interp + "valid_i"), bit);
  trace(find(interp + "ready_o"), bit);
  for (const std::string& s : signals) {
    if (s.compare(0, interp.size() + 7, interp + "span_i.") != 0) continue;
    const std::string start = attr_alias(s, interp + "span_i.start", "start "),
                      grad = attr_alias(s, interp + "span_i.grad", "grad ");
    if (!start.empty()) trace(s, plane, start);
    else if (!grad.empty()) trace(s, plane, grad);
    else trace(s, base(s).ends_with("tri_id") ? hex : dec);
  }
  comment("X counter");
  for (const char* r : {"y_q", "x_q", "x_end_q"}) trace(find(interp + r), dec);
  trace(find(interp + "last"), bit);
  comment("attribute registers, by name");
  for (int k = 0; k < int(fmt::NUM_ATTRS); ++k)
    trace(find(interp + "val_q[" + std::to_string(k) + "]"), plane, fmt::ATTR_NAME[size_t(k)]);
  comment("gradients, added each clock a fragment leaves");
  for (int k = 0; k < int(fmt::NUM_ATTRS); ++k)
    trace(find(interp + "grad_q[" + std::to_string(k) + "]"), plane, std::string("d") + fmt::ATTR_NAME[size_t(k)] + "/dx");
  comment("fragment out (to rs_texture, then the depth test), UNORM values");
  trace(find(interp + "valid_o"), bit);
  trace(find(interp + "ready_i"), bit);
  for (const std::string& s : signals) {
    if (s.compare(0, interp.size() + 5, interp + "frag.") != 0) continue;
    const std::string a = attr_alias(s, interp + "frag.attr", "");
    trace(s, base(s).ends_with("tri_id") ? hex : dec, a);
  }
  comment("texture planes out (to rs_texture; 0 unless the draw textures)");
  for (const char* f : {"u", "v", "q"}) trace(find(interp + "tex." + f), dec);
  comment("depth test");
  for (const char* r : {"pass_o", "fail_o"}) trace(find(core + "u_depth." + r), bit);
  o << "[pattern_trace] 1\n[pattern_trace] 0\n";
  return o.str();
}

}  // namespace rs
