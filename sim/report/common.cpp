#include "report/common.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "output/stats.hpp"

namespace rs::report {

bool parse_viewport(const std::string& size, int& width, int& height) {
  char x = 0;
  std::istringstream in(size);
  if (!(in >> width >> x >> height) || x != 'x' || !in.eof() || width < 1 || height < 1 || width > 4096 ||
      height > 4096) {
    std::cerr << "rastersim: error: --size " << size << ": want WxH with each side in 1..4096\n";
    return false;
  }
  return true;
}

bool open_report_dir(std::optional<OutputDir>& out, const std::string& out_dir, const std::set<std::string>& files,
                     bool overwrite) {
  namespace fs = std::filesystem;
  try {
    out.emplace(out_dir, files_of_earlier_run(fs::absolute(out_dir).lexically_normal(), "report.json", files),
                overwrite);
    return true;
  } catch (const OutputPathError& e) {
    std::cerr << "rastersim: error: --out " << out_dir << ": " << e.what() << "\n";
    return false;
  }
}

std::string md_table_head(std::initializer_list<std::string> columns) {
  std::string head = "|", rule = "|";
  for (const std::string& c : columns) {
    head += " " + c + " |";
    rule += " --- |";
    for (size_t i = c.find(" | "); i != std::string::npos; i = c.find(" | ", i + 1)) rule += " --- |";
  }
  return head + "\n" + rule + "\n";
}

std::string fmt_num(double v, int digits) {
  if (std::isinf(v)) return "inf";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace rs::report
