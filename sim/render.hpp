// The `rastersim render` job: a scene or a triangle file through the model,
// the RTL or both, compared stage by stage and frame by frame, with every
// output written all or nothing.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core_sim.hpp"
#include "host/clip_stream.hpp"

namespace rs {

struct RenderOptions {
  std::string scene = "sphere";
  std::string triangles;          // --triangles FILE instead of a scene
  double time = 0.0;             // --time T: a scene file at T seconds
  std::string engine = "both";    // rtl | model | both
  std::string out_dir;
  bool overwrite = false;         // --overwrite: replace an --out folder that holds other files too
  int width = 640, height = 480;
  bool size_given = false;
  std::string dump_triangles;     // --dump-triangles FILE
  WaveWindow wave;                // --wave FILE with --wave-span / --wave-cycles
  bool wave_span_auto = false;    // --wave-span auto: the span at the centre of the screen
  StallPlan stalls;               // --stall-in P --stall-out P
  bool quiet = false;
};

// What the host left out of a stream (stats.json's "left_out"): objects
// wholly outside the view and their triangles, never sent; textures no draw
// uses and their texels (of those made: a scene file's texture no object
// names is not even made), never loaded, each texel and each descriptor a
// clock of the texture load saved (texture_load_cycles_saved, exact: the
// load comes before the draw). What the triangles left out would have cost
// depends on what else the pipeline does meanwhile: `rastersim report
// cycles` measures it with a run that sends them.
nlohmann::json left_out_json(const ClipStream& s);

// Runs the job; returns the process exit code (0 ok, 1 bad input, 3 RTL and model differ, 4 watchdog,
// 5 an RTL assertion fired).
// A stop signal (see interrupt.hpp) throws Interrupted after the outputs are removed.
int run_render(const RenderOptions& opt);

}  // namespace rs
