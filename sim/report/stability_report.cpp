// rastersim report stability: the stiff and extreme cases of
// report/stability.hpp, each through the RTL and the model, each judged
// against its stated bounds. Writes report.md, cases.csv, zfight.csv,
// report.json and zfight.png into --out (all or nothing); exits 0 when
// every case passes, 6 when one fails its bound, 3 when RTL and model
// differ (the report is written either way: it is the evidence).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <tuple>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "core_sim.hpp"
#include "host/to_hardware.hpp"
#include "interrupt.hpp"
#include "output/output_dir.hpp"
#include "output/progress.hpp"
#include "output/stats.hpp"
#include "reference/exact_raster.hpp"
#include "reference/shade_ideal.hpp"
#include "report/common.hpp"
#include "report/plot.hpp"
#include "report/report.hpp"
#include "report/stability.hpp"
#include "stage_checker.hpp"

namespace rs::report {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

const std::set<std::string> kFiles = {"report.md", "report.json", "cases.csv", "zfight.csv", "zfight.png"};
constexpr int kExitBound = 6;  // a case failed its bound

const char* const kGroupNames[] = {"depth", "1/w", "colour", "texcoord", "normal", "generic", "light", "view"};
constexpr size_t kGroups = sizeof kGroupNames / sizeof kGroupNames[0];
static_assert(kGroups == size_t(fmt::attr_group_e::AttrView) + 1, "a name for every attr_group_e");


// Every beat of every stream to the checker, and the ones the measures need kept.
struct Recorder : StageSink {
  StageChecker* checker = nullptr;
  std::vector<fmt::cull_tri_t> culls;
  std::vector<fmt::interp_frag_t> frags;  // out of rs_interp: the planes' values, before rs_texture
  std::vector<fmt::frag_t> shade_in, shade_out;  // into and out of rs_shading, in a draw that shades per pixel
  fmt::draw_state_t state = draw_state_reset();  // the last token's (the cases are single draws)
  uint64_t saturated = 0, longest_span = 0;
#define RS_FORWARD_TAP(name, type, from, to) \
  void name(const fmt::type& v) override {   \
    checker->name(v);                        \
    keep(v, fmt::Tap::name);                 \
  }
  RS_TAPS(RS_FORWARD_TAP)
#undef RS_FORWARD_TAP

  template <typename B>
  void keep(const B& b, fmt::Tap t) {
    if constexpr (std::is_same_v<B, fmt::interp_beat_t>) {
      if (b.kind == fmt::beat_kind_e::BeatState) state = b.state;
    }
    if (b.kind != fmt::beat_kind_e::BeatPrim) return;
    if constexpr (std::is_same_v<B, fmt::frag_beat_t>) {
      if (shades_per_pixel(state) && t == fmt::Tap::tex) shade_in.push_back(b.prim);
      if (shades_per_pixel(state) && t == fmt::Tap::frag) shade_out.push_back(b.prim);
    }
    if constexpr (std::is_same_v<B, fmt::cull_beat_t>) {
      culls.push_back(b.prim);
    } else if constexpr (std::is_same_v<B, fmt::interp_beat_t>) {
      frags.push_back(b.prim);
    } else if constexpr (std::is_same_v<B, fmt::span_beat_t>) {
      if (t != fmt::Tap::span) return;
      const fmt::span_t& v = b.prim;
      longest_span = std::max<uint64_t>(longest_span, v.x1 - v.x0 + 1);
      // The interpolator's registers along the span, as rs_interp steps them.
      std::array<int64_t, fmt::NUM_ATTRS> val = v.start;
      for (uint64_t x = v.x0;; ++x) {
        for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
          saturated += rs_interp_saturates(val[k], int(fmt::ATTR_OUT_BITS[k]));
        if (x == v.x1) break;
        for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k)
          val[k] = fmt::sign_extend(uint64_t(val[k]) + uint64_t(v.grad[k]), fmt::ATTR_BITS);
      }
    }
  }
};

// Coverage and values of the fragments against the exact reference of the triangles rs_cull passed.
void measure(const Recorder& rec, int W, int H, CaseRun& r) {
  struct Key {
    uint64_t tri, y, x;
    size_t idx;  // the cull beat (expected) or the fragment (actual)
    bool operator<(const Key& o) const { return std::tie(tri, y, x) < std::tie(o.tri, o.y, o.x); }
  };
  std::vector<Key> want, got;
  for (size_t i = 0; i < rec.culls.size(); ++i)
    for (const exact::Pixel& p : exact::coverage(W, H, rec.culls[i]))
      want.push_back({rec.culls[i].tri_id, uint64_t(p.y), uint64_t(p.x), i});
  for (size_t i = 0; i < rec.frags.size(); ++i) {
    const fmt::frag_t& f = rec.frags[i].frag;
    got.push_back({f.tri_id, f.y, f.x, i});
  }
  const bool tex = rec.state.tex_combine != fmt::tex_combine_e::TexOff;
  std::stable_sort(want.begin(), want.end());
  std::stable_sort(got.begin(), got.end());
  r.max_error.assign(kGroups, -1.0);
  size_t a = 0, b = 0;
  while (a < want.size() || b < got.size()) {
    if (b == got.size() || (a < want.size() && want[a] < got[b])) {
      ++r.coverage_missing;
      ++a;
    } else if (a == want.size() || got[b] < want[a]) {
      ++r.coverage_extra;
      ++b;
    } else {
      const fmt::cull_tri_t& t = rec.culls[want[a].idx];
      const fmt::frag_t& f = rec.frags[got[b].idx].frag;
      if (tex && rec.state.tex.proj == fmt::tex_proj_e::TexPersp) {
        // u + 16 = 2^23 U / Q of the exact planes, against rs_tex_coord's (s5.19 LSBs).
        const fmt::tex_coord_t tc = rs_tex_coord(rec.state.tex, rec.frags[got[b].idx].tex);
        const exact::Rational pq = exact::plane_value(t, size_t(fmt::TEX_ROW_Q), int64_t(f.x), int64_t(f.y));
        // (plane values come with ATTR_FRAC_BITS fraction bits below the output LSB)
        const long double q = (long double)pq.num / (long double)pq.den / (long double)(int64_t(1) << fmt::ATTR_FRAC_BITS);
        const long double bias = (long double)(int64_t(1) << (fmt::TEX_COORD_INT_BITS - 1 + fmt::TEX_COORD_FRAC_BITS));
        const long double ratio = (long double)(int64_t(1) << fmt::RHW_FRAC_BITS) / q;
        const long double bound = ratio * 2.2L + 0.6L;
        for (int a = 0; a < 2; ++a) {
          const exact::Rational pu =
              exact::plane_value(t, size_t(a ? fmt::TEX_ROW_V : fmt::TEX_ROW_U), int64_t(f.x), int64_t(f.y));
          const long double ub =
              (long double)pu.num / (long double)pu.den / (long double)(int64_t(1) << fmt::ATTR_FRAC_BITS) * ratio;
          const long double e = std::fabs((long double)(a ? tc.v : tc.u) + bias - ub);
          r.tex_coord_error = std::max(r.tex_coord_error, double(e));
          r.tex_coord_rel = std::max(r.tex_coord_rel, double(e / bound));
          ++r.tex_values;
        }
      }
      for (size_t k = 0; k < size_t(fmt::NUM_ATTRS); ++k) {
        const long double e = exact::error_lsb(f.attr[k], exact::plane_value(t, k, int64_t(f.x), int64_t(f.y)));
        double& m = r.max_error[size_t(fmt::ATTR_GROUP[k])];
        m = std::max(m, double(e));
        // A value off by half its range or more has wrapped around somewhere.
        if (e >= (long double)(uint64_t(1) << (fmt::ATTR_OUT_BITS[k] - 1))) ++r.overflowed;
        ++r.values;
      }
      ++a;
      ++b;
    }
  }
  // Every shaded fragment against the formula in double precision on its own inputs.
  for (size_t i = 0; i < rec.shade_in.size() && i < rec.shade_out.size(); ++i) {
    using namespace fmt;
    const frag_t& f = rec.shade_in[i];
    const ShadeVectors d = shade_vectors(f);
    const shade_ref::Ref ref = shade_ref::ref_shade(rec.state.shade, d.n, d.l, d.v, pack_rgba8(f));
    if (!shade_ref::judged(ref, rec.state.shade.mode)) continue;  // outside the stated bound's reach
    const uint32_t out = pack_rgba8(rec.shade_out[i]);
    for (int c = 0; c < 3; ++c) {
      const double e = std::fabs(double(shade_ref::chan(out, c)) - ref.c[size_t(c)]);
      r.shade_error = std::max(r.shade_error, e);
      r.shade_over1 += e > 1.0;
      ++r.shade_values;
    }
  }
  r.saturated = rec.saturated;
  r.longest_span = rec.longest_span;
  r.overflowed += r.counts.dropped_range;
  for (uint32_t n : r.frame.overdraw) r.double_hits += n > 1;
}

CaseRun run_stream(const StabilityCase& c, const StallPlan& plan) {
  const ClipStream s = c.build(c.width, c.height);
  const fmt::cfg_t cfg = make_cfg(s);
  const auto tris = to_hardware(s, cfg);
  const host::TexPacking tex = texture_packing(s);
  CaseRun r;
  CoreSim sim(cfg);
  if (!tex.writes.empty()) sim.load_textures(tex);
  sim.clear();
  StageChecker checker(cfg, [&sim] { return sim.cycle(); }, StageChecker::OnMismatch::KeepGoing);
  if (!tex.writes.empty()) checker.load_textures(tex);
  Recorder rec;
  rec.checker = &checker;
  r.cycles = sim.draw(tris, &rec, plan);
  checker.finish();
  r.frame = sim.frame();
  const Frame mf = checker.model().frame();
  r.counts = checker.model().counts();
  if (const auto& m = checker.first_mismatch()) r.mismatch = m->what();
  r.bit_exact = r.mismatch.empty() && r.frame.color == mf.color && r.frame.depth == mf.depth &&
                r.frame.ids == mf.ids && sim.counts() == r.counts;
  if (r.mismatch.empty() && !r.bit_exact) r.mismatch = "the frames or the counts differ";
  measure(rec, c.width, c.height, r);
  return r;
}

}  // namespace

// The checks every stream case has.
std::vector<Check> common_checks() {
  std::vector<Check> c;
  c.push_back({"coverage = the exact top-left coverage of the snapped triangles", [](const CaseRun& r) {
                 return Verdict{std::to_string(r.coverage_missing + r.coverage_extra) + " pixels wrong",
                                r.coverage_missing + r.coverage_extra == 0};
               }});
  c.push_back({"every value within 1 LSB of the exact plane through the snapped vertices", [](const CaseRun& r) {
                 std::string m;
                 bool ok = true;
                 for (size_t g = 0; g < kGroups; ++g) {
                   if (r.max_error[g] < 0.0) continue;
                   m += (m.empty() ? "" : ", ") + std::string(kGroupNames[g]) + " " + fmt_num(r.max_error[g], 3);
                   ok = ok && r.max_error[g] <= 1.0;
                 }
                 return Verdict{m.empty() ? "no fragment" : "max " + m + " LSB", ok};
               }});
  return c;
}

namespace {

struct CaseResult {
  std::string name, group, what;
  std::vector<std::string> bounds, measured;
  bool bit_exact = false, pass = false;
  std::string mismatch;
  uint64_t triangles = 0, fragments = 0, cycles = 0, saturated = 0, overflowed = 0, values = 0;
  double seconds = 0.0;
};

// ---- z-fighting
struct ZPoint {
  double s = 0, delta = 0, step = 0, resolved = 0, resolved_min = 0;
  bool pass = false;
};
struct ZResult {
  ZfightCase zc;
  double fp = 0;
  std::vector<ZPoint> points;
  uint64_t probes = 0, cycles = 0;
  bool bit_exact = true, pass = true;
  std::string mismatch;
  double seconds = 0;
};

// Two face-on quads filling an 8 x 8 viewport: red at distance s_far, then
// blue at s_near; true when blue wins at every pixel (LESS).
class ZProbe {
 public:
  static constexpr int kSize = 8;
  ZProbe(double fp, double bp) : fp_(fp), bp_(bp) {
    ClipStream s;
    s.width = s.height = kSize;
    cfg_ = make_cfg(s);
    sim_.emplace(cfg_);
  }
  bool near_wins(double s_far, double s_near, ZResult& z) {
    ClipStream s;
    s.width = s.height = kSize;
    add_quad(s, s_far, {1.0f, 0.0f, 0.0f, 1.0f});
    add_quad(s, s_near, {0.0f, 0.0f, 1.0f, 1.0f});
    const auto tris = to_hardware(s, cfg_);
    sim_->clear();
    StageChecker checker(cfg_, [this] { return sim_->cycle(); }, StageChecker::OnMismatch::KeepGoing);
    z.cycles += sim_->draw(tris, &checker);
    checker.finish();
    ++z.probes;
    const Frame f = sim_->frame();
    const Frame mf = checker.model().frame();
    if (const auto& m = checker.first_mismatch(); m || f.color != mf.color || f.depth != mf.depth) {
      z.bit_exact = false;
      if (z.mismatch.empty()) z.mismatch = m ? m->what() : "the frames differ";
    }
    bool blue = true;
    for (uint32_t c : f.color) blue = blue && (c & 0xFFFFFFu) == 0xFF0000u;
    return blue;
  }

 private:
  // The camera-space square (+-1.5 s, +-1.5 s, -s) through the lecture's
  // perspective (SEED section 3): clip z = (s (bp + fp) - 2 fp bp) / (bp - fp), w = s.
  void add_quad(ClipStream& s, double dist, glm::vec4 rgba) const {
    const double z = (dist * (bp_ + fp_) - 2.0 * fp_ * bp_) / (bp_ - fp_), e = 1.5 * dist;
    ClipVertex v[4];
    const double xy[4][2] = {{-e, -e}, {e, -e}, {e, e}, {-e, e}};
    for (int i = 0; i < 4; ++i) {
      v[i].pos = glm::dvec4(xy[i][0], xy[i][1], z, dist);
      v[i].rgba = rgba;
      derive_surface_values(v[i]);
    }
    s.tris.push_back({{v[0], v[1], v[2]}});
    s.tris.push_back({{v[0], v[2], v[3]}});
  }
  double fp_, bp_;
  fmt::cfg_t cfg_;
  std::optional<CoreSim> sim_;
};

ZResult run_zfight(const ZfightCase& zc, int distances, int phases, const std::function<void()>& tick) {
  ZResult z;
  z.zc = zc;
  z.fp = zc.ratio * zc.bp;
  const double fp = z.fp, bp = zc.bp;
  ZProbe probe(fp, bp);
  const double s_lo = 1.5 * fp, s_hi = 0.9 * bp;
  for (int i = 0; i < distances; ++i) {
    throw_if_interrupted();
    ZPoint p;
    p.s = s_lo * std::pow(s_hi / s_lo, distances == 1 ? 0.0 : double(i) / double(distances - 1));
    p.delta = zfight_formula(p.s, fp, bp);
    p.step = zfight_input_step(p.s, fp, bp);
    const double unit = p.delta + p.step;
    p.resolved_min = INFINITY;
    for (int j = 0; j < phases; ++j) {
      // Phases one depth step apart in all: the far plane anywhere within a step.
      const double s = p.s + unit * double(j) / double(phases);
      // The near plane stays beyond the front plane.
      double lo = unit / 64.0, hi = std::min(unit * 64.0, s - 1.001 * fp);
      if (!probe.near_wins(s, s - hi, z)) {
        p.resolved = INFINITY;
        break;
      }
      if (probe.near_wins(s, s - lo, z)) {
        hi = lo;
      } else {
        for (int it = 0; it < 14; ++it) {  // on a log scale: 12 bits over 2^12, hi/lo below 1.001
          const double mid = std::sqrt(lo * hi);
          (probe.near_wins(s, s - mid, z) ? hi : lo) = mid;
        }
      }
      p.resolved = std::max(p.resolved, hi);
      p.resolved_min = std::min(p.resolved_min, hi);
    }
    // Bound: two depth steps plus two input steps (each rounds once).
    p.pass = p.resolved <= 2.0 * unit;
    z.pass = z.pass && p.pass;
    z.points.push_back(p);
    tick();
  }
  z.pass = z.pass && z.bit_exact;
  return z;
}

}  // namespace

int stability(int argc, char** argv) {
  CLI::App app{"rastersim report stability: stiff and extreme cases through RTL and model, each against its bound"};
  std::string out_dir;
  std::vector<std::string> only;
  bool list = false, overwrite = false;
  int distances = 8, phases = 6;
  app.add_option("--out", out_dir, "output folder, replaced as a whole when the report is done");
  app.add_option("--cases", only, "run only these cases or groups (comma-separated; 'zfight' for the z-fighting ones)")
      ->delimiter(',');
  app.add_flag("--list", list, "list the cases and exit");
  app.add_option("--zfight-distances", distances, "z-fighting: distances between 1.5 fp and 0.9 bp")
      ->check(CLI::Range(1, 64));
  app.add_option("--zfight-phases", phases, "z-fighting: positions of the far plane within a depth step")
      ->check(CLI::Range(1, 64));
  app.add_flag("--overwrite", overwrite, "replace --out even if it holds files rastersim did not write");
  // For the tests of the report itself: a one-flop upset in the RTL of one
  // case (the first fragment of triangle TRI on row Y that has another after
  // it), so that RTL and model differ there.
  std::string upset;
  app.add_option("--upset", upset, "CASE:TRI:Y: upset the RTL in one case (for testing the report)")
      ->group("Testing");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  const std::vector<StabilityCase> all = stability_cases();
  const std::vector<ZfightCase> zall = zfight_cases();
  if (list) {
    for (const StabilityCase& c : all) std::cout << c.name << "  [" << c.group << "]  " << c.what << "\n";
    for (const ZfightCase& z : zall) std::cout << z.name << "  [zfight]  fp/bp = " << fmt_num(z.ratio) << "\n";
    return 0;
  }
  if (out_dir.empty()) {
    std::cerr << "rastersim: error: --out is required\n";
    return 2;
  }
  // The selection: every name given must be a case or a group.
  std::set<std::string> names;
  for (const auto& c : all) names.insert(c.name), names.insert(c.group);
  for (const auto& z : zall) names.insert(z.name);
  names.insert("zfight");
  for (const std::string& n : only)
    if (!names.count(n)) {
      std::cerr << "rastersim: error: --cases: no case or group '" << n << "' (see --list)\n";
      return 2;
    }
  std::string upset_case;
  StallPlan upset_plan;
  if (!upset.empty()) {
    const size_t a = upset.find(':'), b = upset.rfind(':');
    // Digits only: stoull would take "-1" as the largest value, and "2x" as 2.
    auto whole = [](const std::string& t, uint64_t& v) {
      const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      return !t.empty() && ec == std::errc() && ptr == t.data() + t.size();
    };
    uint64_t tri = 0;
    if (a == std::string::npos || a == b || !whole(upset.substr(a + 1, b - a - 1), tri) ||
        !whole(upset.substr(b + 1), upset_plan.fault_y)) {
      std::cerr << "rastersim: error: --upset " << upset << ": want CASE:TRI:Y (TRI and Y unsigned integers)\n";
      return 2;
    }
    upset_case = upset.substr(0, a);
    upset_plan.fault_tri = tri;
  }
  auto chosen = [&](const std::string& name, const std::string& group) {
    return only.empty() || std::count(only.begin(), only.end(), name) || std::count(only.begin(), only.end(), group);
  };
  std::vector<const StabilityCase*> cases;
  for (const auto& c : all)
    if (chosen(c.name, c.group)) cases.push_back(&c);
  std::vector<const ZfightCase*> zcases;
  for (const auto& z : zall)
    if (chosen(z.name, "zfight")) zcases.push_back(&z);

  std::optional<OutputDir> out;
  if (!open_report_dir(out, out_dir, kFiles, overwrite)) return 1;

  try {
    const uint64_t steps = cases.size() + zcases.size() * uint64_t(distances);
    Progress progress("stability", steps, "steps");
    uint64_t done = 0;
    std::vector<CaseResult> results;
    for (const StabilityCase* c : cases) {
      throw_if_interrupted();
      progress.set_label("stability " + c->name);
      progress.update(done);
      const auto t0 = Clock::now();
      const CaseRun r = run_stream(*c, c->name == upset_case ? upset_plan : StallPlan{});
      CaseResult cr;
      cr.name = c->name;
      cr.group = c->group;
      cr.what = c->what;
      cr.seconds = since(t0);
      cr.bit_exact = r.bit_exact;
      cr.mismatch = r.mismatch;
      cr.triangles = r.counts.triangles_in;
      cr.fragments = r.counts.fragments;
      cr.cycles = r.cycles;
      cr.saturated = r.saturated;
      cr.overflowed = r.overflowed;
      cr.values = r.values;
      cr.pass = r.bit_exact;
      cr.bounds.push_back("RTL = model at every stream boundary");
      cr.measured.push_back(r.bit_exact ? "identical" : "DIFFER");
      std::vector<Check> checks = common_checks();
      checks.insert(checks.end(), c->checks.begin(), c->checks.end());
      for (const Check& k : checks) {
        const Verdict v = k.judge(r);
        cr.bounds.push_back(k.bound);
        cr.measured.push_back(v.measured + (v.pass ? "" : " (FAIL)"));
        cr.pass = cr.pass && v.pass;
      }
      results.push_back(cr);
      progress.update(++done);
      if (!cr.pass) progress.note("rastersim report: " + c->name + " FAILED" + (r.bit_exact ? "" : ": " + r.mismatch));
    }
    std::vector<ZResult> zres;
    for (const ZfightCase* zc : zcases) {
      progress.set_label("stability " + zc->name);
      const auto t0 = Clock::now();
      ZResult z = run_zfight(*zc, distances, phases, [&] { progress.update(++done); });
      z.seconds = since(t0);
      zres.push_back(std::move(z));
    }
    progress.finish();

    // ---- Tables
    bool all_pass = true, all_exact = true;
    for (const CaseResult& r : results) all_pass = all_pass && r.pass, all_exact = all_exact && r.bit_exact;
    for (const ZResult& z : zres) all_pass = all_pass && z.pass, all_exact = all_exact && z.bit_exact;

    auto join = [](const std::vector<std::string>& v, const char* sep) {
      std::string s;
      for (const auto& e : v) s += (s.empty() ? "" : sep) + e;
      return s;
    };
    std::ofstream csv(out->path("cases.csv"));
    csv << "case,group,triangles,fragments,cycles,bit_exact,values,saturated,overflowed,pass,seconds\n";
    for (const CaseResult& r : results)
      csv << r.name << "," << r.group << "," << r.triangles << "," << r.fragments << "," << r.cycles << ","
          << (r.bit_exact ? 1 : 0) << "," << r.values << "," << r.saturated << "," << r.overflowed << ","
          << (r.pass ? 1 : 0) << "," << r.seconds << "\n";
    csv.close();
    std::ofstream zcsv(out->path("zfight.csv"));
    zcsv << "case,fp_over_bp,fp,bp,distance,formula_delta,input_step,resolved,resolved_min,ratio_to_formula,pass\n";
    for (const ZResult& z : zres)
      for (const ZPoint& p : z.points)
        zcsv << z.zc.name << "," << z.zc.ratio << "," << z.fp << "," << z.zc.bp << "," << p.s << "," << p.delta << ","
             << p.step << "," << p.resolved << "," << p.resolved_min << "," << p.resolved / p.delta << ","
             << (p.pass ? 1 : 0) << "\n";
    zcsv.close();
    if (!csv || !zcsv) throw std::runtime_error("cannot write the CSV files in " + out_dir);

    // ---- The z-fighting plot: measured against the lecture's formula
    {
      Plot pl;
      pl.title = "Resolvable depth difference against distance";
      pl.xlabel = "distance s along the view axis";
      pl.ylabel = "smallest separation the depth test resolves";
      int colour = 2;
      for (const ZResult& z : zres) {
        Series m{"measured, fp/bp = " + fmt_num(z.zc.ratio, 2), {}, {}, colour};
        Series f{"formula s^2 (bp - fp) / (fp bp (2^24 - 1))", {}, {}, colour, true, false, true};
        for (const ZPoint& p : z.points) {
          if (std::isfinite(p.resolved)) m.x.push_back(p.s), m.y.push_back(p.resolved);
          f.x.push_back(p.s), f.y.push_back(p.delta);
        }
        if (&z != &zres.front()) f.label.clear();
        pl.series.push_back(m);
        pl.series.push_back(f);
        colour = colour == 7 ? 2 : colour + 1;  // the palette's six colours
      }
      pl.notes = {"dashed: the lecture's formula; points: RTL = model",
                  "bound: at most 2 (delta + input step)"};
      if (!zres.empty()) write_loglog_png(out->path("zfight.png"), pl);
    }

    // ---- report.md
    std::ofstream md(out->path("report.md"));
    uint64_t npass = 0;
    for (const CaseResult& r : results) npass += r.pass;
    for (const ZResult& z : zres) npass += z.pass;
    md << "# Numerical stability: stiff and extreme cases\n\n";
    md << "Each case runs through the RTL and the model, compared beat for beat at every stream boundary. Every "
          "case is held to three bounds: RTL = model; coverage exactly the Direct3D 11 top-left coverage of the "
          "snapped triangles (an exact integer reference, `model/reference/exact_raster.hpp`); every interpolated "
          "value within 1 LSB of the exact rational plane through the snapped vertices. Cases add their own. "
          "*Saturated*: values rs_interp clamped to the UNORM range; *overflowed*: triangles the viewport refused "
          "as out of range and values off by half their range (a wrap-around).\n\n";
    md << "**" << npass << " of " << results.size() + zres.size() << " cases pass**"
       << (all_exact ? "; RTL = model in every case" : "; RTL and model DIFFER in some case") << ".\n\n";
    md << "| case | what | bound | measured | RTL = model | saturated | overflowed | result |\n";
    md << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const CaseResult& r : results)
      md << "| " << r.name << " | " << r.what << " | " << join(r.bounds, "; ") << " | " << join(r.measured, "; ")
         << " | " << (r.bit_exact ? "yes" : "**no**") << " | " << r.saturated << " of " << r.values << " | "
         << r.overflowed << " | " << (r.pass ? "pass" : "**FAIL**") << " |\n";
    for (const ZResult& z : zres) {
      double worst = 0;
      for (const ZPoint& p : z.points) worst = std::max(worst, p.resolved / (2.0 * (p.delta + p.step)));
      md << "| " << z.zc.name << " | fp/bp = " << fmt_num(z.zc.ratio, 2) << " (fp " << fmt_num(z.fp) << ", bp "
         << fmt_num(z.zc.bp) << "): two face-on planes, the nearer drawn second, at " << z.points.size()
         << " distances | resolvable separation <= 2 (delta(s) + q(s)) at every distance | worst "
         << fmt_num(worst, 3) << " of the bound, " << z.probes << " probes | " << (z.bit_exact ? "yes" : "**no**")
         << " | - | - | " << (z.pass ? "pass" : "**FAIL**") << " |\n";
    }
    md << "\n## Z-fighting: the resolvable depth difference against distance\n\n"
          "The lecture's perspective (SEED section 3) maps camera distance s to z* = -alpha - beta / s; one step "
          "of the 24-bit depth buffer, 2 / (2^24 - 1) in z*, spans delta(s) = s^2 (bp - fp) / (fp bp (2^24 - 1)) "
          "along the view axis. The clip-space input step 2^-20 in z and w adds q(s) = 2^-20 s (bp - fp) / "
          "(fp bp). Measured: the far plane red at s (at "
       << phases
       << " positions within one step), the near one blue at s - d drawn after it, LESS; the smallest d at which "
          "blue wins everywhere, found by bisection to 0.1 %, the largest over the positions (*resolved*) and "
          "the smallest (*min*: below a step, a separation wins only where the two planes straddle a step).\n\n";
    md << "| case | s | delta(s) | q(s) | resolved | resolved / delta | min | pass |\n";
    md << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const ZResult& z : zres)
      for (const ZPoint& p : z.points)
        md << "| " << z.zc.name << " | " << fmt_num(p.s) << " | " << fmt_num(p.delta) << " | " << fmt_num(p.step) << " | "
           << fmt_num(p.resolved) << " | " << fmt_num(p.resolved / p.delta, 3) << " | " << fmt_num(p.resolved_min) << " | "
           << (p.pass ? "yes" : "**no**") << " |\n";
    if (!zres.empty()) md << "\n![](zfight.png)\n";
    for (const CaseResult& r : results)
      if (!r.bit_exact) md << "\n**" << r.name << "**: " << r.mismatch << "\n";
    md.close();
    if (!md) throw std::runtime_error("cannot write " + out->path("report.md"));

    nlohmann::json j;
    j["report"] = "stability";
    j["pass"] = all_pass;
    j["bit_exact"] = all_exact;
    nlohmann::json jc = nlohmann::json::array();
    for (const CaseResult& r : results) {
      nlohmann::json e = {{"name", r.name},           {"group", r.group},         {"bit_exact", r.bit_exact},
                          {"pass", r.pass},           {"triangles", r.triangles}, {"fragments", r.fragments},
                          {"cycles", r.cycles},       {"values", r.values},       {"saturated", r.saturated},
                          {"overflowed", r.overflowed}, {"bounds", r.bounds},     {"measured", r.measured}};
      jc.push_back(e);
    }
    for (const ZResult& z : zres) {
      nlohmann::json pts = nlohmann::json::array();
      for (const ZPoint& p : z.points)
        pts.push_back({{"distance", p.s}, {"formula", p.delta}, {"input_step", p.step},
                       {"resolved", std::isfinite(p.resolved) ? nlohmann::json(p.resolved) : nlohmann::json()},
                       {"pass", p.pass}});
      jc.push_back({{"name", z.zc.name}, {"group", "zfight"}, {"fp_over_bp", z.zc.ratio}, {"bit_exact", z.bit_exact},
                    {"pass", z.pass}, {"probes", z.probes}, {"cycles", z.cycles}, {"points", pts}});
    }
    j["cases"] = jc;
    std::vector<std::string> files = {"report.md", "report.json", "cases.csv", "zfight.csv"};
    if (!zres.empty()) files.push_back("zfight.png");
    j["files"] = files;
    write_json(out->path("report.json"), j);
    out->commit();
    std::cout << "rastersim report: " << fs::path(out_dir).string() << "/report.md: " << npass << " of "
              << results.size() + zres.size() << " cases pass" << (all_exact ? "" : " (RTL and model differ)") << "\n";
    return !all_exact ? 3 : all_pass ? 0 : kExitBound;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "rastersim: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rs::report
