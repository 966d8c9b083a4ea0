// rastersim bench: performance figures, printed (never asserted in tests).
//
// For each scene: cycles per frame from the RTL next to the structural bound
// max(fragments, rows, triangles) — a fragment, a scanline of a bounding box
// or a triangle each take at least a clock somewhere — the simulation speed
// of the verilated core, and the model's speed.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core_sim.hpp"
#include "host/scenes.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

int bench_main(int argc, char** argv) {
  CLI::App app{"rastersim bench: cycles per frame, simulation speed"};
  std::string json_path;
  std::vector<std::string> scenes = {"sphere", "fill", "fan", "mesh"};
  int width = 640, height = 480;
  app.add_option("--json", json_path, "also write the figures as JSON");
  app.add_option("--scenes", scenes, "scenes to measure");
  app.add_option("--width", width)->check(CLI::Range(1, 4096));
  app.add_option("--height", height)->check(CLI::Range(1, 4096));
  // argv[1] is "bench".
  try {
    app.parse(argc - 1, argv + 1);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  nlohmann::json out = nlohmann::json::array();
  std::printf("rastersim bench, %dx%d (RTL without the checker; model alone)\n\n", width, height);
  std::printf("%-8s %6s %9s %7s %9s %9s %8s %8s %10s %10s %12s\n", "scene", "tris", "fragments", "rows",
              "bound", "cycles", "cyc/frag", "cyc/bnd", "clear cyc", "sim Mc/s", "model Mfrag/s");
  for (const std::string& name : scenes) {
    rs::ClipStream s;
    try {
      s = rs::build_scene(name, width, height);
    } catch (const std::exception& e) {
      std::cerr << "rastersim bench: error: " << e.what() << "\n";
      return 1;
    }
    const rs::fmt::cfg_t cfg = rs::make_cfg(s);
    const auto tris = rs::to_hardware(s, cfg);

    rs::ModelCore model(cfg);
    model.clear();
    auto t0 = Clock::now();
    for (const auto& t : tris) model.draw(t);
    const double model_s = since(t0);
    const rs::CoreCounts& mc = model.counts();

    rs::CoreSim sim(cfg);
    t0 = Clock::now();
    const uint64_t clear = sim.clear();
    const uint64_t cycles = sim.draw(tris);
    const double sim_s = since(t0);

    const uint64_t bound = std::max({mc.fragments, mc.rows, mc.triangles_in});
    const double cpf = mc.fragments ? double(cycles) / double(mc.fragments) : 0.0;
    const double cpb = bound ? double(cycles) / double(bound) : 0.0;
    const double mcs = double(cycles + clear) / sim_s / 1e6;
    const double mfs = double(mc.fragments) / model_s / 1e6;
    std::printf("%-8s %6llu %9llu %7llu %9llu %9llu %8.4f %8.4f %10llu %10.2f %12.2f\n", name.c_str(),
                (unsigned long long)mc.triangles_in, (unsigned long long)mc.fragments, (unsigned long long)mc.rows,
                (unsigned long long)bound, (unsigned long long)cycles, cpf, cpb, (unsigned long long)clear, mcs, mfs);
    out.push_back({{"scene", name},
                   {"width", width},
                   {"height", height},
                   {"triangles", mc.triangles_in},
                   {"triangles_drawn", mc.triangles_drawn},
                   {"fragments", mc.fragments},
                   {"rows", mc.rows},
                   {"spans", mc.spans},
                   {"structural_bound_cycles", bound},
                   {"cycles", cycles},
                   {"clear_cycles", clear},
                   {"cycles_per_fragment", cpf},
                   {"cycles_per_bound", cpb},
                   {"sim_cycles_per_second", mcs * 1e6},
                   {"model_fragments_per_second", mfs * 1e6}});
  }
  std::printf(
      "\nbound = max(fragments, rows, triangles). Goal: at most 1.02 cycles per fragment on large triangles (fill);\n"
      "small triangles are bound by triangle setup (sixteen parallel dividers, 4 bits a clock: 17 clocks a triangle).\n");
  if (!json_path.empty()) {
    std::ofstream f(json_path);
    f << out.dump(2) << "\n";
    if (!f) {
      std::cerr << "rastersim bench: error: cannot write " << json_path << "\n";
      return 1;
    }
  }
  return 0;
}
