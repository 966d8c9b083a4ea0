#include "reference/ideal.hpp"
#include "host/stop.hpp"

#include "rs_formats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <typeinfo>

namespace rs {

// ---------------------------------------------------------------------------
// Real roots of polynomials
// ---------------------------------------------------------------------------

namespace {

double horner(std::span<const double> c, double t) {
  double v = 0.0;
  for (size_t k = c.size(); k-- > 0;) v = v * t + c[k];
  return v;
}

// The root of the monotone polynomial c on [a, b], where p(a) and p(b) have
// opposite signs: Newton steps from the better end, kept inside the bracket
// (a bisection step whenever Newton would leave it), until the bracket
// cannot shrink any more in double precision.
double refine_root(std::span<const double> c, std::span<const double> dc, double a, double b) {
  double fa = horner(c, a);
  double t = 0.5 * (a + b);
  for (int it = 0; it < 400; ++it) {
    const double ft = horner(c, t);
    if (ft == 0.0) return t;
    if ((ft < 0.0) == (fa < 0.0)) {
      a = t;
      fa = ft;
    } else {
      b = t;
    }
    const double mid = 0.5 * (a + b);
    if (mid <= a || mid >= b) break;  // a and b are neighbouring doubles
    const double d = horner(dc, t);
    double next = d != 0.0 ? t - ft / d : mid;
    if (!(next > a && next < b)) next = mid;
    t = next;
  }
  // The end where |p| is smaller.
  return std::abs(horner(c, a)) <= std::abs(horner(c, b)) ? a : b;
}

}  // namespace

std::vector<double> real_roots(std::span<const double> c, double lo, double hi) {
  size_t n = c.size();
  while (n > 0 && c[n - 1] == 0.0) --n;  // leading zeros lower the degree
  if (n > 9) throw std::invalid_argument("real_roots: degree above 8");
  std::vector<double> roots;
  if (n <= 1 || !(lo <= hi)) return roots;  // a constant: no isolated roots
  c = c.first(n);
  std::vector<double> dc(n - 1);
  for (size_t k = 1; k < n; ++k) dc[k - 1] = double(k) * c[k];

  // Breakpoints: lo, the derivative's roots inside (lo, hi), hi. Between two
  // of them the polynomial is monotone, so it has at most one root there.
  std::vector<double> br{lo};
  for (double r : real_roots(dc, lo, hi))
    if (r > br.back() && r < hi) br.push_back(r);
  br.push_back(hi);

  auto add = [&](double r) {
    if (roots.empty() || r > roots.back()) roots.push_back(r);
  };
  for (size_t k = 0; k + 1 < br.size(); ++k) {
    const double a = br[k], b = br[k + 1];
    const double fa = horner(c, a), fb = horner(c, b);
    if (fa == 0.0) {
      add(a);
    } else if (fb != 0.0 && (fa < 0.0) != (fb < 0.0)) {
      add(refine_root(c, dc, a, b));
    }
  }
  if (horner(c, hi) == 0.0) add(hi);
  return roots;
}

// ---------------------------------------------------------------------------
// Analytic surfaces
// ---------------------------------------------------------------------------

namespace {

// The roots of a t^2 + 2 b t + c in [t_min, t_max], ascending, without the
// cancellation of the textbook formula.
std::vector<double> quadratic_roots(double a, double b, double c, double t_min, double t_max) {
  std::vector<double> out;
  const double disc = b * b - a * c;
  if (disc < 0.0 || a == 0.0) return out;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  double r0 = q / a, r1 = q != 0.0 ? c / q : r0;
  if (r0 > r1) std::swap(r0, r1);
  for (double r : {r0, r1})
    if (r >= t_min && r <= t_max && (out.empty() || r > out.back())) out.push_back(r);
  return out;
}

}  // namespace

AnalyticSphere::AnalyticSphere(glm::dvec3 center, double radius) : center_(center), radius_(radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("AnalyticSphere: radius must be > 0");
}

std::vector<SurfaceHit> AnalyticSphere::intersect(const Ray& ray, double t_min, double t_max) const {
  const glm::dvec3 oc = ray.o - center_;
  std::vector<SurfaceHit> out;
  for (double t : quadratic_roots(glm::dot(ray.d, ray.d), glm::dot(oc, ray.d),
                                  glm::dot(oc, oc) - radius_ * radius_, t_min, t_max))
    out.push_back({t, glm::normalize(oc + t * ray.d)});
  return out;
}

AnalyticEllipsoid::AnalyticEllipsoid(glm::dvec3 center, glm::dvec3 radii) : center_(center), radii_(radii) {
  if (!(radii.x > 0.0 && radii.y > 0.0 && radii.z > 0.0))
    throw std::invalid_argument("AnalyticEllipsoid: every radius must be > 0");
}

std::vector<SurfaceHit> AnalyticEllipsoid::intersect(const Ray& ray, double t_min, double t_max) const {
  // In coordinates scaled by 1 / radii the ellipsoid is the unit sphere; t is unchanged.
  const glm::dvec3 o = (ray.o - center_) / radii_, d = ray.d / radii_;
  std::vector<SurfaceHit> out;
  for (double t : quadratic_roots(glm::dot(d, d), glm::dot(o, d), glm::dot(o, o) - 1.0, t_min, t_max)) {
    const glm::dvec3 p = o + t * d;              // on the unit sphere
    out.push_back({t, glm::normalize(p / radii_)});  // gradient of the implicit form
  }
  return out;
}

AnalyticPlane::AnalyticPlane(glm::dvec3 origin, glm::dvec3 e1, glm::dvec3 e2)
    : origin_(origin), e1_(e1), e2_(e2), n_(glm::cross(e1, e2)) {
  if (!(glm::dot(n_, n_) > 0.0)) throw std::invalid_argument("AnalyticPlane: edges must span a plane");
  n_ = glm::normalize(n_);
}

std::vector<SurfaceHit> AnalyticPlane::intersect(const Ray& ray, double t_min, double t_max) const {
  const double dn = glm::dot(ray.d, n_);
  if (dn == 0.0) return {};  // parallel: no crossing (a ray in the plane sees it edge-on)
  const double t = glm::dot(origin_ - ray.o, n_) / dn;
  if (!(t >= t_min && t <= t_max)) return {};
  // Parallelogram coordinates (a, b) of the hit by Cramer's rule on e1, e2.
  const glm::dvec3 q = ray.o + t * ray.d - origin_;
  const glm::dvec3 n = glm::cross(e1_, e2_);
  const double nn = glm::dot(n, n);
  const double a = glm::dot(glm::cross(q, e2_), n) / nn;
  const double b = glm::dot(glm::cross(e1_, q), n) / nn;
  if (a < 0.0 || a > 1.0 || b < 0.0 || b > 1.0) return {};
  return {{t, n_}};
}

AnalyticTorus::AnalyticTorus(double R, double r) : R_(R), r_(r) {
  if (!(r > 0.0 && R > r)) throw std::invalid_argument("AnalyticTorus: need 0 < r < R");
}

std::vector<SurfaceHit> AnalyticTorus::intersect(const Ray& ray, double t_min, double t_max) const {
  // A unit direction: t in units of length, converted back at the end.
  const double len = glm::length(ray.d);
  const glm::dvec3 d = ray.d / len;
  // Restrict to the bounding sphere |p| = R + r and move the origin to its entry.
  const std::vector<double> bs =
      quadratic_roots(1.0, glm::dot(ray.o, d), glm::dot(ray.o, ray.o) - (R_ + r_) * (R_ + r_), -INFINITY, INFINITY);
  if (bs.size() < 2) return {};
  const double lo = std::max(bs[0], t_min * len), hi = std::min(bs[1], t_max * len);
  if (!(lo <= hi)) return {};
  const double t0 = bs[0];
  const glm::dvec3 o = ray.o + t0 * d;
  // (t^2 + 2 H t + G)^2 - 4 R^2 ((ox + t dx)^2 + (oy + t dy)^2), with
  // H = o.d and G = o.o + R^2 - r^2 (|d| = 1).
  const double H = glm::dot(o, d), G = glm::dot(o, o) + R_ * R_ - r_ * r_;
  const double R2 = 4.0 * R_ * R_;
  const double c[5] = {G * G - R2 * (o.x * o.x + o.y * o.y),
                       4.0 * H * G - 2.0 * R2 * (o.x * d.x + o.y * d.y),
                       4.0 * H * H + 2.0 * G - R2 * (d.x * d.x + d.y * d.y),
                       4.0 * H,
                       1.0};
  std::vector<SurfaceHit> out;
  for (double s : real_roots(c, lo - t0, hi - t0)) {
    const glm::dvec3 p = o + s * d;
    // Outward normal: from the nearest point of the tube's centre circle.
    const double rho = std::hypot(p.x, p.y);
    const glm::dvec3 centre = rho > 0.0 ? glm::dvec3(p.x * R_ / rho, p.y * R_ / rho, 0.0) : glm::dvec3(R_, 0.0, 0.0);
    out.push_back({(s + t0) / len, glm::normalize(p - centre)});
  }
  return out;
}

AnalyticFlag::AnalyticFlag(double W, double H, double D, double K, double phase)
    : W_(W), H_(H), D_(D), K_(K), phase_(phase) {
  if (!(W > 0.0 && H > 0.0)) throw std::invalid_argument("AnalyticFlag: need W, H > 0");
}

std::vector<SurfaceHit> AnalyticFlag::intersect(const Ray& ray, double t_min, double t_max) const {
  const double pi = std::numbers::pi;
  // Clip t to the slab box [0, W] x [0, H] x [-|D|, |D|] (a little wider in z: a ray along a crest).
  double lo = t_min, hi = t_max;
  const double zb = std::abs(D_) * (1.0 + 1e-12) + 1e-300;
  const double box_lo[3] = {0.0, 0.0, -zb}, box_hi[3] = {W_, H_, zb};
  for (int a = 0; a < 3; ++a) {
    if (ray.d[a] == 0.0) {
      if (ray.o[a] < box_lo[a] || ray.o[a] > box_hi[a]) return {};
      continue;
    }
    double t0 = (box_lo[a] - ray.o[a]) / ray.d[a], t1 = (box_hi[a] - ray.o[a]) / ray.d[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  if (!(lo <= hi)) return {};
  const double a0 = K_ * pi * ray.o.x / W_ + phase_, a1 = K_ * pi * ray.d.x / W_;  // theta(t) = a0 + a1 t
  auto f = [&](double t) { return ray.o.z + t * ray.d.z - D_ * std::sin(a0 + a1 * t); };
  auto df = [&](double t) { return ray.d.z - D_ * a1 * std::cos(a0 + a1 * t); };
  // The root of g in [l, r] where g(l), g(r) differ in sign: Newton steps kept inside the bracket, else bisection.
  auto solve = [](const auto& g, const auto& dg, double l, double r) {
    double gl = g(l);
    double t = 0.5 * (l + r);
    for (int it = 0; it < 200 && l < r; ++it) {
      const double gt = g(t);
      if (gt == 0.0) return t;
      if ((gt < 0.0) == (gl < 0.0)) {
        l = t;
        gl = gt;
      } else {
        r = t;
      }
      const double d = dg(t);
      double next = d != 0.0 ? t - gt / d : 0.5 * (l + r);
      if (!(next > l && next < r)) next = 0.5 * (l + r);
      if (next == t || (r - l) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(l), std::abs(r)))
        return next;
      t = next;
    }
    return 0.5 * (l + r);
  };
  // Split [lo, hi] where sin(theta) = 0: theta = k pi.
  std::vector<double> cuts = {lo};
  if (a1 != 0.0 && D_ != 0.0) {
    const double th_lo = a0 + a1 * lo, th_hi = a0 + a1 * hi;
    const double k0 = std::ceil(std::min(th_lo, th_hi) / pi), k1 = std::floor(std::max(th_lo, th_hi) / pi);
    for (double k = k0; k <= k1; k += 1.0) {
      const double t = (k * pi - a0) / a1;
      if (t > lo && t < hi) cuts.push_back(t);
    }
    std::sort(cuts.begin(), cuts.end());
  }
  cuts.push_back(hi);
  std::vector<double> roots;
  auto add_root = [&](double t) {
    if (roots.empty() || t > roots.back()) roots.push_back(t);
  };
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double l = cuts[i], r = cuts[i + 1];
    // f' is monotone on [l, r]: its sign change, if any, is f's extremum m.
    std::vector<double> pieces = {l};
    const double dl = df(l), dr = df(r);
    if ((dl < 0.0) != (dr < 0.0) && dl != 0.0 && dr != 0.0) {
      const double m = solve(df, [&](double t) { return D_ * a1 * a1 * std::sin(a0 + a1 * t); }, l, r);
      pieces.push_back(m);
      if (f(m) == 0.0) add_root(m);  // tangent
    }
    pieces.push_back(r);
    for (size_t j = 0; j + 1 < pieces.size(); ++j) {
      const double pl = pieces[j], pr = pieces[j + 1];
      const double fl = f(pl), fr = f(pr);
      if (fl == 0.0) add_root(pl);
      if ((fl < 0.0) != (fr < 0.0) && fl != 0.0 && fr != 0.0) add_root(solve(f, df, pl, pr));
      if (fr == 0.0 && j + 2 == pieces.size() && i + 2 == cuts.size()) add_root(pr);
    }
  }
  std::vector<SurfaceHit> out;
  for (double t : roots) {
    const glm::dvec3 p = ray.o + t * ray.d;
    if (p.x < 0.0 || p.x > W_ || p.y < 0.0 || p.y > H_) continue;
    // The flag's normal, d r/du x d r/dv with u = x / W: (-K pi H cos(theta) D, 0, W H).
    const double th = K_ * pi * p.x / W_ + phase_;
    out.push_back({t, glm::normalize(glm::dvec3(-K_ * pi * H_ * std::cos(th) * D_, 0.0, W_ * H_))});
  }
  return out;
}

std::unique_ptr<AnalyticSurface> analytic_surface(const Geometry& geometry) {
  if (const auto* s = dynamic_cast<const Sphere*>(&geometry))
    return std::make_unique<AnalyticSphere>(glm::dvec3(s->center), double(s->radius));
  if (const auto* t = dynamic_cast<const Torus*>(&geometry))
    return std::make_unique<AnalyticTorus>(double(t->R), double(t->r));
  if (const auto* f = dynamic_cast<const Flag*>(&geometry))
    return std::make_unique<AnalyticFlag>(double(f->W), double(f->H), double(f->D), double(f->K), double(f->phase));
  throw std::invalid_argument(std::string("ideal renderer: no analytic form for geometry ") + typeid(geometry).name());
}

// ---------------------------------------------------------------------------
// The ideal frame
// ---------------------------------------------------------------------------

Ray camera_ray(const Camera& camera, int width, int height, double px, double py) {
  const glm::dmat4 inv = glm::inverse(camera.Pd() * camera.Vd());
  const double xn = 2.0 * px / width - 1.0, yn = 1.0 - 2.0 * py / height;
  const glm::dvec4 near = inv * glm::dvec4(xn, yn, -1.0, 1.0);
  const glm::dvec3 eye(camera.wEye);
  return {eye, glm::normalize(glm::dvec3(near) / near.w - eye)};
}

namespace {

struct PreparedObject {
  std::unique_ptr<AnalyticSurface> surface;
  glm::dmat4 M, Minv;
  const Material* material;
};

struct Sample {
  bool hit = false;
  double depth = 0.0;  // UNORM24 LSBs
  glm::dvec3 color{0.0};
  int object = -1;
};

class IdealTracer {
 public:
  IdealTracer(const Scene& scene, int width, int height, const IdealOptions& opt)
      : scene_(scene), width_(width), height_(height), opt_(opt), PV_(scene.camera.Pd() * scene.camera.Vd()),
        inv_PV_(glm::inverse(PV_)), eye_(scene.camera.wEye) {
    for (const Object& obj : scene.objects) {
      if (!obj.geometry) continue;
      objects_.push_back({analytic_surface(*obj.geometry), obj.transform.Md(), obj.transform.Minvd(), &obj.material});
    }
  }

  Sample trace(double px, double py) const {
    const double xn = 2.0 * px / width_ - 1.0, yn = 1.0 - 2.0 * py / height_;
    const glm::dvec4 near = inv_PV_ * glm::dvec4(xn, yn, -1.0, 1.0);
    const glm::dvec3 d = glm::normalize(glm::dvec3(near) / near.w - eye_);
    Sample best;
    double best_t = INFINITY;
    for (size_t k = 0; k < objects_.size(); ++k) {
      const PreparedObject& obj = objects_[k];
      // In object space; t is the same parameter (the direction is mapped, not renormalized).
      const Ray r{glm::dvec3(obj.Minv * glm::dvec4(eye_, 1.0)), glm::dvec3(obj.Minv * glm::dvec4(d, 0.0))};
      for (const SurfaceHit& h : obj.surface->intersect(r, 0.0, best_t)) {
        const glm::dvec3 wPos = eye_ + h.t * d;
        const glm::dvec4 clip = PV_ * glm::dvec4(wPos, 1.0);
        const double zn = clip.z / clip.w;
        if (!(clip.w > 0.0 && zn >= -1.0 && zn <= 1.0)) continue;  // clipped by near or far
        // World normal by the inverse transpose (see host/shading.cpp).
        const glm::dvec3 N = glm::normalize(glm::dvec3(glm::transpose(obj.Minv) * glm::dvec4(h.n, 0.0)));
        if (scene_.cull_back && glm::dot(N, d) > 0.0) continue;  // a back face
        if (h.t >= best_t) break;
        best_t = h.t;
        best.hit = true;
        best.object = int(k);
        best.depth = (zn + 1.0) / 2.0 * double((uint64_t(1) << fmt::DEPTH_BITS) - 1);
        const glm::dvec3 L = light_direction(scene_.light, glm::dvec4(wPos, 1.0));
        const glm::dvec3 V = glm::normalize(eye_ - wPos);
        best.color = blinn_phong(N, L, V, *obj.material, scene_.light);
        break;  // hits come ascending: the first kept one is the nearest of this object
      }
    }
    return best;
  }

  void row(int y, IdealFrame& f) const {
    const int S = opt_.samples_per_axis;
    for (int x = 0; x < width_; ++x) {
      const size_t i = size_t(y) * size_t(width_) + size_t(x);
      const Sample c = trace(x + 0.5, y + 0.5);
      f.centre_hit[i] = c.hit;
      f.centre_depth[i] = c.depth;
      f.centre_color[i] = c.hit ? c.color : opt_.background;
      f.centre_object[i] = c.object;
      int hits = 0;
      glm::dvec3 sum(0.0);
      for (int sy = 0; sy < S; ++sy)
        for (int sx = 0; sx < S; ++sx) {
          const Sample s = trace(x + (sx + 0.5) / S, y + (sy + 0.5) / S);
          hits += s.hit;
          sum += s.hit ? s.color : opt_.background;
        }
      f.coverage[i] = double(hits) / double(S * S);
      f.color[i] = sum / double(S * S);
    }
  }

 private:
  const Scene& scene_;
  int width_, height_;
  IdealOptions opt_;
  glm::dmat4 PV_, inv_PV_;
  glm::dvec3 eye_;
  std::vector<PreparedObject> objects_;
};

}  // namespace

IdealFrame empty_ideal_frame(int width, int height, int samples_per_axis) {
  IdealFrame f;
  f.width = width;
  f.height = height;
  f.samples_per_axis = samples_per_axis;
  const size_t n = size_t(width) * size_t(height);
  f.centre_hit.assign(n, 0);
  f.centre_depth.assign(n, 0.0);
  f.centre_color.assign(n, glm::dvec3(0.0));
  f.centre_object.assign(n, -1);
  f.coverage.assign(n, 0.0);
  f.color.assign(n, glm::dvec3(0.0));
  return f;
}

IdealFrame render_ideal(const Scene& scene, int width, int height, const IdealOptions& options) {
  if (width < 1 || height < 1 || width > 4096 || height > 4096)
    throw std::invalid_argument("render_ideal: viewport " + std::to_string(width) + "x" + std::to_string(height) +
                                " outside 1..4096");
  if (options.samples_per_axis < 1 || options.samples_per_axis > 64)
    throw std::invalid_argument("render_ideal: samples per axis must be 1..64");
  const IdealTracer tracer(scene, width, height, options);
  IdealFrame f = empty_ideal_frame(width, height, options.samples_per_axis);
  int threads = options.threads > 0 ? options.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, height);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      // A worker cannot throw to the caller: it stops at a row, and the
      // caller throws once all have.
      for (int y = t; y < height && !stop_requested(); y += threads) tracer.row(y, f);
    });
  for (std::thread& th : pool) th.join();
  throw_if_interrupted();
  return f;
}

namespace {

int64_t wrap_texel(fmt::tex_wrap_e mode, int64_t i, int64_t side) {
  switch (mode) {
    case fmt::tex_wrap_e::WrapClampToEdge: return std::clamp<int64_t>(i, 0, side - 1);
    case fmt::tex_wrap_e::WrapMirroredRepeat: {
      const int64_t m = ((i % (2 * side)) + 2 * side) % (2 * side);
      return m < side ? m : 2 * side - 1 - m;
    }
    default: return ((i % side) + side) % side;
  }
}

}  // namespace

std::vector<glm::dvec3> render_ideal_textured_planes(const Scene& scene, int width, int height, int samples_per_axis,
                                                     glm::dvec3 background) {
  if (width < 1 || height < 1 || width > 4096 || height > 4096 || samples_per_axis < 1 || samples_per_axis > 64)
    throw std::invalid_argument("render_ideal_textured_planes: bad viewport or sample count");
  struct Plane {
    glm::dmat4 Minv;
    double W, H;
    glm::dvec2 scale;
    const host::Texture* tex;
    TexDraw draw;
  };
  std::vector<Plane> planes;
  for (const Object& o : scene.objects) {
    const auto* flag = dynamic_cast<const Flag*>(o.geometry.get());
    if (!flag || flag->D != 0.0f || o.texture.combine != fmt::tex_combine_e::TexReplace ||
        o.texture.texture >= scene.textures.size() || !scene.textures[o.texture.texture])
      throw std::invalid_argument("render_ideal_textured_planes: every object must be a flat Flag drawn with "
                                  "TexReplace and a texture of the scene");
    planes.push_back({o.transform.Minvd(), double(flag->W), double(flag->H), glm::dvec2(o.uv_scale),
                      scene.textures[o.texture.texture].get(), o.texture});
  }
  const glm::dmat4 PV = scene.camera.Pd() * scene.camera.Vd();
  const glm::dvec3 eye(scene.camera.wEye);
  auto sample = [&](double px, double py) {
    const Ray ray = camera_ray(scene.camera, width, height, px, py);
    double best_t = INFINITY;
    glm::dvec3 c = background;
    for (const Plane& p : planes) {
      const glm::dvec3 o(p.Minv * glm::dvec4(ray.o, 1.0)), d(p.Minv * glm::dvec4(ray.d, 0.0));
      if (d.z == 0.0) continue;
      const double t = -o.z / d.z;
      if (!(t > 0.0 && t < best_t)) continue;
      const glm::dvec3 q = o + t * d;
      const double u = q.x / p.W, v = q.y / p.H;
      if (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0) continue;
      const glm::dvec4 clip = PV * glm::dvec4(eye + t * ray.d, 1.0);
      const double zn = clip.z / clip.w;
      if (!(clip.w > 0.0 && zn >= -1.0 && zn <= 1.0)) continue;
      const host::TexLevel& l0 = p.tex->levels.at(0);
      const int64_t x = wrap_texel(p.draw.wrap_u, int64_t(std::floor(u * p.scale.x * l0.w)), l0.w);
      const int64_t y = wrap_texel(p.draw.wrap_v, int64_t(std::floor(v * p.scale.y * l0.h)), l0.h);
      const uint32_t texel = l0.at(int(x), int(y));
      best_t = t;
      for (int k = 0; k < 3; ++k) c[k] = double((texel >> (8 * k)) & 0xFFu) / 255.0;
    }
    return c;
  };
  std::vector<glm::dvec3> out(size_t(width) * size_t(height));
  const int S = samples_per_axis;
  const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int th = 0; th < threads; ++th)
    pool.emplace_back([&, th] {
      for (int y = th; y < height && !stop_requested(); y += threads)  // as render_ideal's workers
        for (int x = 0; x < width; ++x) {
          glm::dvec3 sum(0.0);
          for (int sy = 0; sy < S; ++sy)
            for (int sx = 0; sx < S; ++sx) sum += sample(x + (sx + 0.5) / S, y + (sy + 0.5) / S);
          out[size_t(y) * size_t(width) + size_t(x)] = sum / double(S * S);
        }
    });
  for (std::thread& t : pool) t.join();
  throw_if_interrupted();
  return out;
}

}  // namespace rs
