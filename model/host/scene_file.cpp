#include "host/scene_file.hpp"

#include "host/bezier_sweep.hpp"
#include "host/height_field.hpp"
#include "host/input_file.hpp"
#include "host/polygon_mesh.hpp"
#include "host/reaction_diffusion.hpp"
#include "host/stop.hpp"
#include "host/texture.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>

namespace rs {

namespace {

using json = nlohmann::json;
constexpr double kPi = std::numbers::pi;

// ---- Words of the file's enumerations, in the order of their values.
constexpr const char* kGeometryWords[] = {"sphere", "torus", "ellipsoid", "flag", "bezier_sweep", "height_field",
                                          "mesh"};
constexpr const char* kTextureWords[] = {"checker", "file", "gray_scott"};
constexpr const char* kCombineWords[] = {"off", "replace", "modulate"};  // tex_combine_e ("off" not accepted)
constexpr const char* kFilterWords[] = {"nearest", "bilinear", "nearest_mip_nearest", "bilinear_mip_nearest",
                                        "trilinear"};
constexpr const char* kWrapWords[] = {"repeat", "clamp", "mirror"};
constexpr const char* kShadeWords[] = {"gouraud", "phong", "toon"};
constexpr const char* kBlendWords[] = {"off", "alpha", "add"};
constexpr const char* kCullWords[] = {"scene", "none", "back", "front"};
constexpr const char* kPresetWords[] = {"spots", "stripes", "maze"};

template <std::size_t N>
std::string word_list(const char* const (&words)[N], std::size_t first = 0) {
  std::string s;
  for (std::size_t k = first; k < N; ++k) s += (k > first ? ", " : "") + std::string(words[k]);
  return s;
}

std::string a_type(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array of " + std::to_string(j.size());
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_float: return "the number " + j.dump();
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "the integer " + j.dump();
    default: return j.type_name();
  }
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string at(const std::string& path, std::size_t k) { return path + "[" + std::to_string(k) + "]"; }

std::string resolve(const std::string& base, const std::string& file) {
  const std::filesystem::path p(file);
  if (base.empty() || p.is_absolute()) return file;
  return (std::filesystem::path(base) / p).string();
}

// The bounds of scene_file.hpp: each returns "" for a value inside, else
// what the value is past (appended to the key's message).
using Bound = std::function<std::string(double)>;
std::string num_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
const Bound coordinate_bound = [](double v) -> std::string {
  return std::fabs(v) <= kSceneCoordMax ? ""
                                        : "a scene file's numbers lie within +-" + num_text(kSceneCoordMax) +
                                              " (farther, single precision overflows on the way to the hardware)";
};
const Bound length_bound = [](double v) -> std::string {
  return std::fabs(v) >= kSceneLengthMin && std::fabs(v) <= kSceneCoordMax
             ? ""
             : "a scene file's lengths lie in [" + num_text(kSceneLengthMin) + ", " + num_text(kSceneCoordMax) + "]";
};
const Bound period_bound = [](double v) -> std::string {
  return v == 0.0 || (v >= kScenePeriodMin && v <= kSceneTimeMax)
             ? ""
             : "a scene file's periods are 0 (none) or in [" + num_text(kScenePeriodMin) + ", " +
                   num_text(kSceneTimeMax) + "] seconds";
};

// Reads one JSON document, every error naming the file and the key path.
struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw SceneFileError(file + ": " + (path.empty() ? std::string("(top level)") : path) + ": " + what);
  }

  // An object whose keys are all among `keys`.
  void object(const json& j, const std::string& path, std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail(path, "expected an object, got " + a_type(j));
    for (const auto& [k, v] : j.items()) {
      if (std::none_of(keys.begin(), keys.end(), [&key = k](const char* a) { return key == a; })) {
        std::string list;
        for (const char* a : keys) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(path, "unknown key \"" + k + "\" (accepted: " + list + ")");
      }
    }
  }
  const json& required(const json& j, const std::string& path, const char* key) const {
    auto it = j.find(key);
    if (it == j.end()) fail(path, std::string("missing required key \"") + key + "\"");
    return *it;
  }
  // Calls f(value, path) if the key is there.
  template <class F>
  void optional(const json& j, const std::string& path, const char* key, F&& f) const {
    auto it = j.find(key);
    if (it != j.end()) f(*it, join(path, key));
  }

  // A number passing `ok` (described by `range`), then held to `bound`
  // (bound_note: empty, or why the value is past what a scene file takes).
  double number(const json& j, const std::string& path, const char* range = nullptr,
                const std::function<bool(double)>& ok = {}, const Bound& bound = coordinate_bound) const {
    const std::string expected = std::string("a number") + (range ? std::string(" ") + range : "");
    if (!j.is_number()) fail(path, "expected " + expected + ", got " + a_type(j));
    const double v = j.get<double>();
    if (!std::isfinite(v) || (ok && !ok(v))) fail(path, "expected " + expected + ", got " + j.dump());
    if (const std::string note = bound(v); !note.empty()) fail(path, "expected " + expected + ", got " + j.dump() + ": " + note);
    return v;
  }
  int integer(const json& j, const std::string& path, int lo, int hi) const {
    const std::string expected = "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
    if (!j.is_number_integer()) fail(path, "expected " + expected + ", got " + a_type(j));
    const bool in_range = j.is_number_unsigned()
                              ? j.get<uint64_t>() <= uint64_t(hi) && int64_t(j.get<uint64_t>()) >= lo
                              : j.get<int64_t>() >= lo && j.get<int64_t>() <= hi;
    if (!in_range)
      fail(path, "expected " + expected + ", got " + j.dump());
    return int(j.get<int64_t>());
  }
  uint64_t unsigned_integer(const json& j, const std::string& path) const {
    if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<int64_t>() >= 0))
      fail(path, "expected an integer >= 0, got " + a_type(j));
    return j.get<uint64_t>();
  }
  bool boolean(const json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false, got " + a_type(j));
    return j.get<bool>();
  }
  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + a_type(j));
    return j.get<std::string>();
  }
  template <std::size_t N>
  int word(const json& j, const std::string& path, const char* const (&words)[N], std::size_t first = 0) const {
    const std::string expected = "one of " + word_list(words, first);
    if (!j.is_string()) fail(path, "expected a string, " + expected + ", got " + a_type(j));
    const std::string s = j.get<std::string>();
    for (std::size_t k = first; k < N; ++k)
      if (s == words[k]) return int(k);
    fail(path, "expected " + expected + ", got \"" + s + "\"");
  }
  // An array of n numbers, each passing `ok` (described by `what`).
  template <int N>
  glm::vec<N, double> vec(const json& j, const std::string& path, const char* what = "numbers",
                          const std::function<bool(double)>& ok = {}, const Bound& bound = coordinate_bound) const {
    const std::string expected = "an array of " + std::to_string(N) + " " + what;
    if (!j.is_array() || j.size() != std::size_t(N) ||
        std::any_of(j.begin(), j.end(), [](const json& e) { return !e.is_number(); }))
      fail(path, "expected " + expected + ", got " + a_type(j));
    glm::vec<N, double> v;
    for (int k = 0; k < N; ++k) {
      v[k] = j[std::size_t(k)].get<double>();
      if (!std::isfinite(v[k]) || (ok && !ok(v[k]))) fail(path, "expected " + expected + ", got " + j.dump());
      if (const std::string note = bound(v[k]); !note.empty())
        fail(at(path, std::size_t(k)), "expected " + expected + ", got " + j[std::size_t(k)].dump() + ": " + note);
    }
    return v;
  }
  // A direction of 3 numbers whose length lies in [kSceneLengthMin, kSceneCoordMax].
  glm::dvec3 direction(const json& j, const std::string& path) const {
    const glm::dvec3 v = vec<3>(j, path);
    if (v == glm::dvec3(0.0)) fail(path, "expected a vector other than [0, 0, 0]");
    if (glm::length(v) < kSceneLengthMin)
      fail(path, "expected a vector of length at least " + num_text(kSceneLengthMin) + ", got " + j.dump());
    return v;
  }
  glm::dvec3 colour(const json& j, const std::string& path) const {
    return vec<3>(j, path, "numbers in [0, 1] (a colour [r, g, b])", [](double c) { return c >= 0.0 && c <= 1.0; });
  }
};

std::string vec_text(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}).dump(); }

const auto positive = [](double v) { return v > 0.0; };
const auto non_negative = [](double v) { return v >= 0.0; };

void read_camera(const Reader& r, const json& j, const std::string& p, CameraDesc& c) {
  r.object(j, p, {"eye", "lookat", "up", "fov", "fov_smaller_side", "fit", "fp", "bp"});
  r.optional(j, p, "eye", [&](const json& v, const std::string& q) { c.eye = r.vec<3>(v, q); });
  r.optional(j, p, "lookat", [&](const json& v, const std::string& q) { c.lookat = r.vec<3>(v, q); });
  r.optional(j, p, "up", [&](const json& v, const std::string& q) { c.up = r.direction(v, q); });
  const char* fov_keys[] = {"fov", "fov_smaller_side", "fit"};
  const char* given = nullptr;
  for (const char* k : fov_keys) {
    if (!j.contains(k)) continue;
    if (given) r.fail(join(p, k), std::string("expected one of fov, fov_smaller_side, fit, got both \"") + given + "\" and \"" + k + "\"");
    given = k;
  }
  const auto degrees = [](double d) { return d > 0.0 && d < 180.0; };
  // Nearer 0 or 180 than this the single-precision tangent of the half angle is 0 or turns negative.
  const Bound fov_bound = [](double d) -> std::string {
    return d >= 1e-3 && d <= 180.0 - 1e-3 ? "" : "a field of view lies in [0.001, 179.999] degrees";
  };
  r.optional(j, p, "fov", [&](const json& v, const std::string& q) { c.fov = r.number(v, q, "in (0, 180) (degrees)", degrees, fov_bound); });
  r.optional(j, p, "fov_smaller_side", [&](const json& v, const std::string& q) {
    c.fov_kind = CameraDesc::Fov::SmallerSide;
    c.fov = r.number(v, q, "in (0, 180) (degrees across the screen's smaller side)", degrees, fov_bound);
  });
  r.optional(j, p, "fit", [&](const json& v, const std::string& q) {
    c.fov_kind = CameraDesc::Fov::Fit;
    c.fov = r.number(v, q, "in (0, 1] (the fraction of the screen the scene fills)", [](double m) { return m > 0.0 && m <= 1.0; },
                     [](double m) -> std::string { return m >= 1e-3 ? "" : "the smallest fraction is 0.001"; });
  });
  r.optional(j, p, "fp", [&](const json& v, const std::string& q) { c.fp = r.number(v, q, "> 0", positive, length_bound); });
  r.optional(j, p, "bp", [&](const json& v, const std::string& q) {
    const std::string range = "> fp (" + json(c.fp).dump() + ")";
    c.bp = r.number(v, q, range.c_str(), [&](double d) { return d > c.fp; }, length_bound);
  });
  if (!(c.bp > c.fp)) r.fail(join(p, "bp"), "expected a number > fp (" + json(c.fp).dump() + "), got " + json(c.bp).dump());
  // The camera is made in single precision (Camera): what differs only in
  // double would divide by zero there.
  if (float(c.bp) <= float(c.fp))
    r.fail(join(p, "bp"), "expected a number > fp (" + json(c.fp).dump() + "), got " + json(c.bp).dump() +
                              ", equal to fp in single precision");
  if (c.eye == c.lookat) r.fail(join(p, "lookat"), "expected a point other than the eye");
  const glm::dvec3 eye(glm::vec3(c.eye)), lookat(glm::vec3(c.lookat)), up(glm::vec3(c.up));
  if (eye == lookat)
    r.fail(join(p, "lookat"), "expected a point other than the eye " + vec_text(c.eye) + ", got " + vec_text(c.lookat) +
                                  ", the same point in single precision");
  // up x (eye - lookat) must not vanish: the camera's x axis is its direction.
  // Within 0.001 degrees of the view direction (or of its opposite) it is
  // mostly rounding error.
  const glm::dvec3 w = eye - lookat;
  const double sine = glm::length(glm::cross(up, w)) / (glm::length(up) * glm::length(w));
  if (!(sine >= std::sin(1e-3 / 180.0 * kPi)))
    r.fail(join(p, "up"), "expected a vector not parallel to the view direction (lookat - eye = " + vec_text(c.lookat - c.eye) +
                              "), got " + vec_text(c.up) + (j.contains("up") ? "" : " (the default)"));
}

void read_light(const Reader& r, const json& j, const std::string& p, LightDesc& l) {
  r.object(j, p, {"La", "Le", "position"});
  r.optional(j, p, "La", [&](const json& v, const std::string& q) { l.La = r.colour(v, q); });
  r.optional(j, p, "Le", [&](const json& v, const std::string& q) { l.Le = r.colour(v, q); });
  r.optional(j, p, "position", [&](const json& v, const std::string& q) { l.position = r.vec<4>(v, q); });
  if (l.position.w == 0.0 && glm::dvec3(l.position) == glm::dvec3(0.0))
    r.fail(join(p, "position"), "expected a point (w != 0) or a direction other than [0, 0, 0] (w = 0), got [0, 0, 0, 0]");
}

// Exactly one key, one of `words`: its index.
template <std::size_t N>
int one_kind(const Reader& r, const json& j, const std::string& p, const char* const (&words)[N], const char* what) {
  if (!j.is_object() || j.size() != 1)
    r.fail(p, std::string("expected an object with one key naming the ") + what + " (" + word_list(words) +
                  "), got " + (j.is_object() ? "an object of " + std::to_string(j.size()) + " keys" : a_type(j)));
  const std::string k = j.begin().key();
  for (std::size_t i = 0; i < N; ++i)
    if (k == words[i]) return int(i);
  r.fail(p, "unknown key \"" + k + "\" (accepted: " + word_list(words) + ")");
}

void check_file(const Reader& r, const std::string& base, const std::string& file, const std::string& q) {
  const std::string full = resolve(base, file);
  std::error_code ec;
  if (!std::filesystem::exists(full, ec)) r.fail(q, "no such file \"" + file + "\" (looked for " + full + ")");
  // A device, FIFO, socket or folder is refused as such, before anything opens it.
  try {
    check_input_file(full, InputLimits{"file", UINT64_MAX});
  } catch (const InputFileError& e) {
    r.fail(q, e.what());
  }
}

void read_texture(const Reader& r, const json& j, const std::string& p, const std::string& base, TextureDesc& t) {
  t.kind = TextureDesc::Kind(one_kind(r, j, p, kTextureWords, "texture's kind"));
  const std::string q = join(p, kTextureWords[int(t.kind)]);
  const json& v = j.begin().value();
  const int max = int(fmt::TEX_LOG2_MAX);
  switch (t.kind) {
    case TextureDesc::Kind::Checker: {
      CheckerDesc& c = t.checker;
      r.object(v, q, {"log2_w", "log2_h", "cell", "c0", "c1"});
      r.optional(v, q, "log2_w", [&](const json& x, const std::string& k) { c.log2_w = r.integer(x, k, 0, max); });
      r.optional(v, q, "log2_h", [&](const json& x, const std::string& k) { c.log2_h = r.integer(x, k, 0, max); });
      r.optional(v, q, "cell", [&](const json& x, const std::string& k) { c.cell = r.integer(x, k, 1, 1 << max); });
      r.optional(v, q, "c0", [&](const json& x, const std::string& k) { c.c0 = r.colour(x, k); });
      r.optional(v, q, "c1", [&](const json& x, const std::string& k) { c.c1 = r.colour(x, k); });
      break;
    }
    case TextureDesc::Kind::File:
      t.file = r.string(v, q);
      check_file(r, base, t.file, q);
      break;
    case TextureDesc::Kind::GrayScott: {
      GrayScottDesc& g = t.gray_scott;
      r.object(v, q, {"log2_size", "preset", "feed", "kill", "steps", "seed", "c0", "c1"});
      r.optional(v, q, "log2_size", [&](const json& x, const std::string& k) { g.log2_size = r.integer(x, k, 1, max); });
      r.optional(v, q, "preset", [&](const json& x, const std::string& k) { g.preset = kPresetWords[r.word(x, k, kPresetWords)]; });
      r.optional(v, q, "feed", [&](const json& x, const std::string& k) { g.feed = r.number(x, k, "in [0, 1]", [](double f) { return f >= 0 && f <= 1; }); });
      r.optional(v, q, "kill", [&](const json& x, const std::string& k) { g.kill = r.number(x, k, "in [0, 1]", [](double f) { return f >= 0 && f <= 1; }); });
      r.optional(v, q, "steps", [&](const json& x, const std::string& k) { g.steps = r.integer(x, k, 0, 1000000); });
      r.optional(v, q, "seed", [&](const json& x, const std::string& k) { g.seed = r.unsigned_integer(x, k); });
      r.optional(v, q, "c0", [&](const json& x, const std::string& k) { g.c0 = r.colour(x, k); });
      r.optional(v, q, "c1", [&](const json& x, const std::string& k) { g.c1 = r.colour(x, k); });
      break;
    }
  }
}

// An object's index in a reference to another object (clamped into int).
int object_index(const Reader& r, const json& j, const std::string& q, GeometryDesc::Kind kind) {
  if (!j.is_number_integer())
    r.fail(q, std::string("expected the index of an earlier ") + kGeometryWords[int(kind)] + " object, got " + a_type(j));
  if (j.is_number_unsigned()) return int(std::min<uint64_t>(j.get<uint64_t>(), uint64_t(std::numeric_limits<int>::max())));
  return int(std::clamp<int64_t>(j.get<int64_t>(), std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

void read_geometry(const Reader& r, const json& j, const std::string& p, const std::string& base, GeometryDesc& g) {
  g.kind = GeometryDesc::Kind(one_kind(r, j, p, kGeometryWords, "surface"));
  const std::string q = join(p, kGeometryWords[int(g.kind)]);
  const json& v = j.begin().value();
  auto pos3 = [&](const char* key, glm::dvec3& out) {
    r.optional(v, q, key, [&](const json& x, const std::string& k) {
      out = r.vec<3>(x, k, "numbers > 0", positive, length_bound);
    });
  };
  auto num = [&](const char* key, double& out, const char* range = nullptr, std::function<bool(double)> ok = {}) {
    r.optional(v, q, key, [&](const json& x, const std::string& k) { out = r.number(x, k, range, ok); });
  };
  auto length = [&](const char* key, double& out) {
    r.optional(v, q, key, [&](const json& x, const std::string& k) { out = r.number(x, k, "> 0", positive, length_bound); });
  };
  auto point = [&](const char* key, glm::dvec3& out) {
    r.optional(v, q, key, [&](const json& x, const std::string& k) { out = r.vec<3>(x, k); });
  };
  using K = GeometryDesc::Kind;
  switch (g.kind) {
    case K::Sphere:
      r.object(v, q, {"center", "radius"});
      point("center", g.sphere.center);
      length("radius", g.sphere.radius);
      break;
    case K::Torus:
      r.object(v, q, {"R", "r"});
      length("R", g.torus.R);
      length("r", g.torus.r);
      break;
    case K::Ellipsoid:
      r.object(v, q, {"center", "radii"});
      point("center", g.ellipsoid.center);
      pos3("radii", g.ellipsoid.radii);
      break;
    case K::Flag:
      r.object(v, q, {"W", "H", "D", "K", "phase"});
      length("W", g.flag.W);
      length("H", g.flag.H);
      num("D", g.flag.D);
      num("K", g.flag.K);
      num("phase", g.flag.phase);
      break;
    case K::BezierSweep: {
      BezierSweepDesc& b = g.bezier_sweep;
      r.object(v, q, {"control", "radius_n", "radius_b", "up", "on_ground"});
      r.optional(v, q, "control", [&](const json& x, const std::string& k) {
        if (!x.is_array() || x.size() != 4) r.fail(k, "expected an array of 4 points, got " + a_type(x));
        for (std::size_t i = 0; i < 4; ++i) b.control[i] = r.vec<3>(x[i], at(k, i));
      });
      auto radii = [&](const char* key, std::array<double, 4>& out) {
        r.optional(v, q, key, [&](const json& x, const std::string& k) {
          const glm::dvec4 a = r.vec<4>(x, k, "numbers > 0", positive, length_bound);
          for (int i = 0; i < 4; ++i) out[std::size_t(i)] = a[i];
        });
      };
      radii("radius_n", b.radius_n);
      radii("radius_b", b.radius_b);
      r.optional(v, q, "up", [&](const json& x, const std::string& k) { b.up = r.direction(x, k); });
      r.optional(v, q, "on_ground", [&](const json& x, const std::string& k) {
        OnGroundDesc o;
        r.object(x, k, {"object", "lift"});
        o.object = object_index(r, r.required(x, k, "object"), join(k, "object"), GeometryDesc::Kind::HeightField);
        r.optional(x, k, "lift", [&](const json& y, const std::string& w) { o.lift = r.number(y, w); });
        b.on_ground = o;
      });
      break;
    }
    case K::HeightField: {
      HeightFieldDesc& h = g.height_field;
      r.object(v, q, {"origin", "size", "amplitude", "wavelength", "waves", "seed"});
      r.optional(v, q, "origin", [&](const json& x, const std::string& k) { h.origin = r.vec<2>(x, k); });
      r.optional(v, q, "size", [&](const json& x, const std::string& k) {
        h.size = r.vec<2>(x, k, "numbers > 0", positive, length_bound);
      });
      num("amplitude", h.amplitude, ">= 0", non_negative);
      length("wavelength", h.wavelength);
      r.optional(v, q, "waves", [&](const json& x, const std::string& k) { h.waves = r.integer(x, k, 0, 64); });
      r.optional(v, q, "seed", [&](const json& x, const std::string& k) { h.seed = r.unsigned_integer(x, k); });
      break;
    }
    case K::Mesh:
      r.object(v, q, {"file"});
      g.mesh.file = r.string(r.required(v, q, "file"), join(q, "file"));
      check_file(r, base, g.mesh.file, join(q, "file"));
      break;
  }
}

// `index` (at key path q) names an object before object `self` whose geometry is a `kind`.
void check_earlier(const Reader& r, const SceneDesc& scene, std::size_t self, int index, const std::string& q,
                   GeometryDesc::Kind kind) {
  const std::string want = std::string("expected the index of an earlier ") + kGeometryWords[int(kind)] + " object";
  if (index < 0 || std::size_t(index) >= self)
    r.fail(q, want + (self == 0 ? std::string(" (none comes before this one)") : " (0.." + std::to_string(self - 1) + ")") +
                  ", got " + std::to_string(index));
  const GeometryDesc::Kind k = scene.objects[std::size_t(index)].geometry.kind;
  if (k != kind) r.fail(q, want + ", got " + std::to_string(index) + " (a " + kGeometryWords[int(k)] + ")");
}

void read_object(const Reader& r, const json& j, const std::string& p, const SceneDesc& scene, std::size_t self,
                 ObjectDesc& o) {
  r.object(j, p, {"geometry", "tessellation", "transform", "material", "texture", "shading", "blend", "depth_write",
                  "cull", "animation", "attach"});
  read_geometry(r, r.required(j, p, "geometry"), join(p, "geometry"), scene.base_dir, o.geometry);
  if (o.geometry.bezier_sweep.on_ground)
    check_earlier(r, scene, self, o.geometry.bezier_sweep.on_ground->object, join(p, "geometry.bezier_sweep.on_ground.object"),
                  GeometryDesc::Kind::HeightField);
  o.tessellation = default_tessellation(o.geometry.kind);
  r.optional(j, p, "tessellation", [&](const json& v, const std::string& q) {
    if (v.is_string() && v.get<std::string>() == "auto") {
      if (o.geometry.kind == GeometryDesc::Kind::Mesh) r.fail(q, "a mesh has no tessellation to choose");
      o.tessellation_auto = true;
      return;
    }
    if (!v.is_array() || v.size() != 2)
      r.fail(q, "expected an array [N, M] of 2 integers or \"auto\", got " + a_type(v));
    for (std::size_t i = 0; i < 2; ++i) o.tessellation[i] = r.integer(v[i], at(q, i), 1, 4096);
  });
  r.optional(j, p, "transform", [&](const json& v, const std::string& q) {
    TransformDesc& t = o.transform;
    r.object(v, q, {"scale", "position", "axis", "angle"});
    r.optional(v, q, "scale", [&](const json& x, const std::string& k) {
      t.scale = r.vec<3>(x, k, "non-zero numbers", [](double s) { return s != 0.0; }, length_bound);
    });
    r.optional(v, q, "position", [&](const json& x, const std::string& k) { t.position = r.vec<3>(x, k); });
    r.optional(v, q, "axis", [&](const json& x, const std::string& k) { t.axis = r.direction(x, k); });
    r.optional(v, q, "angle", [&](const json& x, const std::string& k) { t.angle = r.number(x, k); });
  });
  r.optional(j, p, "material", [&](const json& v, const std::string& q) {
    MaterialDesc& m = o.material;
    r.object(v, q, {"kd", "ks", "ka", "shine", "alpha"});
    r.optional(v, q, "kd", [&](const json& x, const std::string& k) { m.kd = r.colour(x, k); });
    r.optional(v, q, "ks", [&](const json& x, const std::string& k) { m.ks = r.colour(x, k); });
    r.optional(v, q, "ka", [&](const json& x, const std::string& k) { m.ka = r.colour(x, k); });
    r.optional(v, q, "shine", [&](const json& x, const std::string& k) { m.shine = r.number(x, k, ">= 0", non_negative); });
    r.optional(v, q, "alpha", [&](const json& x, const std::string& k) {
      m.alpha = r.number(x, k, "in [0, 1]", [](double a) { return a >= 0.0 && a <= 1.0; });
    });
  });
  r.optional(j, p, "texture", [&](const json& v, const std::string& q) {
    ObjectTextureDesc t;
    r.object(v, q, {"index", "combine", "filter", "wrap", "uv_scale", "affine"});
    const int n = int(scene.textures.size());
    if (n == 0) r.fail(q, "the scene has no textures (its \"textures\" list is empty)");
    r.optional(v, q, "index", [&](const json& x, const std::string& k) { t.index = r.integer(x, k, 0, n - 1); });
    r.optional(v, q, "combine", [&](const json& x, const std::string& k) {
      t.combine = fmt::tex_combine_e(r.word(x, k, kCombineWords, 1));
    });
    r.optional(v, q, "filter", [&](const json& x, const std::string& k) { t.filter = fmt::tex_filter_e(r.word(x, k, kFilterWords)); });
    r.optional(v, q, "wrap", [&](const json& x, const std::string& k) {
      if (!x.is_array()) {
        t.wrap_u = t.wrap_v = fmt::tex_wrap_e(r.word(x, k, kWrapWords));
        return;
      }
      if (x.size() != 2)
        r.fail(k, "expected one of " + word_list(kWrapWords) + " or an array [u, v] of 2 of them, got " + a_type(x));
      t.wrap_u = fmt::tex_wrap_e(r.word(x[0], at(k, 0), kWrapWords));
      t.wrap_v = fmt::tex_wrap_e(r.word(x[1], at(k, 1), kWrapWords));
    });
    r.optional(v, q, "affine", [&](const json& x, const std::string& k) { t.affine = r.boolean(x, k); });
    r.optional(v, q, "uv_scale", [&](const json& x, const std::string& k) { t.uv_scale = r.vec<2>(x, k); });
    o.texture = t;
  });
  r.optional(j, p, "shading", [&](const json& v, const std::string& q) { o.shading = fmt::shade_mode_e(r.word(v, q, kShadeWords)); });
  r.optional(j, p, "blend", [&](const json& v, const std::string& q) { o.blend = ObjectDesc::Blend(r.word(v, q, kBlendWords)); });
  r.optional(j, p, "depth_write", [&](const json& v, const std::string& q) { o.depth_write = r.boolean(v, q); });
  r.optional(j, p, "cull", [&](const json& v, const std::string& q) { o.cull = CullDesc(r.word(v, q, kCullWords)); });
  r.optional(j, p, "animation", [&](const json& v, const std::string& q) {
    AnimationDesc& a = o.animation;
    r.object(v, q, {"spin_period", "wave_period", "control_motion"});
    r.optional(v, q, "spin_period", [&](const json& x, const std::string& k) { a.spin_period = r.number(x, k, ">= 0", non_negative, period_bound); });
    r.optional(v, q, "wave_period", [&](const json& x, const std::string& k) {
      a.wave_period = r.number(x, k, ">= 0", non_negative, period_bound);
      if (a.wave_period > 0.0 && o.geometry.kind != GeometryDesc::Kind::Flag)
        r.fail(k, std::string("only a flag waves (the geometry is a ") + kGeometryWords[int(o.geometry.kind)] + ")");
    });
    r.optional(v, q, "control_motion", [&](const json& x, const std::string& k) {
      if (!x.is_array() || (x.size() != 4 && !x.empty()))
        r.fail(k, "expected an array of 4 motions (one per control point) or [], got " + a_type(x));
      if (!x.empty() && o.geometry.kind != GeometryDesc::Kind::BezierSweep)
        r.fail(k, std::string("only a bezier_sweep has control points (the geometry is a ") +
                      kGeometryWords[int(o.geometry.kind)] + ")");
      a.control_motion.assign(x.size(), ControlMotion{});
      for (std::size_t i = 0; i < x.size(); ++i) {
        const std::string e = at(k, i);
        ControlMotion& m = a.control_motion[i];
        r.object(x[i], e, {"a", "b", "period", "phase"});
        r.optional(x[i], e, "a", [&](const json& y, const std::string& w) { m.a = r.vec<3>(y, w); });
        r.optional(x[i], e, "b", [&](const json& y, const std::string& w) { m.b = r.vec<3>(y, w); });
        m.period = r.number(r.required(x[i], e, "period"), join(e, "period"), "> 0 (seconds)", positive, period_bound);
        r.optional(x[i], e, "phase", [&](const json& y, const std::string& w) { m.phase = r.number(y, w); });
      }
    });
  });
  r.optional(j, p, "attach", [&](const json& v, const std::string& q) {
    AttachDesc a;
    r.object(v, q, {"object", "offset", "turn"});
    a.object = object_index(r, r.required(v, q, "object"), join(q, "object"), GeometryDesc::Kind::BezierSweep);
    check_earlier(r, scene, self, a.object, join(q, "object"), GeometryDesc::Kind::BezierSweep);
    r.optional(v, q, "offset", [&](const json& x, const std::string& k) { a.offset = r.vec<3>(x, k); });
    r.optional(v, q, "turn", [&](const json& x, const std::string& k) { a.turn = r.boolean(x, k); });
    if (a.turn && (o.transform.angle != 0.0 || o.animation.spin_period > 0.0) &&
        o.transform.axis != glm::dvec3(0.0, 1.0, 0.0))
      r.fail(join(q, "turn"), "a turned object rotates about y: expected the transform's axis [0, 1, 0], got " +
                                  vec_text(o.transform.axis));
    o.attach = a;
  });
}

SceneDesc read_scene(const Reader& r, const json& j, const std::string& base) {
  SceneDesc d;
  d.base_dir = base;
  r.object(j, "", {"camera", "light", "textures", "objects", "cull_back", "leave_out_unseen", "attrs",
                   "auto_tessellation"});
  r.optional(j, "", "camera", [&](const json& v, const std::string& q) { read_camera(r, v, q, d.camera); });
  r.optional(j, "", "light", [&](const json& v, const std::string& q) { read_light(r, v, q, d.light); });
  r.optional(j, "", "textures", [&](const json& v, const std::string& q) {
    if (!v.is_array()) r.fail(q, "expected an array of textures, got " + a_type(v));
    d.textures.resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) read_texture(r, v[i], at(q, i), base, d.textures[i]);
  });
  r.optional(j, "", "objects", [&](const json& v, const std::string& q) {
    if (!v.is_array()) r.fail(q, "expected an array of objects, got " + a_type(v));
    d.objects.resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) read_object(r, v[i], at(q, i), d, i, d.objects[i]);
  });
  r.optional(j, "", "cull_back", [&](const json& v, const std::string& q) { d.cull_back = r.boolean(v, q); });
  r.optional(j, "", "leave_out_unseen", [&](const json& v, const std::string& q) { d.leave_out_unseen = r.boolean(v, q); });
  r.optional(j, "", "attrs", [&](const json& v, const std::string& q) {
    if (!v.is_array()) r.fail(q, "expected an array of strings, got " + a_type(v));
    d.attrs.clear();
    for (std::size_t i = 0; i < v.size(); ++i) d.attrs.push_back(r.string(v[i], at(q, i)));
  });
  r.optional(j, "", "auto_tessellation", [&](const json& v, const std::string& q) {
    ViewTessellation& a = d.auto_tessellation;
    r.object(v, q, {"edge_pixels", "min", "max"});
    r.optional(v, q, "edge_pixels", [&](const json& x, const std::string& k) {
      a.edge_pixels = r.number(x, k, "> 0 (pixels)", positive);
    });
    r.optional(v, q, "min", [&](const json& x, const std::string& k) { a.min = r.integer(x, k, 1, 4096); });
    r.optional(v, q, "max", [&](const json& x, const std::string& k) { a.max = r.integer(x, k, 1, 4096); });
    if (a.max < a.min)
      r.fail(join(q, "max"), "expected max >= min (" + std::to_string(a.min) + "), got " + std::to_string(a.max));
  });
  return d;
}

// ---- Writing.
json vec_json(const glm::dvec2& v) { return json::array({v.x, v.y}); }
json vec_json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }
json vec_json(const glm::dvec4& v) { return json::array({v.x, v.y, v.z, v.w}); }

json texture_json(const TextureDesc& t) {
  switch (t.kind) {
    case TextureDesc::Kind::Checker: {
      const CheckerDesc& c = t.checker;
      return {{"checker", {{"log2_w", c.log2_w}, {"log2_h", c.log2_h}, {"cell", c.cell}, {"c0", vec_json(c.c0)},
                           {"c1", vec_json(c.c1)}}}};
    }
    case TextureDesc::Kind::File: return {{"file", t.file}};
    case TextureDesc::Kind::GrayScott: {
      const GrayScottDesc& g = t.gray_scott;
      json v = {{"log2_size", g.log2_size}, {"preset", g.preset}, {"steps", g.steps},
                {"seed", g.seed},           {"c0", vec_json(g.c0)}, {"c1", vec_json(g.c1)}};
      if (g.feed) v["feed"] = *g.feed;
      if (g.kill) v["kill"] = *g.kill;
      return {{"gray_scott", v}};
    }
  }
  return {};
}

json geometry_json(const GeometryDesc& g) {
  json v;
  using K = GeometryDesc::Kind;
  switch (g.kind) {
    case K::Sphere: v = {{"center", vec_json(g.sphere.center)}, {"radius", g.sphere.radius}}; break;
    case K::Torus: v = {{"R", g.torus.R}, {"r", g.torus.r}}; break;
    case K::Ellipsoid: v = {{"center", vec_json(g.ellipsoid.center)}, {"radii", vec_json(g.ellipsoid.radii)}}; break;
    case K::Flag:
      v = {{"W", g.flag.W}, {"H", g.flag.H}, {"D", g.flag.D}, {"K", g.flag.K}, {"phase", g.flag.phase}};
      break;
    case K::BezierSweep: {
      const BezierSweepDesc& b = g.bezier_sweep;
      json c = json::array();
      for (const glm::dvec3& p : b.control) c.push_back(vec_json(p));
      v = {{"control", c}, {"radius_n", b.radius_n}, {"radius_b", b.radius_b}, {"up", vec_json(b.up)}};
      if (b.on_ground) v["on_ground"] = {{"object", b.on_ground->object}, {"lift", b.on_ground->lift}};
      break;
    }
    case K::HeightField: {
      const HeightFieldDesc& h = g.height_field;
      v = {{"origin", vec_json(h.origin)}, {"size", vec_json(h.size)}, {"amplitude", h.amplitude},
           {"wavelength", h.wavelength},   {"waves", h.waves},          {"seed", h.seed}};
      break;
    }
    case K::Mesh: v = {{"file", g.mesh.file}}; break;
  }
  return {{kGeometryWords[int(g.kind)], v}};
}

json object_json(const ObjectDesc& o) {
  json j;
  j["geometry"] = geometry_json(o.geometry);
  if (o.tessellation_auto) j["tessellation"] = "auto";
  else j["tessellation"] = o.tessellation;
  const TransformDesc& t = o.transform;
  j["transform"] = {{"scale", vec_json(t.scale)}, {"position", vec_json(t.position)}, {"axis", vec_json(t.axis)},
                    {"angle", t.angle}};
  const MaterialDesc& m = o.material;
  j["material"] = {{"kd", vec_json(m.kd)}, {"ks", vec_json(m.ks)}, {"ka", vec_json(m.ka)}, {"shine", m.shine},
                   {"alpha", m.alpha}};
  if (o.texture) {
    const ObjectTextureDesc& x = *o.texture;
    j["texture"] = {{"index", x.index},
                    {"combine", kCombineWords[int(x.combine)]},
                    {"filter", kFilterWords[int(x.filter)]},
                    {"wrap", x.wrap_u == x.wrap_v ? json(kWrapWords[int(x.wrap_u)])
                                                  : json::array({kWrapWords[int(x.wrap_u)], kWrapWords[int(x.wrap_v)]})},
                    {"uv_scale", vec_json(x.uv_scale)},
                    {"affine", x.affine}};
  }
  j["shading"] = kShadeWords[int(o.shading)];
  j["blend"] = kBlendWords[int(o.blend)];
  j["depth_write"] = o.depth_write;
  j["cull"] = kCullWords[int(o.cull)];
  json motion = json::array();
  for (const ControlMotion& c : o.animation.control_motion)
    motion.push_back({{"a", vec_json(c.a)}, {"b", vec_json(c.b)}, {"period", c.period}, {"phase", c.phase}});
  j["animation"] = {{"spin_period", o.animation.spin_period},
                    {"wave_period", o.animation.wave_period},
                    {"control_motion", motion}};
  if (o.attach) j["attach"] = {{"object", o.attach->object}, {"offset", vec_json(o.attach->offset)}, {"turn", o.attach->turn}};
  return j;
}

uint32_t rgba8(const glm::dvec3& c) {
  auto ch = [](double x) { return uint32_t(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
  return ch(c.r) | (ch(c.g) << 8) | (ch(c.b) << 16) | (0xFFu << 24);
}

glm::vec3 f3(const glm::dvec3& v) { return glm::vec3(v); }

}  // namespace

std::array<int, 2> default_tessellation(GeometryDesc::Kind kind) {
  using K = GeometryDesc::Kind;
  switch (kind) {
    case K::Sphere: return {16, 8};
    case K::Torus: return {48, 24};
    case K::Ellipsoid: return {24, 12};
    case K::Flag: return {60, 40};
    case K::BezierSweep: return {64, 16};
    case K::HeightField: return {64, 64};
    case K::Mesh: return {1, 1};
  }
  return {1, 1};
}

double periodic_turns(double t, double period) {
  constexpr double kSteps = 4294967296.0;  // 2^32
  double x = t / period;
  x -= std::floor(x);
  double q = std::round(x * kSteps);
  if (q >= kSteps) q -= kSteps;
  return q / kSteps;
}

Scene instantiate(const SceneDesc& d, double t, int width, int height, const std::string& origin) {
  const std::string prefix = origin.empty() ? "" : origin + ": ";
  if (width < 1 || height < 1) throw SceneFileError(prefix + "viewport " + std::to_string(width) + "x" +
                                                    std::to_string(height) + " is empty");
  // Past this, t / period loses its fraction (and, for a short period, its range).
  if (!(std::fabs(t) <= kSceneTimeMax))
    throw SceneFileError(prefix + "time " + num_text(t) + " s outside [-" + num_text(kSceneTimeMax) + ", " +
                         num_text(kSceneTimeMax) + "]");
  Scene s;
  Camera& cam = s.camera;
  cam.wEye = f3(d.camera.eye);
  cam.wLookat = f3(d.camera.lookat);
  cam.wVup = f3(d.camera.up);
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  if (d.camera.fov_kind == CameraDesc::Fov::Vertical) {
    cam.fov = float(d.camera.fov / 180.0 * kPi);
  } else if (d.camera.fov_kind == CameraDesc::Fov::SmallerSide) {
    const float t = float(std::tan(d.camera.fov / 360.0 * kPi));  // tan of half the smaller side's fov
    cam.fov = 2.0f * std::atan(t / std::min(1.0f, cam.asp));
    // A wide fov across the smaller side of a narrow viewport is wider still vertically.
    if (!(cam.fov < float(kPi)))
      throw SceneFileError(prefix + "camera.fov_smaller_side: " + num_text(d.camera.fov) + " degrees across the " +
                           std::to_string(std::min(width, height)) + " pixels of a " + std::to_string(width) + "x" +
                           std::to_string(height) + " viewport is 180 degrees or more vertically");
  }
  cam.fp = float(d.camera.fp);
  cam.bp = float(d.camera.bp);
  s.light.La = f3(d.light.La);
  s.light.Le = f3(d.light.Le);
  s.light.wLightPos = glm::vec4(d.light.position);
  s.cull_back = d.cull_back;
  s.leave_out_unseen = d.leave_out_unseen;
  s.attrs = d.attrs;

  // A texture no object names is not made (nor read from its file): it
  // stays empty, and Scene::Render leaves it out of the stream.
  std::vector<bool> named(d.textures.size(), false);
  for (const ObjectDesc& od : d.objects)
    if (od.texture && od.texture->index >= 0 && std::size_t(od.texture->index) < named.size())
      named[std::size_t(od.texture->index)] = true;
  for (std::size_t i = 0; i < d.textures.size(); ++i) {
    const TextureDesc& td = d.textures[i];
    const std::string key = "textures[" + std::to_string(i) + "]." + kTextureWords[int(td.kind)];
    if (!named[i]) {
      s.textures.push_back(nullptr);
      continue;
    }
    try {
      switch (td.kind) {
        case TextureDesc::Kind::Checker: {
          const CheckerDesc& c = td.checker;
          s.textures.push_back(std::make_shared<const host::Texture>(
              host::checker_texture(c.log2_w, c.log2_h, c.cell, rgba8(c.c0), rgba8(c.c1))));
          break;
        }
        case TextureDesc::Kind::File:
          s.textures.push_back(std::make_shared<const host::Texture>(host::load_texture(resolve(d.base_dir, td.file))));
          break;
        case TextureDesc::Kind::GrayScott: {
          const GrayScottDesc& g = td.gray_scott;
          host::GrayScottParams p = g.preset == "stripes" ? host::gray_scott_stripes(g.seed, g.steps)
                                    : g.preset == "maze"  ? host::gray_scott_maze(g.seed, g.steps)
                                                          : host::gray_scott_spots(g.seed, g.steps);
          if (g.feed) p.feed = float(*g.feed);
          if (g.kill) p.kill = float(*g.kill);
          s.textures.push_back(std::make_shared<const host::Texture>(
              host::gray_scott_texture(g.log2_size, p, rgba8(g.c0), rgba8(g.c1))));
          break;
        }
      }
    } catch (const SceneFileError&) {
      throw;
    } catch (const Interrupted&) {
      throw;  // a stop request, not the texture's fault
    } catch (const std::exception& e) {
      throw SceneFileError(prefix + key + ": " + e.what());
    }
  }

  // The triangles the surfaces make, counted before any is made, so that a
  // tessellation finer than a stream may hold is refused at once with its
  // key path (an "auto" one counts its default cut here, its own below).
  uint64_t triangles = 0;
  auto budget = [&](uint64_t more, const std::string& what) {
    triangles += more;
    if (triangles > kMaxStreamTriangles)
      throw SceneFileError(prefix + what + " makes " + triangle_estimate(triangles) +
                           (triangles > more ? " (with the objects before it)" : ""));
  };
  for (std::size_t i = 0; i < d.objects.size(); ++i) {
    const ObjectDesc& od = d.objects[i];
    if (od.geometry.kind == GeometryDesc::Kind::Mesh) continue;
    const auto [N, M] = od.tessellation;
    budget(2 * uint64_t(N) * uint64_t(M), "objects[" + std::to_string(i) + "].tessellation [" + std::to_string(N) +
                                              ", " + std::to_string(M) + "]");
  }

  std::vector<std::pair<std::size_t, std::shared_ptr<ParamSurface>>> cut_later;  // objects[i] "auto"
  for (std::size_t i = 0; i < d.objects.size(); ++i) {
    const ObjectDesc& od = d.objects[i];
    const std::string key = "objects[" + std::to_string(i) + "]";
    const auto [N, M] = od.tessellation;
    Object obj;
    std::shared_ptr<ParamSurface> surface;  // the geometry, unless a mesh
    try {
      using K = GeometryDesc::Kind;
      const GeometryDesc& g = od.geometry;
      switch (g.kind) {
        case K::Sphere: surface = std::make_shared<Sphere>(f3(g.sphere.center), float(g.sphere.radius), N, M); break;
        case K::Torus: surface = std::make_shared<Torus>(float(g.torus.R), float(g.torus.r), N, M); break;
        case K::Ellipsoid:
          surface = std::make_shared<Ellipsoid>(f3(g.ellipsoid.center), f3(g.ellipsoid.radii), N, M);
          break;
        case K::Flag: {
          double phase = g.flag.phase / 180.0 * kPi;
          if (od.animation.wave_period > 0.0) phase += 2.0 * kPi * periodic_turns(t, od.animation.wave_period);
          surface = std::make_shared<Flag>(float(g.flag.W), float(g.flag.H), float(g.flag.D), float(g.flag.K),
                                           float(phase), N, M);
          break;
        }
        case K::BezierSweep: {
          const BezierSweepDesc& b = g.bezier_sweep;
          std::array<glm::vec3, 4> control;
          std::array<float, 4> rn, rb;
          for (std::size_t k = 0; k < 4; ++k) {
            glm::dvec3 p = b.control[k];
            if (k < od.animation.control_motion.size()) {
              const ControlMotion& m = od.animation.control_motion[k];
              const double theta = 2.0 * kPi * periodic_turns(t, m.period) + m.phase / 180.0 * kPi;
              p += m.a * std::cos(theta) + m.b * std::sin(theta);
            }
            if (b.on_ground) {
              const auto* field = dynamic_cast<const HeightField*>(s.objects.at(std::size_t(b.on_ground->object)).geometry.get());
              if (!field) throw std::invalid_argument("on_ground.object: object " + std::to_string(b.on_ground->object) + " is no height_field");
              p.y = field->height(p.x, p.z) + b.on_ground->lift;
            }
            control[k] = f3(p);
            rn[k] = float(b.radius_n[k]);
            rb[k] = float(b.radius_b[k]);
          }
          surface = std::make_shared<BezierSweep>(control, rn, rb, f3(b.up), N, M);
          break;
        }
        case K::HeightField: {
          const HeightFieldDesc& h = g.height_field;
          surface = std::make_shared<HeightField>(
              glm::vec2(h.origin), glm::vec2(h.size),
              HeightField::dune_waves(h.amplitude, h.wavelength, h.waves, h.seed), N, M);
          break;
        }
        case K::Mesh: obj.geometry = std::make_shared<PolygonMesh>(resolve(d.base_dir, g.mesh.file)); break;
      }
      if (surface) obj.geometry = surface;
    } catch (const Interrupted&) {
      throw;  // a stop request, not the geometry's fault
    } catch (const std::exception& e) {
      const std::string where = key + ".geometry." + kGeometryWords[int(od.geometry.kind)] +
                                (od.geometry.kind == GeometryDesc::Kind::Mesh ? ".file" : "");
      throw SceneFileError(prefix + where + ": " + e.what());
    }
    if (od.geometry.kind == GeometryDesc::Kind::Mesh)
      budget(obj.geometry->triangle_count(), key + ".geometry.mesh.file (" + od.geometry.mesh.file + ")");
    const TransformDesc& tr = od.transform;
    obj.transform.scale = f3(tr.scale);
    obj.transform.pos = f3(tr.position);
    obj.transform.rotAxis = f3(tr.axis);
    double angle = tr.angle / 180.0 * kPi;
    if (od.animation.spin_period > 0.0) angle += 2.0 * kPi * periodic_turns(t, od.animation.spin_period);
    obj.transform.rotAngle = float(angle);
    if (od.attach) {
      const AttachDesc& a = *od.attach;
      const auto* sweep = a.object >= 0 && std::size_t(a.object) < i
                              ? dynamic_cast<const BezierSweep*>(s.objects[std::size_t(a.object)].geometry.get())
                              : nullptr;
      if (!sweep)
        throw SceneFileError(prefix + key + ".attach.object: " + std::to_string(a.object) + " names no earlier bezier_sweep");
      const BezierSweep::Frame f = sweep->frame(1.0);
      glm::dvec3 fwd(f.tangent.x, 0.0, f.tangent.z);
      fwd = glm::length(fwd) > 0.0 ? glm::normalize(fwd) : glm::dvec3(1.0, 0.0, 0.0);
      const glm::dvec3 side(-fwd.z, 0.0, fwd.x);
      obj.transform.pos = f3(f.point + a.offset.x * fwd + glm::dvec3(0.0, a.offset.y, 0.0) + a.offset.z * side + tr.position);
      if (a.turn) {
        obj.transform.rotAxis = {0.0f, 1.0f, 0.0f};
        obj.transform.rotAngle = float(angle + std::atan2(-fwd.z, fwd.x));
      }
    }
    if (od.tessellation_auto && surface) cut_later.emplace_back(i, surface);
    obj.material.kd = f3(od.material.kd);
    obj.material.ks = f3(od.material.ks);
    obj.material.ka = f3(od.material.ka);
    obj.material.shine = float(od.material.shine);
    obj.material.alpha = float(od.material.alpha);
    if (od.texture) {
      const ObjectTextureDesc& x = *od.texture;
      if (x.index < 0 || std::size_t(x.index) >= d.textures.size())
        throw SceneFileError(prefix + key + ".texture.index: " + std::to_string(x.index) + " names no texture (the scene has " +
                             std::to_string(d.textures.size()) + ")");
      obj.texture.combine = x.combine;
      obj.texture.texture = std::size_t(x.index);
      obj.texture.filter = x.filter;
      obj.texture.wrap_u = x.wrap_u;
      obj.texture.wrap_v = x.wrap_v;
      obj.texture.affine = x.affine;
      obj.uv_scale = glm::vec2(x.uv_scale);
    }
    obj.shading = od.shading;
    obj.blend = od.blend == ObjectDesc::Blend::Alpha ? BlendDraw::alpha()
                : od.blend == ObjectDesc::Blend::Add ? BlendDraw::additive()
                                                     : BlendDraw{};
    obj.depth_write = od.depth_write;
    switch (od.cull) {
      case CullDesc::Scene: break;
      case CullDesc::None: obj.cull = fmt::cull_mode_e::CullNone; break;
      case CullDesc::Back: obj.cull = fmt::cull_mode_e::CullBack; break;
      case CullDesc::Front: obj.cull = fmt::cull_mode_e::CullFront; break;
    }
    s.objects.push_back(std::move(obj));
  }
  if (d.camera.fov_kind == CameraDesc::Fov::Fit) {
    cam.fov = fitting_fov(s, float(d.camera.fov));
    if (!(cam.fov > 0.0f && cam.fov < float(kPi)))
      throw SceneFileError(prefix + "camera.fit: the scene cannot be fitted (a vertex lies behind the eye, or there is none)");
  }
  // The "auto" surfaces, cut as fine as their projected size needs, now that
  // the camera is complete (a fitted fov is fitted to their default cut).
  for (const auto& [i, surface] : cut_later) {
    const glm::dmat4 PVM = cam.Pd() * cam.Vd() * s.objects[i].transform.Md();
    const std::array<int, 2> nm = view_tessellation(*surface, PVM, width, height, d.auto_tessellation);
    if (nm != d.objects[i].tessellation) {
      triangles -= surface->triangle_count();
      budget(2 * uint64_t(nm[0]) * uint64_t(nm[1]), "objects[" + std::to_string(i) + "].tessellation \"auto\" (" +
                                                        std::to_string(nm[0]) + " x " + std::to_string(nm[1]) +
                                                        " for this view)");
      surface->Create(nm[0], nm[1]);  // made at the default cut above
    }
  }
  return s;
}

SceneDesc load_scene_file(const std::string& path) {
  // A regular file of a bounded size (host/input_file.hpp): /dev/zero or a
  // FIFO is refused before it is read.
  std::string text;
  try {
    text = InputFile(path, kSceneFileInput).read_all();
  } catch (const InputFileError& e) {
    throw SceneFileError(e.what());
  }
  return parse_scene_file(text, path, std::filesystem::path(path).parent_path().string());
}

namespace {

// "LINE:COLUMN" of the 1-based byte offset b in text.
std::string line_column(const std::string& text, std::size_t b) {
  b = std::clamp<std::size_t>(b, 1, std::max<std::size_t>(text.size(), 1));
  const std::string before = text.substr(0, std::min(text.size(), b - 1));
  const std::size_t line = 1 + std::size_t(std::count(before.begin(), before.end(), '\n'));
  const std::size_t nl = before.rfind('\n');
  const std::size_t column = b - (nl == std::string::npos ? 0 : nl + 1);
  return std::to_string(line) + ":" + std::to_string(column);
}

// A SAX reader that keeps nothing but where the parse failed: the JSON
// library's DOM parser reports a number too large for a double (1e400) as
// out_of_range without a position, while its SAX interface gives one.
struct ErrorLocator : nlohmann::json_sax<json> {
  std::size_t byte = 0;  // the 0-based offset just past the token
  std::string token;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception&) override {
    byte = position;
    token = last_token;
    return false;
  }
};

}  // namespace

SceneDesc parse_scene_file(const std::string& text, const std::string& path, const std::string& base_dir) {
  json j;
  try {
    j = json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    // e.byte: the 1-based offset of the byte the parser stopped at.
    std::string what = e.what();
    const std::size_t pe = what.find("parse error");
    if (pe != std::string::npos) {
      const std::size_t colon = what.find(": ", pe);
      if (colon != std::string::npos) what = what.substr(colon + 2);
    }
    throw SceneFileError(path + ":" + line_column(text, e.byte) + ": JSON " + what);
  } catch (const json::exception&) {
    // A number out of a double's range (the only other error of parse): found
    // again by the SAX reader, at the token's first byte.
    ErrorLocator where;
    json::sax_parse(text, &where, json::input_format_t::json, true, /*ignore_comments=*/true);
    const std::size_t first = where.byte >= where.token.size() ? where.byte - where.token.size() + 1 : 1;
    throw SceneFileError(path + ":" + line_column(text, first) + ": JSON number " +
                         (where.token.empty() ? std::string() : where.token + " ") +
                         "is out of a double's range (+-1.8e308)");
  }
  const Reader r{path};
  return read_scene(r, j, base_dir);
}

std::string scene_file_text(const SceneDesc& d) {
  json j;
  j["camera"] = {{"eye", vec_json(d.camera.eye)}, {"lookat", vec_json(d.camera.lookat)}, {"up", vec_json(d.camera.up)},
                 {d.camera.fov_kind == CameraDesc::Fov::SmallerSide ? "fov_smaller_side"
                  : d.camera.fov_kind == CameraDesc::Fov::Fit       ? "fit"
                                                                    : "fov",
                  d.camera.fov},
                 {"fp", d.camera.fp},
                 {"bp", d.camera.bp}};
  j["light"] = {{"La", vec_json(d.light.La)}, {"Le", vec_json(d.light.Le)}, {"position", vec_json(d.light.position)}};
  j["textures"] = json::array();
  for (const TextureDesc& t : d.textures) j["textures"].push_back(texture_json(t));
  j["objects"] = json::array();
  for (const ObjectDesc& o : d.objects) j["objects"].push_back(object_json(o));
  j["cull_back"] = d.cull_back;
  j["leave_out_unseen"] = d.leave_out_unseen;
  j["attrs"] = d.attrs;
  const ViewTessellation& a = d.auto_tessellation;
  j["auto_tessellation"] = {{"edge_pixels", a.edge_pixels}, {"min", a.min}, {"max", a.max}};
  return j.dump(2) + "\n";
}

void write_scene_file(const std::string& path, const SceneDesc& d) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw SceneFileError(path + ": cannot write the scene file");
  out << scene_file_text(d);
  if (!out) throw SceneFileError(path + ": cannot write the scene file");
}

bool is_scene_file_name(const std::string& name) {
  if (name.size() >= 5 && name.compare(name.size() - 5, 5, ".json") == 0) return true;
  std::error_code ec;
  return std::filesystem::is_regular_file(name, ec);
}

}  // namespace rs
