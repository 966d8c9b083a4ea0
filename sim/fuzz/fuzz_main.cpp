// rastersim fuzz: random streams through the RTL and the model, compared at
// every stream boundary and frame for frame; a failing stream is shrunk to a
// small triangle file.
//
//   rastersim fuzz [--seed S] [--streams N] [--shard K/N] [--stream I]
//                  [--draws D] [--triangles T] [--max-side M] [--profile mixed|front-end]
//                  [--out DIR] [--overwrite] [--no-shrink] [--self-check]
//
// Stream i of campaign S is random_stream(stream_seed(S, i)) with its own
// stall plan (input gaps and colour-write back-pressure from the same seed):
// a stream is reproduced by its campaign seed and index alone
// (`--seed S --stream I`), whatever shard or machine ran it first. --shard K/N
// runs the streams i with i mod N = K - 1 of 0 .. streams - 1, so N shards
// run every stream exactly once between them (docs/testing.md: with GNU
// parallel, on one host or several).
//
// The --out folder (default fuzz_out) is written as a whole when the run
// ends (OutputDir): fuzz.json (the campaign, its totals, each failure) and,
// per failing stream, stream_I.tri, the shrunk stream (and with --stream I
// the whole stream, stream_I_full.tri), a triangle file that
// `rastersim render --triangles` reads and a regression test can hold. A run
// stopped by a signal publishes what it found so far, fuzz.json saying
// "complete": false. Exit 0 when every stream agreed, 3 when one did not, 1
// on an error, 2 on bad usage.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_checks.hpp"
#include "fuzz/fuzz_run.hpp"
#include "fuzz/random_stream.hpp"
#include "host/splitmix.hpp"
#include "host/stop.hpp"
#include "host/to_hardware.hpp"
#include "host/triangle_file.hpp"
#include "interrupt.hpp"
#include "output/output_dir.hpp"
#include "output/progress.hpp"

namespace rs::fuzz {

namespace {

using Clock = std::chrono::steady_clock;

bool parse_shard(const std::string& s, uint64_t& k, uint64_t& n) {
  const size_t slash = s.find('/');
  if (slash == std::string::npos) return false;
  const std::string a = s.substr(0, slash), b = s.substr(slash + 1);
  auto whole = [](const std::string& t, uint64_t& v) {
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && ec == std::errc() && p == t.data() + t.size();
  };
  return whole(a, k) && whole(b, n) && n >= 1 && k >= 1 && k <= n;
}

}  // namespace

int fuzz_main(int argc, char** argv) {
  CLI::App app{"rastersim fuzz: random streams through the RTL and the model, compared at every stream boundary",
               "rastersim fuzz"};
  uint64_t seed = 1, streams = 100;
  std::optional<uint64_t> only;
  std::string shard = "1/1", out = "fuzz_out", profile = "mixed";
  StreamShape shape;
  bool overwrite = false, no_shrink = false, self_check = false;
  app.add_option("--seed", seed, "the campaign's seed (default 1)")->check(cli::integer_in(0, UINT64_MAX));
  app.add_option("--streams", streams, "streams in the campaign, 0 .. N-1 (default 100)")
      ->check(cli::integer_in(1, uint64_t(1) << 40));
  app.add_option("--shard", shard, "K/N: run only the streams i with i mod N = K - 1 (default 1/1)");
  app.add_option("--stream", only, "run only stream I of the campaign (to reproduce it; also written whole, as "
                                   "stream_I_full.tri)")
      ->check(cli::integer_in(0, (uint64_t(1) << 40) - 1));
  app.add_option("--draws", shape.max_draws, "most draws a stream (default 6)")->check(cli::integer_in(1, 64));
  app.add_option("--triangles", shape.max_triangles, "most triangles a draw (default 48)")
      ->check(cli::integer_in(1, 100000));
  app.add_option("--max-side", shape.max_side, "the viewport's largest side, 1..4096 (default 4096)")
      ->check(cli::integer_in(1, 4096));
  app.add_option("--profile", profile,
                 "mixed: every kind of triangle; front-end: mostly small, clipped and rejected ones (the clipper and "
                 "setup at their rate, few fragments a triangle)")
      ->check(CLI::IsMember({"mixed", "front-end"}));
  app.add_option("--out", out, "output folder: fuzz.json and the shrunk failing streams (default fuzz_out)");
  app.add_flag("--overwrite", overwrite, "replace the --out folder even if it holds files rastersim did not write");
  app.add_flag("--no-shrink", no_shrink, "report failing streams without shrinking them");
  app.add_flag("--self-check", self_check,
               "alter the model on purpose (a blending draw's triangles with x > 0 at their first vertex reach it "
               "one step redder), to see the fuzzer find the difference and shrink it");
  try {
    app.parse(argc - 1, argv + 1);  // argv[1] is "fuzz"
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  shape.profile = profile == "front-end" ? Profile::FrontEnd : Profile::Mixed;
  uint64_t shard_k = 1, shard_n = 1;
  if (!parse_shard(shard, shard_k, shard_n)) {
    std::cerr << "rastersim fuzz: error: --shard " << shard << ": want K/N with 1 <= K <= N\n";
    return 2;
  }
  if (only && *only >= streams) {
    std::cerr << "rastersim fuzz: error: --stream " << *only << ": the campaign has streams 0 .. " << streams - 1
              << "\n";
    return 2;
  }
  if (out.empty()) {
    std::cerr << "rastersim fuzz: error: --out: empty path; name the output folder\n";
    return 2;
  }
  std::optional<OutputDir> dir;
  try {
    dir.emplace(out, [](const std::string& n) { return n == "fuzz.json" || n.ends_with(".tri"); }, overwrite);
  } catch (const OutputPathError& e) {
    std::cerr << "rastersim fuzz: error: --out " << out << ": " << e.what() << "\n";
    return 1;
  }

  // What, beside the seed and index, fixes a stream: for the reproduction's command.
  const std::string shape_args = " --profile " + profile + " --draws " + std::to_string(shape.max_draws) +
                                 " --triangles " + std::to_string(shape.max_triangles) + " --max-side " +
                                 std::to_string(shape.max_side);
  const ModelInput mutation = self_check ? self_check_mutation() : ModelInput{};
  StreamRunner runner;  // one core for the campaign, restarted for each stream
  nlohmann::json failures = nlohmann::json::array();
  uint64_t triangles = 0, fragments = 0, cycles = 0, beats = 0, done = 0;
  const auto t0 = Clock::now();
  bool complete = true;
  int stopped_by = 0;
  {
    Progress progress("fuzz", only ? 1 : shard_size(streams, shard_k, shard_n), "streams");
    const auto one = [&](uint64_t i) {
      const uint64_t s_seed = stream_seed(seed, i);
      const ClipStream s = random_stream(s_seed, shape);
      const StallPlan stalls = stream_stalls(s_seed);
      // A stream run alone is also written whole, to read or render.
      if (only) write_triangle_file(dir->path("stream_" + std::to_string(i) + "_full.tri"), s);
      Outcome o;
      try {
        o = runner.run(s, stalls, mutation);
      } catch (const InputRangeError& e) {
        // The generator made what the hardware's input cannot hold: the fuzzer's own bug.
        o.failure = std::string("the generated stream is refused by to_hardware(): ") + e.what();
      }
      triangles += o.triangles, fragments += o.fragments, cycles += o.cycles, beats += o.beats;
      ++done;
      progress.update(done);
      if (!o.failure) return;
      char hex[24];
      std::snprintf(hex, sizeof hex, "0x%016llx", static_cast<unsigned long long>(s_seed));
      progress.note("stream " + std::to_string(i) + " (seed " + hex + "): " + *o.failure);
      // On a core of its own (as --stream I runs it): does it fail without the streams before it?
      const bool alone = run_stream(s, stalls, mutation).failure.has_value();
      if (!alone) progress.note("  (on a new core it passes: it fails only after the streams before it)");
      nlohmann::json f = {{"stream", i},
                          {"stream_seed", hex},
                          {"failure", *o.failure},
                          {"reproduce", "rastersim fuzz --seed " + std::to_string(seed) + " --streams " +
                                            std::to_string(streams) + " --stream " + std::to_string(i) +
                                            shape_args + (self_check ? " --self-check" : "")},
                          {"stall_plan",
                           {{"input_gap", stalls.input_gap},
                            {"output_stall", stalls.output_stall},
                            {"tap_stall", stalls.tap_stall},
                            {"seed", stalls.seed}}},
                          {"fails_alone", alone},
                          {"draws", s.draw_list().size()},
                          {"triangles", s.tris.size()}};
      if (!no_shrink && alone) {
        ShrinkLog log;
        StreamRunner shrinker;
        const ClipStream small = shrink(
            s, [&](const ClipStream& t) { return shrinker.run(t, stalls, mutation).failure.has_value(); }, log,
            [&](const std::string& step) { progress.set_label("shrinking stream " + std::to_string(i) + ": " + step); });
        progress.set_label("fuzz");
        const std::string name = "stream_" + std::to_string(i) + ".tri";
        write_triangle_file(dir->path(name), small);
        const Outcome again = run_stream(small, stalls, mutation);
        f["shrunk"] = {{"file", name},
                       {"draws", log.draws_after},
                       {"triangles", log.triangles_after},
                       {"runs", log.runs},
                       {"failure", again.failure.value_or("")}};
        progress.note("  shrunk to " + std::to_string(log.triangles_after) + " triangle(s) in " +
                      std::to_string(log.draws_after) + " draw(s) after " + std::to_string(log.runs) +
                      " runs: " + out + "/" + name);
      }
      failures.push_back(f);
    };
    try {
      if (only) one(*only);
      else for_each_in_shard(streams, shard_k, shard_n, one);
    } catch (const Interrupted& e) {
      complete = false;
      stopped_by = e.signal;
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  nlohmann::json j = {{"seed", seed},
                      {"streams", streams},
                      {"shard", shard},
                      {"streams_run", done},
                      {"complete", complete},
                      {"self_check", self_check},
                      {"shape",
                       {{"profile", profile},
                        {"max_draws", shape.max_draws},
                        {"max_triangles", shape.max_triangles},
                        {"max_side", shape.max_side}}},
                      {"triangles", triangles},
                      {"fragments", fragments},
                      {"cycles", cycles},
                      {"beats_compared", beats},
                      {"seconds", seconds},
                      {"triangles_per_second", seconds > 0 ? double(triangles) / seconds : 0.0},
                      {"fragments_per_second", seconds > 0 ? double(fragments) / seconds : 0.0},
                      {"failures", failures}};
  {
    FILE* f = std::fopen(dir->path("fuzz.json").c_str(), "w");
    const std::string text = j.dump(2) + "\n";
    if (!f || std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fclose(f) != 0) {
      std::cerr << "rastersim fuzz: error: writing " << out << "/fuzz.json failed\n";
      return 1;
    }
  }
  dir->commit();
  std::printf("rastersim fuzz: %llu stream(s) of %llu (shard %s, seed %llu): %llu triangles, %llu fragments, "
              "%llu cycles, %llu beats compared in %.1f s (%.0f triangles/s, %.0f fragments/s); %zu failing\n",
              static_cast<unsigned long long>(done), static_cast<unsigned long long>(streams), shard.c_str(),
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(triangles),
              static_cast<unsigned long long>(fragments), static_cast<unsigned long long>(cycles),
              static_cast<unsigned long long>(beats), seconds, seconds > 0 ? double(triangles) / seconds : 0.0,
              seconds > 0 ? double(fragments) / seconds : 0.0, failures.size());
  if (!complete) {
    std::cerr << "rastersim fuzz: stopped by signal " << stopped_by << " after " << done << " stream(s); "
              << out << "/fuzz.json holds what was found\n";
    die_by_signal(stopped_by);
  }
  return failures.empty() ? 0 : 3;
}

}  // namespace rs::fuzz
