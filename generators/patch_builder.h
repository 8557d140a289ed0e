// Helpers shared by the generator families: indexed patches placed by a rigid
// transform (each vertex rounded to float once, so shared vertices stay bitwise
// equal), random directions and frames, and rays aimed at points, exactly where
// floats allow.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "generators/rng.h"
#include "geometry/case.h"

namespace wtcheck::gen {

struct IndexedPatch {
  std::vector<Vec3d> vertices;
  std::vector<std::array<int, 3>> faces;
};

inline Vec3d normalize(const Vec3d& v) {
  const double l = std::sqrt(dot(v, v));
  return l > 0 ? (1.0 / l) * v : Vec3d(0, 0, 1);
}

inline Vec3d unit_vector(Rng& r) {
  for (;;) {
    const Vec3d v(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
    const double l2 = dot(v, v);
    if (l2 > 1e-6 && l2 <= 1.0) return (1.0 / std::sqrt(l2)) * v;
  }
}

// A random orthonormal frame (u, v, w).
struct Frame {
  Vec3d u, v, w;
  Vec3d to_world(const Vec3d& p) const { return p[0] * u + p[1] * v + p[2] * w; }
};
inline Frame random_frame(Rng& r) {
  const Vec3d w = unit_vector(r);
  const Vec3d u = normalize(cross(w, std::fabs(w[0]) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0)));
  return {u, cross(w, u), w};
}

inline Vec3f to_float(const Vec3d& p) { return Vec3f(float(p[0]), float(p[1]), float(p[2])); }

// Places the patch: world = offset + scale * frame(local); rounds each vertex once.
inline std::vector<Vec3f> place(const IndexedPatch& p, const Frame& f, double scale, const Vec3d& offset) {
  std::vector<Vec3f> out;
  out.reserve(p.vertices.size());
  for (const Vec3d& v : p.vertices) out.push_back(to_float(offset + scale * f.to_world(v)));
  return out;
}

inline void emit(const IndexedPatch& p, const std::vector<Vec3f>& placed, Case& c) {
  for (const auto& f : p.faces) c.triangles.push_back(Triangle{{placed[f[0]], placed[f[1]], placed[f[2]]}});
}

// A hub patch: vertex 0 is the hub, rim vertices around it on the unit circle (angles
// jittered by up to `jitter` of a step), lifted by fold * U(-1, 1). A fan has k rim
// vertices and closes its k triangles around the hub (a full turn); otherwise k + 1 rim
// vertices carry k triangles over three quarters of a turn (k = 2: an edge pair sharing
// the edge from the hub to rim vertex 2). Every vertex is used by some triangle.
inline IndexedPatch hub_patch(Rng& r, bool fan, int k, double jitter, double fold) {
  IndexedPatch p;
  p.vertices.push_back(Vec3d(0, 0, 0));
  const double turn = fan ? 2 * M_PI : 0.75 * M_PI;
  for (int i = 0; i < (fan ? k : k + 1); ++i) {
    const double th = turn * (i + r.uniform(-jitter, jitter)) / k;
    p.vertices.push_back(Vec3d(std::cos(th), std::sin(th), fold * r.uniform(-1, 1)));
  }
  for (int i = 0; i < k; ++i) p.faces.push_back({0, 1 + i, fan ? 1 + (i + 1) % k : 2 + i});
  return p;
}

// A ray from `origin` towards `target` (both already floats).
inline Ray ray_towards(const Vec3f& origin, const Vec3f& target) {
  Ray r;
  r.org = origin;
  r.dir = target - origin;
  if (r.dir == Vec3f()) r.dir = Vec3f(0, 0, 1);
  return r;
}

// Whether o + d == p exactly in real arithmetic, for floats o, d, p.
inline bool passes_exactly(const Vec3f& o, const Vec3f& d, const Vec3f& p) {
  for (int k = 0; k < 3; ++k) {
    const double s = double(o[k]) + double(d[k]);
    const double bv = s - double(o[k]);
    const double err = (double(o[k]) - (s - bv)) + (double(d[k]) - bv);
    if (err != 0.0 || s != double(p[k])) return false;
  }
  return true;
}

// A ray whose line passes exactly through the float point `p`: o + 1 * d = p. Each
// origin coordinate is drawn from [p_k / 2, 2 p_k] (any value when p_k = 0), so by
// Sterbenz's lemma d_k = p_k - o_k is computed exactly. The price is that the origin
// lies in p's own octant box, near p when p is near the world origin.
// `spread` (at most 0.5) bounds the relative move of each coordinate: o_k = p_k (1 + s),
// |s| <= spread.
inline Ray ray_exactly_through(const Vec3f& p, Rng& r, double spread = 0.5, double free_scale = 4.0) {
  Ray ray;
  for (int k = 0; k < 3; ++k)
    ray.org[k] = p[k] == 0.0f ? float(r.uniform(-free_scale, free_scale))
                              : float(double(p[k]) * (1.0 + r.uniform(-spread, spread)));
  ray.dir = p - ray.org;
  if (ray.dir == Vec3f()) {
    ray.org[2] = p[2] == 0.0f ? 1.0f : p[2] * 2.0f;
    ray.dir = p - ray.org;
  }
  return ray;
}

// A point at `distance` from `target` in a random direction.
inline Vec3d around(const Vec3d& target, double distance, Rng& r) { return target + distance * unit_vector(r); }

inline Vec3d to_double(const Vec3f& p) { return Vec3d(p); }

// A uniform random point of the triangle (barycentric), in double.
inline Vec3d point_in(const Triangle& t, Rng& r, double margin = 0.0) {
  double a, b;
  do {
    a = r.uniform(margin, 1.0);
    b = r.uniform(margin, 1.0);
  } while (a + b > 1.0 - margin);
  return (1.0 - a - b) * Vec3d(t[0]) + a * Vec3d(t[1]) + b * Vec3d(t[2]);
}

// Raises 10 to a uniform exponent in [lo, hi].
inline double log_uniform(Rng& r, double lo, double hi) { return std::pow(10.0, r.uniform(lo, hi)); }

}  // namespace wtcheck::gen
