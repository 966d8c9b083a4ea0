#include "host/scenes.hpp"

#include "host/bezier_sweep.hpp"
#include "host/height_field.hpp"
#include "host/reaction_diffusion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace rs {
namespace {

struct SceneInfo {
  const char* name;
  const char* description;
  ClipStream (*build)(int width, int height);
  // For a scene of one tessellated surface: the scene at N x M ("NAME:NxM").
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

ClipStream build_scene(const std::string& name, int width, int height) {
  const SceneInfo& info = find_scene(name);
  check_viewport(width, height);
  const SceneName sn = split_scene_name(name);
  if (sn.N) return info.tessellated(width, height, sn.N, sn.M).Render(width, height);
  return info.build(width, height);
}

Scene sphere_scene(int width, int height, int N, int M) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = true;

  Object sphere;
  sphere.geometry = std::make_shared<Sphere>(glm::vec3(0.0f), 1.0f, N, M);
  // The lecture's sphere has its poles on z; turn them onto y (up), so that
  // the camera sees the sphere from the side with the north pole on top.
  sphere.transform.rotAxis = {1.0f, 0.0f, 0.0f};
  sphere.transform.rotAngle = -std::numbers::pi_v<float> / 2.0f;
  sphere.material.kd = {0.85f, 0.35f, 0.15f};
  sphere.material.ks = {0.6f, 0.6f, 0.6f};
  sphere.material.ka = sphere.material.kd;
  sphere.material.shine = 40.0f;
  scene.objects.push_back(sphere);

  // Slightly above and to the right, looking at the centre.
  Camera& cam = scene.camera;
  cam.wEye = {1.2f, 1.5f, 3.5f};
  cam.wLookat = {0.0f, 0.0f, 0.0f};
  cam.wVup = {0.0f, 1.0f, 0.0f};
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  cam.fp = 1.0f;
  cam.bp = 10.0f;
  // The sphere's silhouette seen from distance d subtends tan θ = r/√(d²−r²)
  // around the view axis; choose the fov so that the silhouette's diameter is
  // half of the screen's smaller side.
  const float d = glm::length(cam.wEye - cam.wLookat);
  const float tan_theta = 1.0f / std::sqrt(d * d - 1.0f);
  cam.fov = 2.0f * std::atan(tan_theta / (0.5f * std::min(1.0f, cam.asp)));

  scene.light.La = {0.15f, 0.15f, 0.15f};
  scene.light.Le = {1.0f, 1.0f, 1.0f};
  scene.light.wLightPos = {-4.0f, 5.0f, 6.0f, 1.0f};
  return scene;
}

Scene mesh_scene(int width, int height) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = false;

  Object sphere;
  sphere.geometry = std::make_shared<Sphere>(glm::vec3(0.0f), 1.0f, 40, 20);
  sphere.transform.rotAxis = {1.0f, 0.5f, 0.2f};
  sphere.transform.rotAngle = 0.35f;
  sphere.transform.pos = {-1.4f, 0.1f, 0.0f};
  sphere.material.kd = {0.2f, 0.5f, 0.85f};
  sphere.material.ks = {0.5f, 0.5f, 0.5f};
  sphere.material.ka = sphere.material.kd;
  sphere.material.shine = 50.0f;
  scene.objects.push_back(sphere);

  // Tilted so that the hole is visible and the ring overlaps itself in depth.
  Object torus;
  torus.geometry = std::make_shared<Torus>(0.9f, 0.35f, 48, 24);
  torus.transform.rotAxis = {1.0f, 0.3f, 0.0f};
  torus.transform.rotAngle = 0.8f;
  torus.transform.pos = {1.5f, -0.1f, 0.0f};
  torus.material.kd = {0.85f, 0.75f, 0.2f};
  torus.material.ks = {0.4f, 0.4f, 0.4f};
  torus.material.ka = torus.material.kd;
  torus.material.shine = 30.0f;
  scene.objects.push_back(torus);

  Camera& cam = scene.camera;
  cam.wEye = {0.0f, 1.5f, 7.0f};
  cam.wLookat = {0.0f, 0.0f, 0.0f};
  cam.wVup = {0.0f, 1.0f, 0.0f};
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  cam.fp = 3.0f;
  cam.bp = 12.0f;
  cam.fov = fitting_fov(scene, 0.9f);

  scene.light.La = {0.15f, 0.15f, 0.15f};
  scene.light.Le = {1.0f, 1.0f, 1.0f};
  scene.light.wLightPos = {3.0f, 6.0f, 8.0f, 1.0f};
  return scene;
}

Scene clip_stress_scene(int width, int height) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = false;

  // Slightly rolled and looking a little down and to the right, so that no
  // plane of the scene lines up with a clipping plane.
  Camera& cam = scene.camera;
  cam.wEye = {0.0f, 0.5f, 0.0f};
  cam.wLookat = {0.3f, 0.35f, -1.0f};
  cam.wVup = {0.1f, 1.0f, 0.0f};
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  cam.fov = 75.0f * std::numbers::pi_v<float> / 180.0f;
  cam.fp = 0.05f;
  cam.bp = 30.0f;
  // The camera basis (as Camera::V builds it): forward, right, up.
  const glm::vec3 fwd = glm::normalize(cam.wLookat - cam.wEye);
  const glm::vec3 right = glm::normalize(glm::cross(cam.wVup, -fwd));
  const glm::vec3 up = glm::cross(-fwd, right);

  // A coarse dome around the eye (off centre, tilted): its triangles span
  // tens of degrees, so they cross the guard-band planes at the screen's
  // edges and the near plane beside the eye, and half of them lie behind it.
  // Scale -1 turns the normals inwards, so the inside is lit.
  Object dome;
  dome.geometry = std::make_shared<Sphere>(glm::vec3(0.0f), 20.0f, 16, 8);
  dome.transform.scale = {-1.0f, -1.0f, -1.0f};
  dome.transform.rotAxis = {1.0f, 0.0f, 0.5f};
  dome.transform.rotAngle = 0.3f;
  dome.transform.pos = {0.7f, 0.0f, -1.3f};
  dome.material.kd = {0.35f, 0.55f, 0.85f};
  dome.material.ks = {0.2f, 0.2f, 0.2f};
  dome.material.ka = {0.5f, 0.65f, 0.9f};
  dome.material.shine = 10.0f;
  scene.objects.push_back(dome);

  // The ground: 12x12 quads of 10 units, from 60 behind the eye to 60 in
  // front (past the far plane at 30), 1.3 below the eye.
  Object ground;
  ground.geometry = std::make_shared<Flag>(120.0f, 120.0f, 0.0f, 1.0f, 0.0f, 12, 12);
  ground.transform.rotAxis = {1.0f, 0.0f, 0.0f};
  ground.transform.rotAngle = -std::numbers::pi_v<float> / 2.0f;  // +z normal -> +y
  ground.transform.pos = {-60.0f, -0.8f, 60.0f};
  ground.material.kd = {0.45f, 0.6f, 0.25f};
  ground.material.ks = {0.1f, 0.1f, 0.1f};
  ground.material.ka = ground.material.kd;
  ground.material.shine = 5.0f;
  scene.objects.push_back(ground);

  // A thin torus, axis vertical, whose tube passes 0.01 beside the eye
  // (inside the near distance): it sweeps across the view from behind the
  // eye on the right, through the corners of the view volume.
  Object torus;
  torus.geometry = std::make_shared<Torus>(1.2f, 0.15f, 36, 12);
  torus.transform.rotAxis = {1.0f, 0.0f, 0.0f};
  torus.transform.rotAngle = -std::numbers::pi_v<float> / 2.0f;
  {
    // Centre 1.36 from the eye, 60 degrees right of the view axis and 0.05
    // below: the centre circle passes 0.16 from the eye, the tube 0.01.
    const float a = 60.0f * std::numbers::pi_v<float> / 180.0f;
    const glm::vec3 flat_fwd = glm::normalize(glm::vec3(fwd.x, 0.0f, fwd.z));
    const glm::vec3 flat_right = glm::normalize(glm::vec3(right.x, 0.0f, right.z));
    torus.transform.pos = cam.wEye + 1.36f * (std::cos(a) * flat_fwd + std::sin(a) * flat_right);
  }
  torus.material.kd = {0.85f, 0.55f, 0.2f};
  torus.material.ks = {0.6f, 0.6f, 0.6f};
  torus.material.ka = torus.material.kd;
  torus.material.shine = 30.0f;
  scene.objects.push_back(torus);

  // A tiny sphere centred on the near plane, low and to the left: the near
  // plane cuts it in half.
  Object pebble;
  pebble.geometry = std::make_shared<Sphere>(glm::vec3(0.0f), 0.012f, 12, 6);
  pebble.transform.pos = cam.wEye + cam.fp * fwd - 0.02f * right - 0.012f * up;
  pebble.material.kd = {0.8f, 0.2f, 0.6f};
  pebble.material.ks = {0.5f, 0.5f, 0.5f};
  pebble.material.ka = pebble.material.kd;
  pebble.material.shine = 20.0f;
  scene.objects.push_back(pebble);

  scene.light.La = {0.25f, 0.25f, 0.25f};
  scene.light.Le = {1.0f, 1.0f, 1.0f};
  scene.light.wLightPos = {3.0f, 8.0f, 2.0f, 1.0f};
  return scene;
}

Scene zfight_scene(int width, int height) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = false;

  // 20 above the ground, looking 15 degrees down, rolled a little (so that the
  // bands run slanted); the horizon is in view.
  Camera& cam = scene.camera;
  const float down = 15.0f * std::numbers::pi_v<float> / 180.0f;
  cam.wEye = {0.0f, 20.0f, 0.0f};
  cam.wLookat = cam.wEye + glm::vec3(0.0f, -std::sin(down), -std::cos(down));
  cam.wVup = {0.15f, 1.0f, 0.0f};
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  cam.fov = 50.0f * std::numbers::pi_v<float> / 180.0f;
  // fp/bp = 1e-5: the lecture's warning. Window depth is about 1 - fp/s at
  // distance s, so one UNORM24 step spans 2^-24 s^2 / fp = 6e-6 s^2 along the
  // ray (0.06 at s = 100). The planes' separation along a ray at angle t
  // below the horizon is gap / sin t = gap s / 20: about one depth step at
  // s = 60 (a little below the screen's middle), less further away, where
  // the rounding of the vertex depths (and of the host's float transform,
  // about as large) decides which plane wins: stripes.
  cam.fp = 0.01f;
  cam.bp = 1000.0f;

  // Two ground planes 0.007 apart, 4000 x 4000 (past the far plane),
  // tessellated differently (16x16 and 15x15 quads) so that their triangles
  // do not line up. Red (below) first, then blue (above), which wins wherever
  // the depth test can tell them apart.
  const float gap = 0.007f;
  auto ground = [&](float y, int n, const glm::vec3& kd) {
    Object o;
    o.geometry = std::make_shared<Flag>(4000.0f, 4000.0f, 0.0f, 1.0f, 0.0f, n, n);
    o.transform.rotAxis = {1.0f, 0.0f, 0.0f};
    o.transform.rotAngle = -std::numbers::pi_v<float> / 2.0f;  // +z normal -> +y
    o.transform.pos = {-2000.0f, y, 100.0f};
    o.material.kd = kd;
    o.material.ks = {0.0f, 0.0f, 0.0f};
    o.material.ka = kd;
    o.material.shine = 1.0f;
    return o;
  };
  scene.objects.push_back(ground(0.0f, 16, {0.9f, 0.15f, 0.1f}));
  scene.objects.push_back(ground(gap, 15, {0.1f, 0.25f, 0.95f}));

  scene.light.La = {0.3f, 0.3f, 0.3f};
  scene.light.Le = {0.8f, 0.8f, 0.8f};
  scene.light.wLightPos = {0.3f, 1.0f, 0.2f, 0.0f};  // directional, from above
  return scene;
}

Scene textured_scene(int width, int height, int N, int M) {
  Scene scene = sphere_scene(width, height, N, M);
  Object& sphere = scene.objects.front();
  // A light surface, so that the modulation shows the texture lit as the sphere is.
  sphere.material.kd = {0.9f, 0.9f, 0.9f};
  sphere.material.ka = sphere.material.kd;
  sphere.material.ks = {0.3f, 0.3f, 0.3f};
  // 16 squares around (u), 8 from pole to pole (v): square texels on the equator.
  scene.textures.push_back(
      std::make_shared<const host::Texture>(host::checker_texture(9, 8, 32, 0xFF2060E0u, 0xFFF0F0F0u)));
  sphere.texture.combine = fmt::tex_combine_e::TexModulate;
  sphere.texture.texture = 0;
  sphere.texture.filter = fmt::tex_filter_e::TexTrilinear;
  sphere.texture.wrap_u = fmt::tex_wrap_e::WrapRepeat;
  sphere.texture.wrap_v = fmt::tex_wrap_e::WrapClampToEdge;
  return scene;
}

Scene mipmap_plane_scene(int width, int height, fmt::tex_filter_e filter, bool affine) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = false;
  scene.attrs = {"depth"};  // TexReplace: the texel is the colour
  Camera& cam = scene.camera;
  cam.wEye = {0.0f, 1.0f, 0.0f};
  cam.wLookat = {0.0f, 0.75f, -4.0f};  // a few degrees down: the horizon near the top
  cam.wVup = {0.0f, 1.0f, 0.0f};
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  cam.fov = 60.0f * std::numbers::pi_v<float> / 180.0f;
  cam.fp = 0.1f;
  cam.bp = 400.0f;

  // 300 x 300 in front of the eye (from 2 behind it), 8x8 quads (the clipper takes the far ones).
  Object ground;
  ground.geometry = std::make_shared<Flag>(300.0f, 300.0f, 0.0f, 1.0f, 0.0f, 8, 8);
  ground.transform.rotAxis = {1.0f, 0.0f, 0.0f};
  ground.transform.rotAngle = -std::numbers::pi_v<float> / 2.0f;  // +z normal -> +y
  ground.transform.pos = {-150.0f, 0.0f, 2.0f};
  ground.material.kd = {1.0f, 1.0f, 1.0f};
  ground.material.ka = ground.material.kd;
  ground.material.ks = {0.0f, 0.0f, 0.0f};
  ground.uv_scale = {15.0f, 15.0f};
  ground.texture.combine = fmt::tex_combine_e::TexReplace;
  ground.texture.texture = 0;
  ground.texture.filter = filter;
  ground.texture.affine = affine;
  scene.objects.push_back(ground);
  scene.textures.push_back(
      std::make_shared<const host::Texture>(host::checker_texture(8, 8, 8, 0xFF202020u, 0xFFE8E8E8u)));
  scene.light.La = {1.0f, 1.0f, 1.0f};
  scene.light.Le = {0.0f, 0.0f, 0.0f};
  return scene;
}

Scene transparency_scene(int width, int height) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = false;
  Camera& cam = scene.camera;
  cam.wEye = {0.0f, 0.8f, 7.0f};
  cam.wLookat = {0.0f, 0.0f, 0.0f};
  cam.wVup = {0.0f, 1.0f, 0.0f};
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  cam.fp = 1.0f;
  cam.bp = 20.0f;
  // 2 x 2.2 high at the spheres' depth on the smaller side; the backdrop fills the view.
  cam.fov = 2.0f * std::atan(2.2f / (7.6f * std::min(1.0f, cam.asp)));
  scene.light.La = {0.4f, 0.4f, 0.4f};
  scene.light.Le = {0.8f, 0.8f, 0.8f};
  scene.light.wLightPos = {-0.3f, 0.4f, 1.0f, 0.0f};  // directional, from the upper left behind the eye

  // Opaque first: the backdrop and the spheres, with depth writes.
  Object backdrop;
  backdrop.geometry = std::make_shared<Flag>(12.0f, 8.0f, 0.0f, 1.0f, 0.0f, 4, 4);
  backdrop.transform.pos = {-6.0f, -4.0f, -2.0f};
  backdrop.material.kd = {0.55f, 0.55f, 0.6f};
  backdrop.material.ka = backdrop.material.kd;
  backdrop.material.ks = {0.0f, 0.0f, 0.0f};
  scene.objects.push_back(backdrop);
  for (const float side : {-1.0f, 1.0f}) {
    Object sphere;
    sphere.geometry = std::make_shared<Sphere>(glm::vec3(side * 1.5f, 0.0f, -0.6f), 0.75f, 24, 12);
    sphere.material.kd = {0.9f, 0.6f, 0.1f};
    sphere.material.ka = sphere.material.kd;
    sphere.material.ks = {0.5f, 0.5f, 0.5f};
    sphere.material.shine = 30.0f;
    scene.objects.push_back(sphere);
  }
  // Then the panes: blended, depth-tested against the opaque objects, no depth writes.
  const glm::vec3 kd[3] = {{1.0f, 0.1f, 0.1f}, {0.1f, 1.0f, 0.1f}, {0.1f, 0.2f, 1.0f}};
  for (const float side : {-1.0f, 1.0f}) {
    for (int k = 0; k < 3; ++k) {
      const int i = side < 0.0f ? k : 2 - k;  // left: back (i = 0) to front; right: front to back
      Object pane;
      pane.geometry = std::make_shared<Flag>(1.1f, 1.1f, 0.0f, 1.0f, 0.0f, 2, 2);
      // Centred on the sphere as the eye sees it (x scaled by the depth), each a little up and right.
      const float z = 0.3f + 0.5f * float(i);
      const float cx = side * 1.5f * (cam.wEye.z - z) / (cam.wEye.z + 0.6f) + 0.3f * float(i - 1);
      pane.transform.pos = {cx - 0.55f, 0.25f * float(i - 1) - 0.55f, z};
      pane.material.kd = kd[i];
      pane.material.ka = kd[i];
      pane.material.ks = {0.0f, 0.0f, 0.0f};
      pane.material.alpha = 0.5f;
      pane.blend = BlendDraw::alpha();
      pane.depth_write = false;
      scene.objects.push_back(pane);
    }
  }
  return scene;
}

namespace {

// A camera at eye looking at the origin, fov so that a half-height of h at
// the origin fills the smaller side.
Camera look_at_origin(int width, int height, glm::vec3 eye, float h) {
  Camera cam;
  cam.wEye = eye;
  cam.wLookat = {0.0f, 0.0f, 0.0f};
  cam.wVup = {0.0f, 1.0f, 0.0f};
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  cam.fp = 1.0f;
  cam.bp = 20.0f;
  cam.fov = 2.0f * std::atan(h / (glm::length(eye) * std::min(1.0f, cam.asp)));
  return cam;
}

}  // namespace

Scene phong_vs_gouraud_scene(int width, int height, int N, int M) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = true;
  scene.camera = look_at_origin(width, height, {0.0f, 0.0f, 8.0f}, 1.4f);
  scene.light.La = {0.2f, 0.2f, 0.2f};
  scene.light.Le = {1.0f, 1.0f, 1.0f};
  // A point light up and to the left, so that each highlight falls inside a face of the 16 x 8 sphere.
  scene.light.wLightPos = {-3.0f, 3.5f, 6.0f, 1.0f};
  for (const float side : {-1.0f, 1.0f}) {
    Object sphere;
    sphere.geometry = std::make_shared<Sphere>(glm::vec3(0.0f), 1.0f, N, M);
    sphere.transform.pos = {side * 1.15f, 0.0f, 0.0f};
    sphere.transform.rotAxis = {1.0f, 0.0f, 0.0f};
    sphere.transform.rotAngle = -std::numbers::pi_v<float> / 2.0f;  // poles on y
    sphere.material.kd = {0.8f, 0.3f, 0.1f};
    sphere.material.ka = sphere.material.kd;
    sphere.material.ks = {0.8f, 0.8f, 0.8f};
    sphere.material.shine = 60.0f;
    sphere.shading = side < 0.0f ? fmt::shade_mode_e::ShadeGouraud : fmt::shade_mode_e::ShadePhong;
    scene.objects.push_back(sphere);
  }
  return scene;
}

Scene npr_scene(int width, int height) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = true;
  scene.camera = look_at_origin(width, height, {0.0f, 1.5f, 7.0f}, 1.9f);
  scene.light.La = {1.0f, 1.0f, 1.0f};
  scene.light.Le = {1.0f, 1.0f, 1.0f};
  scene.light.wLightPos = {-2.0f, 3.0f, 4.0f, 0.0f};  // directional
  // A pale backdrop (Gouraud, lit by the ambient term alone), so that the black outlines show.
  Object backdrop;
  backdrop.geometry = std::make_shared<Flag>(14.0f, 9.0f, 0.0f, 1.0f, 0.0f, 2, 2);
  backdrop.transform.pos = {-7.0f, -4.5f, -2.5f};
  backdrop.material.ka = {0.92f, 0.9f, 0.85f};
  backdrop.material.kd = {0.0f, 0.0f, 0.0f};
  backdrop.material.ks = {0.0f, 0.0f, 0.0f};
  scene.objects.push_back(backdrop);
  Object torus;
  torus.geometry = std::make_shared<Torus>(0.9f, 0.35f, 48, 24);
  torus.transform.pos = {-1.3f, 0.0f, 0.0f};
  torus.transform.rotAxis = {1.0f, 0.2f, 0.0f};
  torus.transform.rotAngle = 1.0f;
  torus.material.kd = {0.2f, 0.6f, 1.0f};
  torus.shading = fmt::shade_mode_e::ShadeToon;
  scene.objects.push_back(torus);
  Object sphere;
  sphere.geometry = std::make_shared<Sphere>(glm::vec3(0.0f), 0.8f, 32, 16);
  sphere.transform.pos = {1.4f, 0.0f, 0.0f};
  sphere.material.kd = {1.0f, 0.75f, 0.2f};
  sphere.shading = fmt::shade_mode_e::ShadeToon;
  scene.objects.push_back(sphere);
  return scene;
}

Scene snakes_scene(int width, int height, double t) {
  check_viewport(width, height);
  Scene scene;
  scene.cull_back = true;
  scene.leave_out_unseen = true;
  Camera& cam = scene.camera;
  cam.wEye = {0.0f, 3.4f, 4.6f};
  cam.wLookat = {0.0f, 0.0f, -0.1f};
  cam.wVup = {0.0f, 1.0f, 0.0f};
  cam.asp = static_cast<float>(width) / static_cast<float>(height);
  cam.fov = 55.0f * std::numbers::pi_v<float> / 180.0f;
  cam.fp = 1.0f;
  cam.bp = 40.0f;
  scene.light.La = {0.35f, 0.33f, 0.3f};
  scene.light.Le = {1.0f, 0.97f, 0.9f};
  scene.light.wLightPos = {-0.5f, 1.0f, 0.4f, 0.0f};  // the sun, high on the left

  // The sand: low dunes, lit per vertex (it needs no more).
  const auto sand = std::make_shared<HeightField>(glm::vec2(-14.0f, -20.0f), glm::vec2(28.0f, 26.0f),
                                                  HeightField::dune_waves(0.12, 2.5, 4, 7), 56, 52);
  Object ground;
  ground.geometry = sand;
  ground.material.kd = {0.86f, 0.72f, 0.48f};
  ground.material.ka = ground.material.kd;
  ground.material.ks = {0.0f, 0.0f, 0.0f};
  scene.objects.push_back(ground);

  // Three snakes: where each lies, which way it heads, its skin.
  struct Snake {
    glm::vec2 at;
    float heading;  // radians about y
    host::GrayScottParams skin;
    uint32_t c0, c1;  // the skin's two colours (RGBA8, R in bits 7:0)
    double periods[4];
  };
  const Snake snakes[3] = {
      {{-2.9f, 0.6f}, 0.3f, host::gray_scott_spots(11), 0xFF1E5A2Au, 0xFF7FD8A0u, {3.0, 4.0, 6.0, 12.0}},
      {{1.2f, -1.3f}, -0.5f, host::gray_scott_stripes(12), 0xFF20307Au, 0xFF60C8F0u, {4.0, 3.0, 12.0, 6.0}},
      {{2.2f, 1.0f}, 2.6f, host::gray_scott_maze(13), 0xFF603018u, 0xFFE0B070u, {6.0, 12.0, 4.0, 3.0}},
  };
  for (size_t k = 0; k < 3; ++k) {
    const Snake& sn = snakes[k];
    scene.textures.push_back(std::make_shared<const host::Texture>(host::gray_scott_texture(7, sn.skin, sn.c0, sn.c1)));
    const float ch = std::cos(sn.heading), shd = std::sin(sn.heading);
    auto world = [&](float x, float z) { return glm::vec2(sn.at.x + ch * x - shd * z, sn.at.y + shd * x + ch * z); };
    // The spine's control points along the body (local x from -1.5 to 1.5), each on a closed curve: a
    // sideways swing of its own period and phase (every period divides kSnakesPeriod).
    std::array<glm::vec3, 4> control;
    for (int i = 0; i < 4; ++i) {
      const double w = 2.0 * std::numbers::pi * t / sn.periods[i] + 1.7 * double(i) + double(k);
      const float x = -2.0f + 4.0f / 3.0f * float(i) + 0.2f * float(std::sin(w));
      const float z = (i % 2 ? 0.9f : -0.9f) * float(std::cos(w));
      const glm::vec2 p = world(x, z);
      control[size_t(i)] = {p.x, float(sand->height(p.x, p.y)) + 0.16f, p.y};
    }
    auto body = std::make_shared<BezierSweep>(control, std::array<float, 4>{0.13f, 0.20f, 0.20f, 0.16f},
                                              std::array<float, 4>{0.17f, 0.28f, 0.28f, 0.22f},
                                              glm::vec3(0.0f, 1.0f, 0.0f), 64, 16);
    Object snake;
    snake.geometry = body;
    snake.material.ks = {0.7f, 0.7f, 0.7f};
    snake.material.ka = {0.6f, 0.6f, 0.6f};
    snake.material.shine = 40.0f;
    snake.shading = fmt::shade_mode_e::ShadePhong;
    snake.texture.combine = fmt::tex_combine_e::TexReplace;  // kd from the skin
    snake.texture.texture = k;
    snake.texture.filter = fmt::tex_filter_e::TexTrilinear;
    snake.uv_scale = {3.0f, 1.0f};
    scene.objects.push_back(snake);

    // The head at the spine's end (u = 1), along its tangent; two eyes on its sides.
    const BezierSweep::Frame f = body->frame(1.0);
    const glm::vec3 tip(f.point), fwd(glm::normalize(glm::vec3(float(f.tangent.x), 0.0f, float(f.tangent.z))));
    const glm::vec3 side(-fwd.z, 0.0f, fwd.x);
    const float yaw = std::atan2(-fwd.z, fwd.x);  // +x of the head onto fwd
    Object head;
    head.geometry = std::make_shared<Ellipsoid>(glm::vec3(0.0f), glm::vec3(0.38f, 0.19f, 0.27f), 20, 10);
    head.transform.rotAxis = {0.0f, 1.0f, 0.0f};
    head.transform.rotAngle = yaw;
    head.transform.pos = tip + 0.15f * fwd + glm::vec3(0.0f, 0.03f, 0.0f);
    const uint32_t c = sn.c0;
    head.material.kd = {float(c & 255) / 255.0f, float((c >> 8) & 255) / 255.0f, float((c >> 16) & 255) / 255.0f};
    head.material.ka = head.material.kd;
    head.material.ks = {0.7f, 0.7f, 0.7f};
    head.material.shine = 40.0f;
    head.shading = fmt::shade_mode_e::ShadePhong;
    scene.objects.push_back(head);
    for (const float s : {-1.0f, 1.0f}) {
      Object eye;
      eye.geometry = std::make_shared<Ellipsoid>(glm::vec3(0.0f), glm::vec3(0.065f, 0.065f, 0.065f), 8, 4);
      eye.transform.pos = head.transform.pos + 0.18f * fwd + 0.17f * s * side + glm::vec3(0.0f, 0.09f, 0.0f);
      eye.material.kd = {0.05f, 0.05f, 0.05f};
      eye.material.ka = eye.material.kd;
      eye.material.ks = {1.0f, 1.0f, 1.0f};
      eye.material.shine = 80.0f;
      eye.shading = fmt::shade_mode_e::ShadePhong;
      scene.objects.push_back(eye);
    }
  }
  return scene;
}

}  // namespace rs
