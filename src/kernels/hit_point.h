// The hit point a renderer computes from a kernel's t, p = o + t d in float, and the
// hit-point error bound a kernel claims for it (docs/hit_point.md): a box around p that
// holds the exact point p* = o + t* d where the exact ray meets the triangle's plane.
#pragma once

#include <optional>

#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "geometry/vec3.h"

namespace wtcheck {

// fl(o_k + fl(t d_k)) on each axis.
inline Vec3f ray_hit_point(const Ray& ray, float t) {
  Vec3f p;
  for (int k = 0; k < 3; ++k) {
    const float m = t * ray.dir[k];
    p[k] = ray.org[k] + m;
  }
  return p;
}

// A kernel's claimed bound: the half-widths delta_k of the box around ray_hit_point(ray, t)
// for the t it reported on `tri`; nullopt where it claims none for this hit (the
// determinant is not bounded away from 0, or a value is not finite).
using HitPointBound = std::optional<Vec3d> (*)(const Ray& ray, const Triangle& tri, float t);

// The watertight family's bound (every fallback mode, both hit rules): running error terms
// of the translation, shear, edge functions, determinant, T and t = T / det.
std::optional<Vec3d> watertight_hit_point_bound(const Ray& ray, const Triangle& tri, float t);

// Moller-Trumbore's bound in `Real` (float or double): the errors of the edges, the two
// cross products, det = e1 . (d x e2), T = e2 . (s x e1) and t = T / det.
template <class Real>
std::optional<Vec3d> moller_trumbore_hit_point_bound(const Ray& ray, const Triangle& tri, float t);

// The Plucker kernel's bound: its t comes from the plane equation, n . (a - o) / (n . d)
// with n = (b - a) x (c - a), whatever its edge tests decided.
template <class Real>
std::optional<Vec3d> plucker_hit_point_bound(const Ray& ray, const Triangle& tri, float t);

}  // namespace wtcheck
