// Coverage totals of a process (coverage.hpp).
#include "coverage/coverage.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <string>

namespace rs::coverage {
namespace {

struct Totals {
  std::mutex mutex;
  // Per model, per point (Verilator's key, control characters and all), the count.
  std::map<std::string, std::map<std::string, unsigned long long>> points;
  bool at_exit = false;
  unsigned long long scratch = 0;
  bool warned = false;
};

Totals& totals() {
  static Totals* t = new Totals;  // never destroyed: the exit handler reads it
  return *t;
}

}  // namespace

bool parse_point(const std::string& line, std::string& key, unsigned long long& count) {
  if (line.size() < 6 || line.compare(0, 3, "C '") != 0) return false;
  const size_t end = line.rfind("' ");
  if (end == std::string::npos || end < 3) return false;
  key = line.substr(3, end - 3);
  char* stop = nullptr;
  count = std::strtoull(line.c_str() + end + 2, &stop, 10);
  return stop && *stop == '\0';
}

namespace {

// Each model's totals, written whole to a scratch name and renamed: a reader never sees half.
// The points counted go to <model>-<pid>.dat; the first process to write a model's points also
// writes all of them, counted or not, to <model>-all.dat (created exclusively), so that the merge
// knows every point while each process's own file stays small.
bool write_points(const std::string& path, const std::map<std::string, unsigned long long>& points,
                  bool counted_only) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << "# SystemC::Coverage-3\n";
    for (const auto& [key, count] : points) {
      if (!counted_only || count > 0) out << "C '" << key << "' " << count << "\n";
    }
    if (!out) {
      std::cerr << "rastersim: coverage: cannot write " << tmp << "\n";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::cerr << "rastersim: coverage: cannot rename " << tmp << ": " << ec.message() << "\n";
  return !ec;
}

void write_all_at_exit() { write_now(); }

}  // namespace

void write_now() {
  Totals& t = totals();
  std::lock_guard<std::mutex> lock(t.mutex);
  for (const auto& [model, points] : t.points) {
    write_points(dir() + "/" + model + "-" + std::to_string(::getpid()) + ".dat", points, true);
    const std::string all = dir() + "/" + model + "-all.dat";
    const int fd = ::open((all + ".claim").c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      ::close(fd);
      write_points(all, points, false);
    }
  }
  t.points.clear();
}

const std::string& dir() {
  static const std::string d = [] {
    const char* env = std::getenv("RASTERSIM_COVERAGE_DIR");
    if (!env || !*env) return std::string();
    std::error_code ec;
    if (!std::filesystem::is_directory(env, ec)) {
      std::cerr << "rastersim: coverage: RASTERSIM_COVERAGE_DIR=" << env
                << " is not a folder; coverage is not collected\n";
      return std::string();
    }
    return std::string(env);
  }();
  return d;
}

std::string scratch_file(const std::string& model) {
  Totals& t = totals();
  std::lock_guard<std::mutex> lock(t.mutex);
  return dir() + "/" + model + "-" + std::to_string(::getpid()) + "-" + std::to_string(t.scratch++) + ".scratch";
}

void absorb(const std::string& model, const std::string& file) {
  Totals& t = totals();
  std::ifstream in(file, std::ios::binary);
  std::map<std::string, unsigned long long> read;
  std::string line, key;
  unsigned long long count = 0;
  bool ok = static_cast<bool>(in);
  while (ok && std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!parse_point(line, key, count)) {
      ok = false;
      break;
    }
    read[key] += count;
  }
  in.close();
  std::error_code ec;
  std::filesystem::remove(file, ec);
  std::lock_guard<std::mutex> lock(t.mutex);
  if (!ok) {
    if (!t.warned) std::cerr << "rastersim: coverage: cannot read " << file << "; its counts are lost\n";
    t.warned = true;
    return;
  }
  auto& mine = t.points[model];
  for (const auto& [k, c] : read) mine[k] += c;
  if (!t.at_exit) {
    t.at_exit = true;
    std::atexit(write_all_at_exit);
  }
}

}  // namespace rs::coverage
