// Scene files: the lecture's scene structure (SEED sections 9 and 10) as
// data. A JSON file maps one to one onto SceneDesc (plain structs, every
// member's default the value a key left out of the file takes);
// instantiate() builds the Scene at a time t from it.
//
// Animation is periodic by construction: every animated value is a function
// of the phase of t in its period, t/T reduced to [0, 1) and rounded to a
// multiple of 2^-32 of a turn, so t and t + T give the same bits.
//
// Angles in the file are in degrees, times in seconds, colours [r, g, b] in
// [0, 1]. docs/files.md ("Scene file keys") lists every key with its default.
#pragma once

#include "host/object.hpp"
#include "host/view_tessellation.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs {

// A file that cannot be a scene: unreadable, bad JSON (with line:column), an
// unknown key, a value of the wrong type or out of range, a texture or mesh
// file that is missing or bad. The message starts with the file's path, then
// the JSON key path (objects[2].geometry.sphere.radius) and what was expected.
struct SceneFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The bounds a scene file's numbers are held to, so that nothing a file
// can say makes a NaN or an infinity on the way to the hardware (docs/files.md,
// "Scene file keys", states them): coordinates, offsets and motion amplitudes
// within +-kSceneCoordMax; lengths (radii, sizes, scales, fp and bp, the
// up and axis vectors) in [kSceneLengthMin, kSceneCoordMax]; angles and
// phases within +-kSceneAngleMax degrees; periods 0 (none) or in
// [kScenePeriodMin, kSceneTimeMax] seconds; times in [0, kSceneTimeMax].
inline constexpr double kSceneCoordMax = 1e6;
inline constexpr double kSceneLengthMin = 1e-6;
inline constexpr double kSceneAngleMax = 1e6;
inline constexpr double kScenePeriodMin = 1e-3;
inline constexpr double kSceneTimeMax = 1e6;

struct CameraDesc {
  glm::dvec3 eye{0.0, 0.0, 4.0};
  glm::dvec3 lookat{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  // The field of view, one of three kinds (the file's keys "fov",
  // "fov_smaller_side", "fit"): Vertical, `fov` degrees in (0, 180)
  // vertically; SmallerSide, `fov` degrees across the screen's smaller side
  // (vertical fov = 2 atan(tan(fov / 2) / min(1, aspect))); Fit, the fov at
  // which every vertex of the scene lies in the central `fov` fraction, in
  // (0, 1], of the screen in x and y (fitting_fov).
  enum class Fov { Vertical, SmallerSide, Fit };
  Fov fov_kind = Fov::Vertical;
  double fov = 60.0;
  double fp = 1.0;    // > 0
  double bp = 20.0;   // > fp
  bool operator==(const CameraDesc&) const = default;
};

struct LightDesc {
  glm::dvec3 La{0.1, 0.1, 0.1};
  glm::dvec3 Le{1.0, 1.0, 1.0};
  glm::dvec4 position{5.0, 5.0, 5.0, 1.0};  // w = 0: a direction towards the light
  bool operator==(const LightDesc&) const = default;
};

struct CheckerDesc {
  int log2_w = 6, log2_h = 6;  // 0 .. TEX_LOG2_MAX
  int cell = 8;                // >= 1
  glm::dvec3 c0{1.0, 1.0, 1.0}, c1{0.0, 0.0, 0.0};
  bool operator==(const CheckerDesc&) const = default;
};

struct GrayScottDesc {
  int log2_size = 7;             // 1 .. TEX_LOG2_MAX
  std::string preset = "spots";  // spots | stripes | maze; feed and kill, if given, replace the preset's
  std::optional<double> feed, kill;
  int steps = 4000;  // >= 0
  uint64_t seed = 1;
  glm::dvec3 c0{0.9, 0.8, 0.6}, c1{0.2, 0.1, 0.05};
  bool operator==(const GrayScottDesc&) const = default;
};

struct TextureDesc {
  enum class Kind { Checker, File, GrayScott };
  Kind kind = Kind::Checker;
  CheckerDesc checker;
  std::string file;  // relative to the scene file's folder (or absolute)
  GrayScottDesc gray_scott;
  bool operator==(const TextureDesc&) const = default;
};

struct SphereDesc {
  glm::dvec3 center{0.0};
  double radius = 1.0;  // > 0
  bool operator==(const SphereDesc&) const = default;
};
struct TorusDesc {
  double R = 1.0, r = 0.35;  // > 0
  bool operator==(const TorusDesc&) const = default;
};
struct EllipsoidDesc {
  glm::dvec3 center{0.0};
  glm::dvec3 radii{1.0, 1.0, 1.0};  // each > 0
  bool operator==(const EllipsoidDesc&) const = default;
};
struct FlagDesc {
  double W = 1.0, H = 0.7, D = 0.1, K = 3.0;  // W, H > 0
  double phase = 0.0;                          // degrees
  bool operator==(const FlagDesc&) const = default;
};
// A bezier_sweep whose control points lie on a height field: each point's y,
// after its motion, becomes the field's height h(x, z) plus `lift`.
struct OnGroundDesc {
  int object = 0;  // an earlier object, a height_field
  double lift = 0.0;
  bool operator==(const OnGroundDesc&) const = default;
};
struct BezierSweepDesc {
  std::array<glm::dvec3, 4> control{glm::dvec3(-1.5, 0.0, 0.0), glm::dvec3(-0.5, 0.0, 1.2),
                                    glm::dvec3(0.5, 0.0, -1.2), glm::dvec3(1.5, 0.0, 0.0)};
  std::array<double, 4> radius_n{0.10, 0.16, 0.16, 0.13};  // each > 0
  std::array<double, 4> radius_b{0.14, 0.22, 0.22, 0.18};  // each > 0
  glm::dvec3 up{0.0, 1.0, 0.0};
  std::optional<OnGroundDesc> on_ground;  // absent: the points as given
  bool operator==(const BezierSweepDesc&) const = default;
};
struct HeightFieldDesc {
  glm::dvec2 origin{-4.0, -4.0};
  glm::dvec2 size{8.0, 8.0};  // each > 0
  double amplitude = 0.25;    // >= 0
  double wavelength = 3.0;    // > 0
  int waves = 5;              // >= 0
  uint64_t seed = 1;
  bool operator==(const HeightFieldDesc&) const = default;
};
struct MeshDesc {
  std::string file;  // an OBJ file, relative to the scene file's folder; required
  bool operator==(const MeshDesc&) const = default;
};

struct GeometryDesc {
  enum class Kind { Sphere, Torus, Ellipsoid, Flag, BezierSweep, HeightField, Mesh };
  Kind kind = Kind::Sphere;
  SphereDesc sphere;
  TorusDesc torus;
  EllipsoidDesc ellipsoid;
  FlagDesc flag;
  BezierSweepDesc bezier_sweep;
  HeightFieldDesc height_field;
  MeshDesc mesh;
  bool operator==(const GeometryDesc&) const = default;
};
// The tessellation a surface takes when the file gives none (its class's default).
std::array<int, 2> default_tessellation(GeometryDesc::Kind kind);

struct TransformDesc {
  glm::dvec3 scale{1.0, 1.0, 1.0};
  glm::dvec3 position{0.0};
  glm::dvec3 axis{0.0, 0.0, 1.0};  // not zero
  double angle = 0.0;              // degrees
  bool operator==(const TransformDesc&) const = default;
};

struct MaterialDesc {
  glm::dvec3 kd{0.8, 0.8, 0.8}, ks{0.5, 0.5, 0.5}, ka{0.2, 0.2, 0.2};
  double shine = 30.0;  // >= 0
  double alpha = 1.0;   // [0, 1]
  bool operator==(const MaterialDesc&) const = default;
};

struct ObjectTextureDesc {
  int index = 0;  // into SceneDesc::textures
  fmt::tex_combine_e combine = fmt::tex_combine_e::TexModulate;  // replace | modulate
  fmt::tex_filter_e filter = fmt::tex_filter_e::TexTrilinear;
  fmt::tex_wrap_e wrap_u = fmt::tex_wrap_e::WrapRepeat, wrap_v = fmt::tex_wrap_e::WrapRepeat;
  glm::dvec2 uv_scale{1.0, 1.0};
  bool affine = false;  // no perspective correction (TexDraw::affine)
  bool operator==(const ObjectTextureDesc&) const = default;
};

// One control point's closed path: p(t) = c + a cos(2π t / period + phase) + b sin(...),
// c the control point; phase in degrees, period > 0.
struct ControlMotion {
  glm::dvec3 a{0.0}, b{0.0};
  double period = 1.0;
  double phase = 0.0;
  bool operator==(const ControlMotion&) const = default;
};

struct AnimationDesc {
  double spin_period = 0.0;  // seconds per turn about the transform's axis; 0: none (>= 0)
  double wave_period = 0.0;  // a flag's phase advances 360° per period; 0: none (>= 0)
  // A bezier_sweep's control points' paths: empty (none) or one per point.
  std::vector<ControlMotion> control_motion;
  bool operator==(const AnimationDesc&) const = default;
};

enum class CullDesc { Scene, None, Back, Front };

// An object that follows the end (u = 1) of an earlier bezier_sweep: its
// position is the spine's point B(1) plus offset[0] along the horizontal
// tangent fwd = normalize(T.x, 0, T.z), offset[1] along world up and
// offset[2] along side = (-fwd.z, 0, fwd.x), plus the transform's position;
// with `turn` it is rotated about y (by the transform's angle plus the yaw
// atan2(-fwd.z, fwd.x)) so that its +x points along fwd.
struct AttachDesc {
  int object = 0;  // an earlier object, a bezier_sweep
  glm::dvec3 offset{0.0};
  bool turn = false;
  bool operator==(const AttachDesc&) const = default;
};

struct ObjectDesc {
  GeometryDesc geometry;
  std::array<int, 2> tessellation{16, 8};  // [N, M], each >= 1 (not for a mesh)
  // "tessellation": "auto": N x M chosen per frame from the surface's
  // projected size (view_tessellation with SceneDesc::auto_tessellation);
  // `tessellation` is then the class's default, unused.
  bool tessellation_auto = false;
  TransformDesc transform;
  MaterialDesc material;
  std::optional<ObjectTextureDesc> texture;  // absent: untextured
  fmt::shade_mode_e shading = fmt::shade_mode_e::ShadeGouraud;
  enum class Blend { Off, Alpha, Add };
  Blend blend = Blend::Off;
  bool depth_write = true;
  CullDesc cull = CullDesc::Scene;  // scene: the scene's cull_back
  AnimationDesc animation;
  std::optional<AttachDesc> attach;  // absent: placed by the transform alone
  bool operator==(const ObjectDesc&) const = default;
};

struct SceneDesc {
  CameraDesc camera;
  LightDesc light;
  std::vector<TextureDesc> textures;
  std::vector<ObjectDesc> objects;
  bool cull_back = true;
  bool leave_out_unseen = false;
  std::vector<std::string> attrs = gouraud_attrs();
  // The target of the objects whose tessellation is "auto".
  ViewTessellation auto_tessellation;
  // Where relative texture and mesh paths start (the loaded file's folder;
  // empty: the working directory). Not part of the file, nor of ==.
  std::string base_dir;
  bool operator==(const SceneDesc& o) const {
    return camera == o.camera && light == o.light && textures == o.textures && objects == o.objects &&
           cull_back == o.cull_back && leave_out_unseen == o.leave_out_unseen && attrs == o.attrs &&
           auto_tessellation == o.auto_tessellation;
  }
};

// The scene at time t (seconds) for a width x height viewport (the camera's
// aspect ratio width / height). Textures and meshes are read here; their
// errors throw SceneFileError naming the key path (and the scene file, if
// `origin` names it).
Scene instantiate(const SceneDesc& desc, double t, int width, int height, const std::string& origin = "");

// Reads and checks a scene file; relative paths in it are taken from its
// folder (base_dir), and the texture and mesh files must exist.
SceneDesc load_scene_file(const std::string& path);
// The same from the file's text; `origin` names it in messages, base_dir
// is where its relative paths start.
SceneDesc parse_scene_file(const std::string& text, const std::string& origin, const std::string& base_dir = "");
// The desc as JSON text (every key written) and as a file: load(write(d)) == d.
std::string scene_file_text(const SceneDesc& desc);
void write_scene_file(const std::string& path, const SceneDesc& desc);

// Whether a --scene value names a scene file (ends in .json or names an existing file).
bool is_scene_file_name(const std::string& name);

// The phase of t in a period T > 0 in turns: t/T reduced to [0, 1), rounded to
// a multiple of 2^-32 (so that t and t + T give the same value).
double periodic_turns(double t, double period);

}  // namespace rs
