// Named scenes the host stage can send down the pipeline.
#pragma once

#include "host/clip_stream.hpp"
#include "host/object.hpp"
#include "host/scene_file.hpp"

#include <string>
#include <vector>

namespace rs {

// Names of all scenes; the first one ("sphere") is the default.
std::vector<std::string> scene_names();
std::string default_scene_name();

// One-line description of a scene. Throws std::invalid_argument for an
// unknown name (the message lists the valid ones).
std::string scene_description(const std::string& name);

// The clip-space triangle stream of a scene for a width × height viewport,
// at time t seconds (an animated scene, snakes or flag, moves with t; the
// others are the same at every t). A scene of one tessellated surface takes
// a level: "sphere:256x128".
// Throws std::invalid_argument for an unknown name (listing the valid ones),
// a bad or unsupported tessellation level, one that makes more triangles than
// a stream may hold (kMaxStreamTriangles), a viewport side outside 1..4096,
// or a time outside [0, kSceneTimeMax].
ClipStream build_scene(const std::string& name, int width, int height, double t = 0.0);
// Whether a built-in scene moves (its stream depends on the time), its
// period in seconds (0: not animated) and its stream at time t seconds.
double scene_period(const std::string& name);
ClipStream build_scene_at(const std::string& name, int width, int height, double t);

// The built-in scene files: scenes/NAME.json of the source tree, embedded in
// the program at build time (sorted by name), and a file's text. Throws
// std::invalid_argument for a name without a file (fill, fan and subpixel
// are clip-space streams generated in code).
std::vector<std::string> builtin_scene_file_names();
std::string builtin_scene_file(const std::string& name);
// That file read (parse_scene_file, named scenes/NAME.json in messages).
SceneDesc builtin_scene_desc(const std::string& name);

// The camera-based scenes as objects, for tests and tools that need the
// world-space setup (build_scene renders these). Each is its scene file
// (builtin_scene_file) instantiated, with the parameters applied: N x M
// (0 x 0: the file's) to every tessellated object, the filter and affine to
// every textured object, the time t.
Scene sphere_scene(int width, int height, int N = 0, int M = 0);
Scene mesh_scene(int width, int height);
// The eye inside and beside objects: vertices behind the eye, triangles
// across every clipping plane (the clipper's workout).
Scene clip_stress_scene(int width, int height);
// Two nearly coplanar ground planes with fp/bp = 1e-5: z-fighting far away.
Scene zfight_scene(int width, int height);
// The lecture's textured sphere: sphere_scene with a checkerboard, modulated.
Scene textured_scene(int width, int height, int N = 0, int M = 0);
// A checkerboard ground plane to the horizon (minification), with the given filter.
Scene mipmap_plane_scene(int width, int height, fmt::tex_filter_e filter = fmt::tex_filter_e::TexTrilinear,
                         bool affine = false);
// The lecture's transparency: two opaque spheres before an opaque backdrop,
// then three half-transparent panes over each sphere, blended with SRC_ALPHA,
// ONE_MINUS_SRC_ALPHA, without depth writes: over the left sphere back to
// front (right), over the right one front to back (wrong: order matters).
Scene transparency_scene(int width, int height);
// The lecture's point that Gouraud shading misses highlights: the same 16 x 8
// sphere twice, side by side, lit per vertex (left) and per pixel (right).
Scene phong_vs_gouraud_scene(int width, int height, int N = 0, int M = 0);
// Toon shading (NPR): a torus and a sphere, two tones and a black outline.
Scene npr_scene(int width, int height);
// The lecture's homework (SEED section 10) at time t seconds: three snakes
// on procedural sand, bodies Bezier sweeps with elliptic profiles, heads and
// eyes ellipsoids, each body textured with its own Gray-Scott pattern and
// shaded per pixel (textured diffuse, white Blinn-Phong specular); every
// spine control point moves on a closed curve with its own period, so the
// bodies writhe and the scene repeats after kSnakesPeriod seconds.
inline constexpr double kSnakesPeriod = 12.0;
Scene snakes_scene(int width, int height, double t = 0.0);
// The lecture's waving flag (SEED section 2) at time t: 60 x 40, its phase a
// turn every kFlagPeriod seconds, textured and lit per pixel.
inline constexpr double kFlagPeriod = 2.0;
Scene flag_scene(int width, int height, double t = 0.0);

}  // namespace rs
