#include "host/scenes.hpp"

#include "host/builtin_scene_files.hpp"
#include "host/scene_file.hpp"

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

namespace rs {
namespace {

struct SceneInfo {
  const char* name;
  const char* description;
  ClipStream (*build)(int width, int height);
  // For a scene of tessellated spheres: the scene at N x M ("NAME:NxM").
  Scene (*tessellated)(int width, int height, int N, int M) = nullptr;
  // For an animated scene: the scene at time t seconds, and its period.
  Scene (*at_time)(int width, int height, double t) = nullptr;
  double period = 0.0;
};

ClipStream build_sphere(int width, int height) { return sphere_scene(width, height).Render(width, height); }
Scene sphere_tessellated(int width, int height, int N, int M) { return sphere_scene(width, height, N, M); }
ClipStream build_mesh(int width, int height) { return mesh_scene(width, height).Render(width, height); }
ClipStream build_clip_stress(int width, int height) { return clip_stress_scene(width, height).Render(width, height); }
ClipStream build_zfight(int width, int height) { return zfight_scene(width, height).Render(width, height); }

// A deterministic colour per index, well away from black so that every
// triangle is visible: a 32-bit integer hash, one byte per channel.
glm::vec4 hash_color(std::uint32_t k) {
  std::uint32_t h = k * 0x9E3779B9u + 0x7F4A7C15u;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  auto channel = [&](int shift) { return 0.25f + 0.75f * static_cast<float>((h >> shift) & 0xFFu) / 255.0f; };
  return {channel(0), channel(8), channel(16), 1.0f};
}

// A vertex of a scene not built from a surface: its other values follow its position.
ClipVertex clip_vertex(float x, float y, float z, float w, const glm::vec4& rgba) {
  ClipVertex v;
  v.pos = glm::vec4(x, y, z, w);
  v.rgba = rgba;
  derive_surface_values(v);
  return v;
}

// Fill-rate benchmark: four pairs of half-screen triangles, each pair tiling
// the whole screen exactly once, so every pixel receives four fragments. Each
// pair lies in its own slanted depth plane z* = a + b·x* + c·y* (NDC); the
// planes cross, so the depth test keeps different pairs in different areas.
// The corners carry different w (powers of two, so x/w and y/w stay exactly
// ±1) to exercise the homogeneous division.
ClipStream build_fill(int width, int height) {
  struct Plane {
    float a, b, c;
  };
  static constexpr Plane kPlanes[4] = {
      {-0.5f, 0.3f, 0.1f}, {-0.2f, -0.3f, 0.4f}, {0.1f, 0.2f, -0.5f}, {0.4f, -0.1f, 0.3f}};
  static constexpr float kCornerW[4] = {1.0f, 2.0f, 0.5f, 4.0f};
  // Screen corners in counter-clockwise order.
  static constexpr float kCornerX[4] = {-1.0f, 1.0f, 1.0f, -1.0f};
  static constexpr float kCornerY[4] = {-1.0f, -1.0f, 1.0f, 1.0f};

  ClipStream out;
  out.width = width;
  out.height = height;
  out.first_state().attrs = gouraud_attrs();
  out.first_state().cull = fmt::cull_mode_e::CullNone;
  for (int k = 0; k < 4; ++k) {
    const Plane& pl = kPlanes[k];
    auto corner = [&](int c, const glm::vec4& rgba) {
      const float w = kCornerW[(c + k) % 4];
      const float x = kCornerX[c], y = kCornerY[c];
      const float z = pl.a + pl.b * x + pl.c * y;
      return clip_vertex(x * w, y * w, z * w, w, rgba);
    };
    // Even pairs split along the diagonal corner 0 - corner 2, odd pairs
    // along corner 1 - corner 3; both halves counter-clockwise.
    const int s = k % 2;
    const int c0 = s, c1 = s + 1, c2 = s + 2, c3 = (s + 3) % 4;
    const glm::vec4 col1 = hash_color(static_cast<std::uint32_t>(2 * k + 100));
    const glm::vec4 col2 = hash_color(static_cast<std::uint32_t>(2 * k + 101));
    out.tris.push_back({{corner(c0, col1), corner(c1, col1), corner(c2, col1)}});
    out.tris.push_back({{corner(c0, col2), corner(c2, col2), corner(c3, col2)}});
  }
  return out;
}

// Point on the boundary of the NDC square at perimeter distance s in [0, 8),
// counter-clockwise from the bottom-left corner.
glm::vec2 square_perimeter(float s) {
  if (s < 2.0f) return {-1.0f + s, -1.0f};
  if (s < 4.0f) return {1.0f, -1.0f + (s - 2.0f)};
  if (s < 6.0f) return {1.0f - (s - 4.0f), 1.0f};
  return {-1.0f, 1.0f - (s - 6.0f)};
}

// Screen-filling fan: 64 triangles around an off-centre vertex, the outer
// vertices evenly spaced along the screen boundary (including the four
// corners), so the triangles tile the screen exactly once. All coordinates
// are multiples of 1/16 and the outer w is 2, so every NDC coordinate is
// exact and neighbours share bit-identical edges.
ClipStream build_fan(int width, int height) {
  constexpr int kCount = 64;
  constexpr float kStep = 8.0f / kCount;
  constexpr float kOuterW = 2.0f;
  ClipStream out;
  out.width = width;
  out.height = height;
  out.first_state().attrs = gouraud_attrs();
  out.first_state().cull = fmt::cull_mode_e::CullNone;
  for (int k = 0; k < kCount; ++k) {
    const glm::vec4 col = hash_color(static_cast<std::uint32_t>(k));
    const glm::vec2 a = square_perimeter(static_cast<float>(k) * kStep);
    const glm::vec2 b = square_perimeter(static_cast<float>(k + 1) * kStep);
    const ClipVertex centre = clip_vertex(0.125f, -0.0625f, -0.25f, 1.0f, col);
    const ClipVertex va = clip_vertex(a.x * kOuterW, a.y * kOuterW, 0.5f * kOuterW, kOuterW, col);
    const ClipVertex vb = clip_vertex(b.x * kOuterW, b.y * kOuterW, 0.5f * kOuterW, kOuterW, col);
    out.tris.push_back({{centre, va, vb}});
  }
  return out;
}

// Sub-pixel triangles: each inside a box of one pixel at a random spot of
// the screen, at a random depth and w, so that the geometry front end, not
// the fill, sets the pace. A quarter have a pixel centre in their bounding
// box, one in thirteen covers one.
ClipStream build_subpixel(int width, int height) {
  constexpr int kCount = 50000;
  ClipStream out;
  out.width = width;
  out.height = height;
  out.first_state().attrs = gouraud_attrs();
  out.first_state().cull = fmt::cull_mode_e::CullNone;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double px = 2.0 / width, py = 2.0 / height;  // a pixel in NDC
  for (int k = 0; k < kCount; ++k) {
    const double cx = -1.0 + px * (0.5 + (width - 1) * u(rng)), cy = -1.0 + py * (0.5 + (height - 1) * u(rng));
    const double z = 1.6 * u(rng) - 0.8, w = 0.5 + 3.5 * u(rng);
    const glm::vec4 col = hash_color(static_cast<std::uint32_t>(k));
    ClipTriangle t;
    for (ClipVertex& v : t.v) {
      v.pos = glm::dvec4((cx + px * (u(rng) - 0.5)) * w, (cy + py * (u(rng) - 0.5)) * w, z * w, w);
      v.rgba = col;
    }
    out.tris.push_back(t);
  }
  return out;
}

ClipStream build_phong_vs_gouraud(int width, int height) {
  return phong_vs_gouraud_scene(width, height).Render(width, height);
}
Scene phong_vs_gouraud_tessellated(int width, int height, int N, int M) {
  return phong_vs_gouraud_scene(width, height, N, M);
}
ClipStream build_npr(int width, int height) { return npr_scene(width, height).Render(width, height); }
ClipStream build_snakes(int width, int height) { return snakes_scene(width, height).Render(width, height); }
ClipStream build_flag(int width, int height) { return flag_scene(width, height).Render(width, height); }
ClipStream build_transparency(int width, int height) { return transparency_scene(width, height).Render(width, height); }
ClipStream build_textured(int width, int height) { return textured_scene(width, height).Render(width, height); }
Scene textured_tessellated(int width, int height, int N, int M) { return textured_scene(width, height, N, M); }
ClipStream build_mipmap_plane(int width, int height) {
  return mipmap_plane_scene(width, height).Render(width, height);
}

constexpr SceneInfo kScenes[] = {
    {"sphere",
     "the lecture's sphere, tessellated 16x8 (sphere:NxM for N x M), Gouraud-lit Blinn-Phong; back faces culled",
     build_sphere, sphere_tessellated},
    {"fill", "fill-rate benchmark: 8 screen-sized triangles in 4 crossing depth planes, depth complexity 4",
     build_fill},
    {"fan", "64-triangle fan tiling the screen exactly once, flat random colours",
     build_fan},
    {"mesh", "closed meshes for watertightness: a rotated 40x20 sphere and a tilted 48x24 torus, not culled",
     build_mesh},
    {"clip-stress",
     "the clipper's workout: the eye inside a 16x8 dome, beside a torus tube that grazes the eye, over a "
     "120x120 ground of 10-unit quads running past the far plane and behind the eye, with a tiny sphere "
     "cut by the near plane; vertices behind the eye, every plane and corner crossed; not culled",
     build_clip_stress},
    {"subpixel",
     "the front end's workout: 50,000 triangles smaller than a pixel scattered over the screen at random depths, "
     "a quarter with a pixel centre in their bounding box, one in thirteen covering one; not culled",
     build_subpixel},
    {"zfight",
     "the lecture's z-fighting: a blue ground plane 0.007 above a red one, seen from 20 up with fp/bp = "
     "0.01/1000: the bottom third of the screen is solid blue; towards the horizon the 24-bit depth buffer can "
     "no longer tell the planes apart and the red one shows through in slanted stripes, thickening into a red "
     "band just below the horizon (equal depths keep the plane drawn first); not culled",
     build_zfight},
    {"textured",
     "the lecture's textured sphere, tessellated 32x16 (textured:NxM): a 512x256 checkerboard of 16x8 squares "
     "wrapped once around it, trilinear, modulated by the Gouraud colour, perspective-correct; back faces culled",
     build_textured, textured_tessellated},
    {"mipmap-plane",
     "a checkerboard ground plane running to the horizon under a low camera: its 256x256 texture of 8x8 squares "
     "repeated 15 times each way, trilinear, so that minification and the mip levels show; not culled",
     build_mipmap_plane},
    {"transparency",
     "the lecture's transparency: two opaque spheres before an opaque backdrop, then three overlapping "
     "half-transparent panes (red, green, blue, alpha 0.5) over each, blended SRC_ALPHA, ONE_MINUS_SRC_ALPHA "
     "without depth writes: on the left back to front (right), on the right front to back (wrong: order "
     "matters); not culled",
     build_transparency},
    {"phong-vs-gouraud",
     "the lecture's point that Gouraud shading misses highlights: the same 16x8 sphere (phong-vs-gouraud:NxM) "
     "twice, Blinn-Phong lit per vertex and interpolated on the left, lit per pixel by the shading unit from the "
     "interpolated normal, light and view directions on the right; back faces culled",
     build_phong_vs_gouraud, phong_vs_gouraud_tessellated},
    {"npr",
     "toon shading (NPR) by the shading unit: a torus and a sphere in two tones (N.L > 0.5: kd, else kd / 2) "
     "with a black outline where |N.V| < 0.2, before a pale backdrop; back faces culled",
     build_npr},
    {"snakes",
     "the lecture's homework: three snakes writhing on procedural sand, Bezier-swept bodies with elliptic "
     "profiles, ellipsoid heads and eyes, Gray-Scott skins (spots, stripes, maze) shaded per pixel with white "
     "specular; at t = 0 (`rastersim animate` for the animation, period 12 s); back faces culled",
     build_snakes, nullptr, snakes_scene, kSnakesPeriod},
    {"flag",
     "the lecture's waving flag: the 60x40 Flag surface, its phase a full turn every 2 s (`rastersim animate`), "
     "a checkerboard modulated by per-pixel Blinn-Phong light, before a dark backdrop; not culled",
     build_flag, nullptr, flag_scene, kFlagPeriod},
};

// A scene name, perhaps with a tessellation level: "sphere" or "sphere:256x128".
struct SceneName {
  std::string base;
  int N = 0, M = 0;  // 0: the scene's own tessellation
};

SceneName split_scene_name(const std::string& name) {
  const size_t colon = name.find(':');
  if (colon == std::string::npos) return {name};
  SceneName n{name.substr(0, colon)};
  const std::string level = name.substr(colon + 1);
  const size_t x = level.find('x');
  auto number = [&](const std::string& t) {
    if (t.empty() || t.size() > 4 || t.find_first_not_of("0123456789") != std::string::npos) return 0;
    return std::stoi(t);
  };
  if (x != std::string::npos) {
    n.N = number(level.substr(0, x));
    n.M = number(level.substr(x + 1));
  }
  if (n.N < 1 || n.M < 1 || n.N > 4096 || n.M > 4096)
    throw std::invalid_argument("bad tessellation level '" + level + "' in scene '" + name +
                                "' (want NAME:NxM with N and M in 1..4096, e.g. sphere:64x32)");
  return n;
}

const SceneInfo& find_scene(const std::string& full_name) {
  const SceneName sn = split_scene_name(full_name);
  const std::string& name = sn.base;
  for (const SceneInfo& s : kScenes) {
    if (name != s.name) continue;
    if (sn.N && !s.tessellated) {
      std::string which;
      for (const SceneInfo& t : kScenes)
        if (t.tessellated) which += (which.empty() ? "" : ", ") + std::string(t.name);
      throw std::invalid_argument("scene '" + name + "' has no tessellation level to set (scenes with one: " +
                                  which + ")");
    }
    return s;
  }
  std::string valid;
  for (const SceneInfo& s : kScenes) valid += (valid.empty() ? "" : ", ") + std::string(s.name);
  throw std::invalid_argument("unknown scene '" + name + "' (valid scenes: " + valid + ")");
}

void check_viewport(int width, int height) {
  if (width < 1 || width > 4096 || height < 1 || height > 4096) {
    throw std::invalid_argument("viewport " + std::to_string(width) + "x" + std::to_string(height) +
                                " out of range: each side must be in 1..4096");
  }
}

}  // namespace

std::vector<std::string> scene_names() {
  std::vector<std::string> names;
  for (const SceneInfo& s : kScenes) names.emplace_back(s.name);
  return names;
}

std::string default_scene_name() { return kScenes[0].name; }

std::string scene_description(const std::string& name) {
  const SceneName sn = split_scene_name(name);
  const std::string d = find_scene(name).description;
  return sn.N ? d + "; here tessellated " + std::to_string(sn.N) + "x" + std::to_string(sn.M) : d;
}

double scene_period(const std::string& name) { return find_scene(name).period; }

ClipStream build_scene_at(const std::string& name, int width, int height, double t) {
  const SceneInfo& info = find_scene(name);
  check_viewport(width, height);
  if (!info.at_time) {
    if (t != 0.0) throw std::invalid_argument("scene '" + name + "' is not animated: only t = 0");
    return build_scene(name, width, height);
  }
  return info.at_time(width, height, t).Render(width, height);
}

ClipStream build_scene(const std::string& name, int width, int height, double t) {
  const SceneInfo& info = find_scene(name);
  check_viewport(width, height);
  if (!(t >= 0.0 && t <= kSceneTimeMax))
    throw std::invalid_argument("scene '" + name + "': time " + std::to_string(t) + " s outside [0, " +
                                std::to_string(int(kSceneTimeMax)) + "]");
  const SceneName sn = split_scene_name(name);
  if (sn.N) {
    try {
      return info.tessellated(width, height, sn.N, sn.M).Render(width, height);
    } catch (const SceneFileError& e) {
      throw std::invalid_argument("scene '" + name + "': " + e.what());
    }
  }
  if (info.at_time) return info.at_time(width, height, t).Render(width, height);
  return info.build(width, height);
}

namespace {

// A built-in scene's file (scenes/NAME.json, embedded at build time), read.
std::string file_label(const std::string& name) { return "scenes/" + name + ".json"; }
// Sets the tessellation of every tessellated object (0 x 0: the file's).
void tessellate(SceneDesc& d, int N, int M) {
  if (N < 1 || M < 1) return;
  for (ObjectDesc& o : d.objects)
    if (o.geometry.kind != GeometryDesc::Kind::Mesh) o.tessellation = {N, M};
}
Scene from_file(const std::string& name, int width, int height, int N = 0, int M = 0, double t = 0.0) {
  check_viewport(width, height);
  SceneDesc d = builtin_scene_desc(name);
  tessellate(d, N, M);
  return instantiate(d, t, width, height, file_label(name));
}

}  // namespace

std::vector<std::string> builtin_scene_file_names() {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < detail::kBuiltinSceneFileCount; ++k) names.emplace_back(detail::kBuiltinSceneFiles[k].name);
  return names;
}

std::string builtin_scene_file(const std::string& name) {
  for (std::size_t k = 0; k < detail::kBuiltinSceneFileCount; ++k)
    if (name == detail::kBuiltinSceneFiles[k].name) return detail::kBuiltinSceneFiles[k].text;
  std::string list;
  for (const std::string& n : builtin_scene_file_names()) list += (list.empty() ? "" : ", ") + n;
  const bool generated = std::any_of(std::begin(kScenes), std::end(kScenes),
                                     [&](const SceneInfo& s) { return name == s.name; });
  throw std::invalid_argument(generated ? "scene '" + name + "' is a clip-space stream generated in code, not a scene file (scene files: " + list + ")"
                                        : "no built-in scene file '" + name + "' (scene files: " + list + ")");
}

SceneDesc builtin_scene_desc(const std::string& name) {
  return parse_scene_file(builtin_scene_file(name), file_label(name));
}

Scene sphere_scene(int width, int height, int N, int M) { return from_file("sphere", width, height, N, M); }
Scene mesh_scene(int width, int height) { return from_file("mesh", width, height); }
Scene clip_stress_scene(int width, int height) { return from_file("clip-stress", width, height); }
Scene zfight_scene(int width, int height) { return from_file("zfight", width, height); }
Scene textured_scene(int width, int height, int N, int M) { return from_file("textured", width, height, N, M); }

Scene mipmap_plane_scene(int width, int height, fmt::tex_filter_e filter, bool affine) {
  check_viewport(width, height);
  SceneDesc d = builtin_scene_desc("mipmap-plane");
  for (ObjectDesc& o : d.objects)
    if (o.texture) {
      o.texture->filter = filter;
      o.texture->affine = affine;
    }
  return instantiate(d, 0.0, width, height, file_label("mipmap-plane"));
}

Scene transparency_scene(int width, int height) { return from_file("transparency", width, height); }
Scene phong_vs_gouraud_scene(int width, int height, int N, int M) {
  return from_file("phong-vs-gouraud", width, height, N, M);
}
Scene npr_scene(int width, int height) { return from_file("npr", width, height); }
Scene snakes_scene(int width, int height, double t) { return from_file("snakes", width, height, 0, 0, t); }
Scene flag_scene(int width, int height, double t) { return from_file("flag", width, height, 0, 0, t); }

}  // namespace rs
