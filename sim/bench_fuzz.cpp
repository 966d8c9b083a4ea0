// rastersim bench's fuzzer figures (bench_fuzz.hpp).
#include "bench_fuzz.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "fuzz/fuzz_run.hpp"
#include "fuzz/random_stream.hpp"
#include "host/to_hardware.hpp"

namespace rs {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

int bench_fuzz(int streams, nlohmann::json& out) {
  struct Campaign {
    const char* name;
    fuzz::StreamShape shape;
    int streams;
  };
  fuzz::StreamShape front;
  front.profile = fuzz::Profile::FrontEnd;
  front.max_triangles = 10000;  // the CI's front-end campaign
  const Campaign campaigns[] = {{"mixed", {}, streams}, {"front-end", front, std::max(1, streams / 4)}};
  std::printf("\nfuzzer (campaign seed 1, each stream with its stall plan): the RTL checked against the model at "
              "every stream boundary, and the model alone\n%-10s %7s %9s %10s %9s %11s %11s %11s %11s\n",
              "profile", "streams", "tris", "fragments", "cycles", "check tri/s", "check Mfr/s", "model tri/s",
              "model Mfr/s");
  for (const Campaign& c : campaigns) {
    fuzz::StreamRunner runner;
    uint64_t tris = 0, frags = 0, cycles = 0;
    double check_s = 0, model_s = 0;
    for (int i = 0; i < c.streams; ++i) {
      const uint64_t seed = fuzz::stream_seed(1, uint64_t(i));
      const ClipStream s = fuzz::random_stream(seed, c.shape);
      auto t0 = Clock::now();
      const fuzz::Outcome o = runner.run(s, fuzz::stream_stalls(seed));
      check_s += since(t0);
      if (o.failure) {
        std::fprintf(stderr, "rastersim bench: fuzz stream %d of %s: %s\n", i, c.name, o.failure->c_str());
        return 1;
      }
      tris += o.triangles;
      frags += o.fragments;
      cycles += o.cycles;
      // The model alone: the stream's beats through ModelCore, its textures loaded and its frame
      // cleared first (not timed), as the checker's model takes them.
      const fmt::cfg_t cfg = make_cfg(s);
      const auto beats = to_hardware(s, cfg);
      const host::TexPacking tex = texture_packing(s);
      ModelCore model(cfg);
      if (!tex.writes.empty()) model.load_textures(tex);
      model.clear();
      t0 = Clock::now();
      for (const auto& b : beats) model.draw(b);
      model_s += since(t0);
    }
    const auto rate = [](uint64_t n, double s) { return s > 0 ? double(n) / s : 0.0; };
    std::printf("%-10s %7d %9llu %10llu %9llu %11.0f %11.3f %11.0f %11.3f\n", c.name, c.streams,
                (unsigned long long)tris, (unsigned long long)frags, (unsigned long long)cycles, rate(tris, check_s),
                rate(frags, check_s) / 1e6, rate(tris, model_s), rate(frags, model_s) / 1e6);
    out.push_back({{"fuzz_profile", c.name},
                   {"streams", c.streams},
                   {"triangles", tris},
                   {"fragments", frags},
                   {"cycles", cycles},
                   {"check_seconds", check_s},
                   {"model_seconds", model_s},
                   {"check_triangles_per_second", rate(tris, check_s)},
                   {"check_fragments_per_second", rate(frags, check_s)},
                   {"model_triangles_per_second", rate(tris, model_s)},
                   {"model_fragments_per_second", rate(frags, model_s)}});
  }
  return 0;
}

}  // namespace rs
