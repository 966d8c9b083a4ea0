// rastersim report stability: named stiff and extreme cases, each through
// the RTL and the model, each against its stated bound.
//
// A case is a clip-space stream (or, for the z-fighting cases, a probe
// sweep) plus the checks that judge it. Every stream case is held to the
// checks every case has (RTL and model identical at every stream boundary;
// coverage exactly the top-left coverage of the snapped triangles; every
// interpolated value within 1 LSB of the exact plane through the snapped
// vertices) and to its own. A later unit adds its stiff cases by appending
// to stability_cases() and, if it needs them, its measures to CaseRun.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "host/clip_stream.hpp"
#include "rs_core.hpp"

namespace rs::report {

// What a stream case's run measured, at the fragment stream (before the
// depth test) and at the frame.
struct CaseRun {
  bool bit_exact = false;       // every stream boundary and the frame, RTL against model
  std::string mismatch;         // the first difference, if any
  CoreCounts counts;            // the model's (the RTL's are the same when bit exact)
  uint64_t cycles = 0;          // RTL cycles of the draw
  Frame frame;                  // the RTL's frame
  // Coverage against the exact top-left coverage of the triangles rs_cull passed.
  uint64_t coverage_missing = 0;  // pixel centres a triangle covers that got no fragment
  uint64_t coverage_extra = 0;    // fragments at centres their triangle does not cover
  uint64_t double_hits = 0;       // pixels with more than one fragment
  uint64_t longest_span = 0;      // pixels
  // Largest |output - exact plane value| in output LSBs, per attribute group
  // (attr_group_e), over every fragment; -1 where the group had no fragment.
  std::vector<double> max_error;
  uint64_t values = 0;            // fragment values checked (fragments x attributes)
  uint64_t saturated = 0;         // values rs_interp clamped to [0, 2^bits - 1]
  uint64_t overflowed = 0;        // triangles refused by the viewport as out of range,
                                  // plus plane registers off the exact value by 2^(ATTR_BITS-2) or more
  // A draw that textures: rs_tex_coord's u, v of each fragment (the model on the
  // fragment's planes out of rs_interp) against the exact quotient of the exact
  // planes of U, V and Q through the snapped vertices, in LSBs of 2^-19, and that
  // error over its bound (w / w_min) 2.2 + 0.6 LSB (docs/texture.md, Precision); -1 without texturing.
  double tex_coord_error = -1.0;
  double tex_coord_rel = -1.0;
  uint64_t tex_values = 0;
  // A draw that shades per pixel: every channel out of rs_shading against the
  // formula in double precision on the fragment's own interpolated inputs
  // (reference/shade_ideal.hpp), in LSBs; toon fragments within 2^-16 of a
  // threshold and Phong ones with |L + V| < 2^-8 are not judged (docs/shading.md).
  double shade_error = 0.0;
  uint64_t shade_over1 = 0, shade_values = 0;
};

// A check's verdict, in words for the report.
struct Verdict {
  std::string measured;
  bool pass = false;
};

struct Check {
  std::string bound;  // what must hold, in words and figures
  std::function<Verdict(const CaseRun&)> judge;
};

struct StabilityCase {
  std::string name;   // the --cases name
  std::string group;  // slivers, eye, range, depth, mesh, colour, ...
  std::string what;   // what the case is
  int width = 64, height = 64;
  std::function<ClipStream(int width, int height)> build;
  std::vector<Check> checks;  // besides the checks every case has
};

// The stream cases, in report order.
std::vector<StabilityCase> stability_cases();

// The checks every stream case is held to besides RTL = model: coverage
// exactly the top-left coverage of the snapped triangles, and every value
// within 1 LSB of the exact plane.
std::vector<Check> common_checks();

// The z-fighting cases: a perspective with front plane fp and back plane bp;
// at each distance s the smallest separation of two face-on planes that the
// 24-bit depth test resolves, measured through RTL and model, next to the
// lecture's formula (SEED section 3): z* = -alpha - beta / z, so one depth
// step of 2 / (2^DEPTH_BITS - 1) in z* spans
//   delta(s) = s^2 (bp - fp) / (fp bp (2^DEPTH_BITS - 1))
// along the view axis; the clip-space input step 2^-CLIP_FRAC_BITS in z
// and w adds q(s) = 2^-CLIP_FRAC_BITS s (bp - fp) / (fp bp).
struct ZfightCase {
  std::string name;
  double ratio = 1e-5;  // fp / bp
  double bp = 1000.0;
};
std::vector<ZfightCase> zfight_cases();
double zfight_formula(double s, double fp, double bp);    // delta(s)
double zfight_input_step(double s, double fp, double bp);  // q(s)

}  // namespace rs::report
