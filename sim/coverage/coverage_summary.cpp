// rs_coverage_summary: the summary of a merged Verilator coverage file (./run.sh coverage).
//
//   rs_coverage_summary MERGED.dat REASONS.txt OUT.md [--min-lines P] [--min-points P]
//
// Reads the points of MERGED.dat (verilator_coverage --write of every model's files) and
// writes OUT.md: per RTL file the lines covered (a line is covered when a line or branch
// point over it counted) and the toggle points covered; the named cover points (the RTL's
// `cover property` labels, by module and label, over every instance and model), each with its
// count; and every uncovered line run and cover point with its reason from REASONS.txt, or
// "no reason recorded". The totals also go to stdout. With --min-lines / --min-points, exits
// 3 when the covered share is below P percent (after the table is written).
//
// REASONS.txt: one entry a line, `#` comments;
//   point MODULE.LABEL  reason...     a named cover point
//   lines FILE:A-B      reason...     lines A to B of FILE (its name, as rs_clipper.sv)
//   exclude FILE        reason...     FILE (a bench top, a generated package) left out of the
//                                     totals, its figures listed apart with the reason
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "coverage/coverage.hpp"
#include "host/input_file.hpp"
#include "output/output_dir.hpp"

namespace {

struct Point {
  std::map<std::string, std::string> field;  // f, l, S, page, o, h, ...
  unsigned long long count = 0;
};

// A point line (rs::coverage::parse_point), the key's fields each \001 name \002 value.
bool parse(const std::string& line, Point& p) {
  std::string key;
  if (!rs::coverage::parse_point(line, key, p.count)) return false;
  p.field.clear();
  size_t i = 0;
  while (i < key.size()) {
    if (key[i] != '\001') return false;
    const size_t v = key.find('\002', i);
    if (v == std::string::npos) return false;
    const size_t next = key.find('\001', v);
    p.field[key.substr(i + 1, v - i - 1)] =
        key.substr(v + 1, (next == std::string::npos ? key.size() : next) - v - 1);
    i = next == std::string::npos ? key.size() : next;
  }
  return true;
}

std::string base_name(const std::string& path) {
  const size_t s = path.rfind('/');
  return s == std::string::npos ? path : path.substr(s + 1);
}

// The lines of a point: its S field ("3-4", "7", "3-4,9"), else its l.
std::vector<int> lines_of(const Point& p) {
  std::vector<int> out;
  auto it = p.field.find("S");
  const std::string spans = it != p.field.end() ? it->second : p.field.count("l") ? p.field.at("l") : "";
  std::stringstream ss(spans);
  std::string part;
  while (std::getline(ss, part, ',')) {
    const size_t dash = part.find('-');
    const int a = std::atoi(part.substr(0, dash).c_str());
    const int b = dash == std::string::npos ? a : std::atoi(part.substr(dash + 1).c_str());
    for (int l = a; l <= b && l - a < 10000; ++l) out.push_back(l);
  }
  return out;
}

struct Reasons {
  std::map<std::string, std::string> point;                        // MODULE.LABEL -> reason
  std::map<std::string, std::vector<std::pair<std::pair<int, int>, std::string>>> lines;  // file -> runs
  std::map<std::string, std::string> exclude;                      // file -> reason

  std::string for_point(const std::string& name) const {
    auto it = point.find(name);
    return it == point.end() ? "" : it->second;
  }
  std::string for_line(const std::string& file, int l) const {
    auto it = lines.find(file);
    if (it == lines.end()) return "";
    for (const auto& [run, why] : it->second) {
      if (l >= run.first && l <= run.second) return why;
    }
    return "";
  }
};

bool read_reasons(const std::string& path, Reasons& r) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string kind, what, why;
    ss >> kind >> what;
    std::getline(ss, why);
    why.erase(0, why.find_first_not_of(" \t"));
    if (kind == "point" && !what.empty() && !why.empty()) {
      r.point[what] = why;
    } else if (kind == "exclude" && !what.empty() && !why.empty()) {
      r.exclude[what] = why;
    } else if (kind == "lines" && what.find(':') != std::string::npos && !why.empty()) {
      const std::string file = what.substr(0, what.find(':'));
      const std::string range = what.substr(what.find(':') + 1);
      const size_t dash = range.find('-');
      const int a = std::atoi(range.substr(0, dash).c_str());
      const int b = dash == std::string::npos ? a : std::atoi(range.substr(dash + 1).c_str());
      r.lines[file].push_back({{a, b}, why});
    } else {
      std::cerr << "rs_coverage_summary: " << path << ":" << n
                << ": expected `point MODULE.LABEL reason`, `lines FILE:A-B reason` or `exclude FILE reason`\n";
      return false;
    }
  }
  return true;
}

double pct(size_t a, size_t b) { return b ? 100.0 * double(a) / double(b) : 100.0; }

std::string fmt_pct(size_t a, size_t b) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%zu / %zu (%.1f %%)", a, b, pct(a, b));
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: rs_coverage_summary MERGED.dat REASONS.txt OUT.md [--min-lines P] [--min-points P]\n";
    return 2;
  }
  const std::string merged = argv[1], reasons_path = argv[2], out_path = argv[3];
  double min_lines = -1, min_points = -1;
  for (int i = 4; i < argc; i += 2) {
    const std::string opt = argv[i];
    if (i + 1 == argc) {
      std::cerr << "rs_coverage_summary: " << opt << " needs a value\n";
      return 2;
    }
    // A share is a percentage, 0 to 100, written whole: not NaN, not 1e400, not "95%".
    char* stop = nullptr;
    const double v = std::strtod(argv[i + 1], &stop);
    const bool share = stop != argv[i + 1] && *stop == '\0' && v >= 0 && v <= 100;
    if ((opt == "--min-lines" || opt == "--min-points") && !share) {
      std::cerr << "rs_coverage_summary: " << opt << " " << argv[i + 1] << ": not a percentage from 0 to 100\n";
      return 2;
    }
    if (opt == "--min-lines") {
      min_lines = v;
    } else if (opt == "--min-points") {
      min_points = v;
    } else {
      std::cerr << "rs_coverage_summary: unknown option " << opt << "\n";
      return 2;
    }
  }
  // The inputs regular files (a FIFO or a device refused before it is opened); the summary
  // staged and published whole, never over an input, a device or a folder.
  std::optional<rs::OutputFile> out_file;
  try {
    rs::check_input_file(merged, {"coverage file", 4096 * rs::kMiB});
    rs::check_input_file(reasons_path, {"reasons file", 16 * rs::kMiB});
    rs::InputFiles inputs;
    inputs.add(merged, "the coverage file this run reads");
    inputs.add(reasons_path, "the reasons file this run reads");
    out_file.emplace(out_path, inputs);
  } catch (const std::exception& e) {
    std::cerr << "rs_coverage_summary: " << e.what() << "\n";
    return 2;
  }
  Reasons reasons;
  if (!read_reasons(reasons_path, reasons)) {
    std::cerr << "rs_coverage_summary: cannot read the reasons " << reasons_path << "\n";
    return 2;
  }
  std::ifstream in(merged, std::ios::binary);
  if (!in) {
    std::cerr << "rs_coverage_summary: cannot read " << merged << "\n";
    return 2;
  }

  std::map<std::string, std::map<int, unsigned long long>> line_hits;  // file -> line -> count
  std::map<std::string, std::pair<size_t, size_t>> toggles;           // file -> covered, total
  struct Cover {
    unsigned long long count = 0;
    std::set<std::string> seen, hit;  // instances (hierarchy)
    std::string file;
    int line = 0;
  };
  std::map<std::string, Cover> covers;  // MODULE.LABEL
  std::string line;
  Point p;
  size_t bad = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!parse(line, p)) {
      ++bad;
      continue;
    }
    const std::string file = base_name(p.field["f"]);
    const std::string page = p.field["page"];
    const std::string kind = page.substr(0, page.find('/'));
    std::string module = page.find('/') == std::string::npos ? "" : page.substr(page.find('/') + 1);
    // A parameterized module's copies are named MODULE__T..., MODULE__P...: one module here.
    if (module.find("__") != std::string::npos) module.erase(module.find("__"));
    if (kind == "v_line" || kind == "v_branch") {
      for (int l : lines_of(p)) {
        auto& c = line_hits[file][l];
        c = std::max(c, p.count);
      }
    } else if (kind == "v_toggle") {
      auto& t = toggles[file];
      ++t.second;
      if (p.count > 0) ++t.first;
    } else if (kind == "v_user") {
      Cover& c = covers[module + "." + p.field["o"]];
      c.count += p.count;
      c.seen.insert(p.field["h"]);
      if (p.count > 0) c.hit.insert(p.field["h"]);
      c.file = file;
      c.line = std::atoi(p.field["l"].c_str());
    }
  }
  if (bad) std::cerr << "rs_coverage_summary: " << bad << " lines of " << merged << " are not coverage points\n";

  std::ofstream out(out_file->path(), std::ios::binary | std::ios::trunc);
  out << "# RTL coverage\n\n";
  out << "Lines: a line of an RTL file is covered when a line or branch point over it counted. "
         "Toggles: each bit of each signal, both ways. Named cover points: the RTL's `cover property` "
         "labels, by module, over every instance in every model.\n\n";
  out << "| file | lines | toggles |\n|---|---|---|\n";
  // A file's lines covered and in all, and its toggles covered and in all.
  struct Counts {
    size_t lc = 0, lt = 0, tc = 0, tt = 0;
  };
  auto counts_of = [&](const std::string& f) {
    Counts k;
    if (line_hits.count(f)) {
      for (const auto& [l, n] : line_hits[f]) {
        ++k.lt;
        if (n > 0) ++k.lc;
      }
    }
    if (toggles.count(f)) std::tie(k.tc, k.tt) = toggles[f];
    return k;
  };
  size_t lc = 0, lt = 0, tc = 0, tt = 0;
  std::set<std::string> files;
  for (const auto& [f, _] : line_hits) files.insert(f);
  for (const auto& [f, _] : toggles) files.insert(f);
  std::vector<std::string> left_out;
  for (const auto& f : files) {
    if (reasons.exclude.count(f)) {
      left_out.push_back(f);
      continue;
    }
    const Counts k = counts_of(f);
    out << "| " << f << " | " << fmt_pct(k.lc, k.lt) << " | " << fmt_pct(k.tc, k.tt) << " |\n";
    lc += k.lc;
    lt += k.lt;
    tc += k.tc;
    tt += k.tt;
  }
  out << "| **all** | " << fmt_pct(lc, lt) << " | " << fmt_pct(tc, tt) << " |\n\n";
  if (!left_out.empty()) {
    out << "Left out of the totals:\n\n";
    for (const auto& f : left_out) {
      const Counts k = counts_of(f);
      out << "- " << f << " (lines " << fmt_pct(k.lc, k.lt) << ", toggles " << fmt_pct(k.tc, k.tt)
          << "): " << reasons.exclude.at(f) << "\n";
    }
    out << "\n";
  }

  size_t pc = 0;
  out << "## Named cover points\n\n| point | count | instances hit |\n|---|---|---|\n";
  for (const auto& [name, c] : covers) {
    if (c.count > 0) ++pc;
    out << "| " << name << " | " << c.count << " | " << c.hit.size() << " / " << c.seen.size() << " |\n";
  }
  out << "\n**" << fmt_pct(pc, covers.size()) << "** of the named cover points hit.\n\n";

  out << "## Not covered, and why\n\n";
  size_t unexplained = 0;
  for (const auto& [name, c] : covers) {
    if (c.count > 0) continue;
    std::string why = reasons.for_point(name);
    if (why.empty()) {
      why = "no reason recorded";
      ++unexplained;
    }
    out << "- point `" << name << "` (" << c.file << ":" << c.line << "): " << why << "\n";
  }
  for (const auto& [f, ls] : line_hits) {
    if (reasons.exclude.count(f)) continue;
    // Runs of uncovered lines, each with its reason (a run splits where the reason changes).
    int a = -1, b = -1;
    std::string run_why;
    auto flush = [&] {
      if (a < 0) return;
      std::string why = run_why;
      if (why.empty()) {
        why = "no reason recorded";
        ++unexplained;
      }
      std::string range = std::to_string(a);
      if (b > a) {
        range += '-';
        range += std::to_string(b);
      }
      out << "- lines `" << f << ":" << range << "`: " << why << "\n";
      a = b = -1;
    };
    for (const auto& [l, n] : ls) {
      if (n > 0) {
        flush();
        continue;
      }
      const std::string why = reasons.for_line(f, l);
      if (a >= 0 && why == run_why) {
        b = l;
      } else {
        flush();
        a = b = l;
        run_why = why;
      }
    }
    flush();
  }
  out.close();
  try {
    if (!out) throw std::runtime_error("cannot write the summary");
    out_file->commit();
  } catch (const std::exception& e) {
    std::cerr << "rs_coverage_summary: " << out_path << ": " << e.what() << "\n";
    return 1;
  }

  std::printf("lines   %s\ntoggles %s\npoints  %s\nuncovered without a reason: %zu\n", fmt_pct(lc, lt).c_str(),
              fmt_pct(tc, tt).c_str(), fmt_pct(pc, covers.size()).c_str(), unexplained);
  if ((min_lines >= 0 && pct(lc, lt) < min_lines) || (min_points >= 0 && pct(pc, covers.size()) < min_points)) {
    std::fprintf(stderr, "rs_coverage_summary: below the required share (lines %.1f, points %.1f)\n", min_lines,
                 min_points);
    return 3;
  }
  return 0;
}
