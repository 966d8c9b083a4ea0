// rastersim bench's memory figures (bench_memory.hpp).
#include "bench_memory.hpp"

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "interrupt.hpp"

extern char** environ;

namespace rs {

namespace {

namespace fs = std::filesystem;

// A private folder for the triangle file and the renders' outputs, removed
// with all it holds when the figures are done (or a stop signal ends them).
class ScratchDir {
 public:
  ScratchDir() {
    std::string templ = (fs::temp_directory_path() / "rastersim-bench-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("cannot create a folder in " + templ);
    path_ = templ;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct ChildRun {
  int status = 0;           // as wait4 gives it
  uint64_t peak_rss = 0;    // bytes
  double seconds = 0.0;
};

// Runs this program with args and waits for it, polling the stop request:
// a stop signal is passed on to the child, and then ends this run too.
ChildRun run_self(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string self = "/proc/self/exe";
  argv.push_back(self.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (const int err = ::posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ); err != 0)
    throw std::runtime_error("cannot start rastersim render: " + std::error_code(err, std::generic_category()).message());
  ChildRun r;
  struct rusage ru {};
  bool passed_on = false;
  while (true) {
    const pid_t got = ::wait4(pid, &r.status, WNOHANG, &ru);
    if (got == pid) break;
    if (got < 0 && errno != EINTR) throw std::runtime_error("cannot wait for rastersim render");
    if (stop_signal != 0 && !passed_on) {
      ::kill(pid, int(stop_signal));
      passed_on = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.peak_rss = uint64_t(ru.ru_maxrss) * 1024;  // Linux gives kibibytes
  throw_if_interrupted();
  return r;
}

}  // namespace

int bench_memory(int size, nlohmann::json& out) {
  install_stop_handlers();
  try {
    ScratchDir dir;
    const fs::path tri = dir.path() / "full_screen.tri";
    {
      // One triangle over the whole viewport: its legs along the left and
      // bottom edges, its hypotenuse beyond the top-right corner (the
      // clipper cuts it at the guard band), every pixel a fragment.
      std::ofstream f(tri);
      f << "viewport " << size << " " << size << "\n"
        << "tri -1 -1 0.5 1  3 -1 0.5 1  -1 3 0.5 1  1 0 0 1  0 1 0 1  0 0 1 1\n";
      if (!f) throw std::runtime_error("cannot write " + tri.string());
    }
    std::printf("\nmemory: one triangle over %d x %d, each engine in a process of its own\n%-7s %12s %10s %10s %14s\n",
                size, size, "engine", "fragments", "peak MiB", "seconds", "checker beats");
    double rtl_rss = 0.0;
    for (const char* engine : {"rtl", "model", "both"}) {
      const fs::path o = dir.path() / engine;
      const ChildRun r = run_self({"render", "--triangles", tri.string(), "--engine", engine, "--out", o.string(),
                                   "--quiet"});
      if (!WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0) {
        std::fprintf(stderr, "rastersim bench: error: the %d x %d render with --engine %s failed (status %d)\n",
                     size, size, engine, r.status);
        return 1;
      }
      nlohmann::json st;
      std::ifstream(o / "stats.json") >> st;
      const uint64_t frags = st.value("fragments", uint64_t(0));
      const uint64_t queued = st.value("checker_peak_queued_beats", uint64_t(0));
      const double mib = double(r.peak_rss) / (1024.0 * 1024.0);
      if (std::string(engine) == "rtl") rtl_rss = mib;
      char ratio[48] = "";
      if (std::string(engine) == "both" && rtl_rss > 0)
        std::snprintf(ratio, sizeof ratio, "   (%.2fx the RTL's)", mib / rtl_rss);
      std::printf("%-7s %12llu %10.1f %10.2f %14s%s\n", engine, (unsigned long long)frags, mib, r.seconds,
                  std::string(engine) == "both" ? std::to_string(queued).c_str() : "-", ratio);
      nlohmann::json e = {{"memory_engine", engine},
                          {"memory_size", size},
                          {"fragments", frags},
                          {"peak_rss_bytes", r.peak_rss},
                          {"seconds", r.seconds}};
      if (std::string(engine) == "both") {
        e["checker_peak_queued_beats"] = queued;
        e["bit_exact"] = st.value("bit_exact", false);
      }
      out.push_back(e);
    }
    std::printf(
        "The checker holds what the RTL has in flight and at most a span's fragments (its model makes a\n"
        "span's fragments when the RTL's first of them comes): its beats do not grow with the triangle.\n");
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "\nrastersim bench: stopped by signal %d\n", e.signal);
    die_by_signal(e.signal);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rastersim bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rs
