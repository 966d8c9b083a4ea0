// rastersim: command-line front end.
//
//   rastersim render --scene NAME --engine rtl|model|both --out DIR [--size WxH] ...
//   rastersim scenes [--print NAME]
//   rastersim bench [--scenes A,B] [--json FILE]
//   rastersim report error-vs-runtime --scene NAME --out DIR
//   rastersim animate --scene snakes|flag|FILE.json --frames N --out DIR
#include <CLI/CLI.hpp>

#include <charconv>
#include <iostream>
#include <string>

#include "cli_checks.hpp"
#include "host/scenes.hpp"
#include "interrupt.hpp"
#include "output/host_progress.hpp"
#include "render.hpp"
#include "report/report.hpp"

namespace {

// "A:B" into two unsigned integers, or false.
bool parse_pair(const std::string& s, char sep, uint64_t& a, uint64_t& b) {
  const auto p = s.find(sep);
  if (p == std::string::npos) return false;
  const char* end = s.data() + s.size();
  auto r1 = std::from_chars(s.data(), s.data() + p, a);
  auto r2 = std::from_chars(s.data() + p + 1, end, b);
  return r1.ec == std::errc() && r1.ptr == s.data() + p && r2.ec == std::errc() && r2.ptr == end && p > 0 &&
         p + 1 < s.size();
}

}  // namespace

int bench_main(int argc, char** argv);
namespace rs {
int animate_main(int argc, char** argv);
namespace fuzz {
int fuzz_main(int argc, char** argv);
}
}

int main(int argc, char** argv) {
  CLI::App app{"rastersim: a cycle-accurate simulator of a fixed-function rasterizer"};
  app.require_subcommand(1);

  rs::RenderOptions opt;
  std::string size, wave_span, wave_cycles, fault_span;
  double stall_in = 0, stall_out = 0;
  auto* render = app.add_subcommand("render", "render a scene or a triangle file with the RTL, the model or both");
  auto* scene_opt =
      render->add_option("--scene", opt.scene, "built-in scene (see `rastersim scenes`) or a scene file (.json)")
          ->default_val("sphere");
  render->add_option("--time", opt.time,
                     "render the scene at this time, in seconds (0.." + std::to_string(int(rs::kSceneTimeMax)) +
                         "; an animated built-in scene or a scene file)")
      ->default_val(0.0)
      ->check(rs::cli::finite_in(0.0, rs::kSceneTimeMax));
  render->add_option("--triangles", opt.triangles, "render this triangle file instead of a scene")
      ->check(CLI::ExistingFile)
      ->excludes(scene_opt);
  render->add_option("--engine", opt.engine, "rtl, model or both (both compares them bit for bit)")
      ->default_val("both")
      ->check(CLI::IsMember({"rtl", "model", "both"}));
  render->add_option("--out", opt.out_dir,
                     "output folder; replaced as a whole by the run's files when the run ends (a folder "
                     "holding other files is refused)")
      ->required();
  render->add_flag("--overwrite", opt.overwrite,
                   "replace the --out folder even if it holds files rastersim did not write (they are deleted)");
  auto* size_opt = render->add_option("--size", size, "viewport WxH, 1..4096 each (default 640x480)");
  render->add_option("--dump-triangles", opt.dump_triangles, "write the clip-space stream the hardware receives");
  render->add_option("--wave", opt.wave.path, "write an FST waveform of the window given below");
  render->add_option("--wave-span", wave_span, "TRI:Y trace the cycles the span interpolator works on triangle TRI at scanline Y (auto: the span at the screen centre)");
  render->add_option("--wave-cycles", wave_cycles, "A:B trace cycles A to B");
  render->add_option("--stall-in", stall_in, "chance per cycle of a gap before the next triangle is offered (0..0.99)")
      ->check(rs::cli::finite_in(0.0, 0.99));
  render->add_option("--stall-out", stall_out, "chance per cycle of back-pressure on the colour write (0..0.99)")
      ->check(rs::cli::finite_in(0.0, 0.99));
  render->add_option("--stall-taps", opt.stalls.tap_stall,
                     "chance per cycle, for each stream between two units, of holding its beat back (0..0.99)")
      ->check(rs::cli::finite_in(0.0, 0.99));
  render->add_option("--stall-seed", opt.stalls.seed, "seed of the random stalls")
      ->check(rs::cli::integer_in(0, UINT32_MAX));
  render->add_option("--freeze-after", opt.stalls.freeze_after,
                     "fault injection: hold the colour write off for good after N cycles of drawing "
                     "(shows the watchdog)")
      ->check(rs::cli::integer_in(0, UINT64_MAX - 1));
  render->add_option("--fault-span", fault_span,
                     "TRI:Y fault injection (with --engine both): flip a bit of the span interpolator's red "
                     "register in the span of triangle TRI at scanline Y (shows the comparison with the model "
                     "failing)");
  render->add_flag("--quiet", opt.quiet, "print nothing but errors");

  std::string print_scene;
  auto* scenes = app.add_subcommand("scenes", "list the built-in scenes, or print one's scene file");
  scenes->add_option("--print", print_scene,
                     "print the scene file of built-in scene NAME (scenes/NAME.json, built in), to copy and edit: "
                     "rastersim scenes --print sphere > my.json");
  // bench, animate and report parse their own options: everything after the
  // subcommand's name goes to them, --help included (so that it lists their
  // options, not an empty set).
  auto* bench = app.add_subcommand("bench", "print performance figures (cycles per frame, simulation speed; see "
                                            "`rastersim bench --help`)");
  auto* animate = app.add_subcommand("animate", "render an animated scene frame by frame (see `rastersim animate --help`)");
  auto* report = app.add_subcommand("report", "write a report: error-vs-runtime (see `rastersim report NAME --help`)");
  auto* fuzz = app.add_subcommand("fuzz", "random streams through the RTL and the model, compared at every stream "
                                         "boundary; failures shrunk (see `rastersim fuzz --help`)");
  for (CLI::App* own : {bench, animate, report, fuzz}) {
    own->allow_extras();
    own->prefix_command();
    own->set_help_flag();
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  if (*scenes) {
    if (scenes->count("--print") > 0) {
      try {
        std::cout << rs::builtin_scene_file(print_scene);
      } catch (const std::invalid_argument& e) {
        std::cerr << "rastersim: error: --print " << print_scene << ": " << e.what() << "\n";
        return 2;
      }
      return 0;
    }
    for (const auto& n : rs::scene_names()) std::cout << n << "  " << rs::scene_description(n) << "\n";
    return 0;
  }
  if (*bench) {
    rs::install_stop_handlers();  // the --json file is staged: a stop must remove it
    try {
      return bench_main(argc, argv);
    } catch (const rs::Interrupted& e) {
      std::cerr << "\nrastersim: stopped by signal " << e.signal << "; no --json written\n";
      rs::die_by_signal(e.signal);
    }
  }
  if (*animate) {
    rs::install_stop_handlers();
    try {
      return rs::animate_main(argc - 1, argv + 1);
    } catch (const rs::Interrupted& e) {
      std::cerr << "rastersim: stopped by signal " << e.signal << "\n";
      rs::die_by_signal(e.signal);
    }
  }
  if (*fuzz) {
    rs::install_stop_handlers();  // a stop publishes what was found so far
    try {
      return rs::fuzz::fuzz_main(argc, argv);
    } catch (const rs::Interrupted& e) {
      std::cerr << "\nrastersim fuzz: stopped by signal " << e.signal << "\n";
      rs::die_by_signal(e.signal);
    } catch (const std::exception& e) {  // a file that cannot be written, memory: nothing is published
      std::cerr << "rastersim fuzz: error: " << e.what() << "\n";
      return 1;
    }
  }
  if (*report) {
    rs::install_stop_handlers();
    try {
      return rs::report::report_main(argc, argv);
    } catch (const rs::Interrupted& e) {
      std::cerr << "\nrastersim: stopped by signal " << e.signal << "; no report written\n";
      rs::die_by_signal(e.signal);
    }
  }

  if (opt.out_dir.empty()) {
    std::cerr << "rastersim: error: --out: empty path; name the output folder\n";
    return 2;
  }

  if (size_opt->count() > 0) {  // given, even as an empty string
    uint64_t w = 0, h = 0;
    if (!parse_pair(size, 'x', w, h) || w < 1 || h < 1 || w > 4096 || h > 4096) {
      std::cerr << "rastersim: error: --size " << size << ": want WxH with each of W, H in 1..4096\n";
      return 2;
    }
    opt.width = int(w);
    opt.height = int(h);
    opt.size_given = true;
  }
  if (wave_span == "auto") {
    opt.wave_span_auto = true;
  } else if (!wave_span.empty()) {
    uint64_t t = 0, y = 0;
    if (!parse_pair(wave_span, ':', t, y)) {
      std::cerr << "rastersim: error: --wave-span " << wave_span << ": want TRI:Y (two unsigned integers) or auto\n";
      return 2;
    }
    opt.wave.span_tri = t;
    opt.wave.span_y = y;
  }
  if (!wave_cycles.empty()) {
    uint64_t a = 0, b = 0;
    if (!parse_pair(wave_cycles, ':', a, b) || a > b) {
      std::cerr << "rastersim: error: --wave-cycles " << wave_cycles << ": want A:B with A <= B\n";
      return 2;
    }
    opt.wave.first = a;
    opt.wave.last = b;
  }
  if (opt.wave.path.empty() != (wave_span.empty() && wave_cycles.empty())) {
    std::cerr << "rastersim: error: --wave FILE goes with --wave-span TRI:Y or --wave-cycles A:B\n";
    return 2;
  }
  if (!opt.wave.path.empty() && opt.engine == "model") {
    std::cerr << "rastersim: error: --wave needs --engine rtl or both\n";
    return 2;
  }
  if (!fault_span.empty()) {
    uint64_t t = 0, y = 0;
    if (!parse_pair(fault_span, ':', t, y)) {
      std::cerr << "rastersim: error: --fault-span " << fault_span << ": want TRI:Y (two unsigned integers)\n";
      return 2;
    }
    if (opt.engine != "both") {
      std::cerr << "rastersim: error: --fault-span needs --engine both (it shows the comparison failing)\n";
      return 2;
    }
    opt.stalls.fault_tri = t;
    opt.stalls.fault_y = y;
  }
  opt.stalls.input_gap = stall_in;
  opt.stalls.output_stall = stall_out;
  rs::install_stop_handlers();
  rs::show_host_progress();  // a long texture synthesis shows how far it is
  try {
    return rs::run_render(opt);
  } catch (const rs::Interrupted& e) {
    std::cerr << "\nrastersim: stopped by " << (e.signal == SIGINT ? "SIGINT" : e.signal == SIGTERM ? "SIGTERM" : "SIGHUP")
              << "; no output written\n";
    rs::die_by_signal(e.signal);
  }
}
