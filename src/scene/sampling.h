// Directions the scene effects sample, from a case RNG.
#pragma once

#include <cmath>

#include "bvh/bvh.h"
#include "generators/rng.h"
#include "geometry/ray.h"
#include "geometry/vec3.h"

namespace wtcheck {

// A uniformly random unit direction (rejection from the cube, in double).
inline Vec3d random_direction(Rng& r) {
  for (;;) {
    const double x = r.uniform(-1, 1), y = r.uniform(-1, 1), z = r.uniform(-1, 1);
    const double l2 = x * x + y * y + z * z;
    if (l2 > 1e-4 && l2 <= 1.0) {
      const double l = std::sqrt(l2);
      return Vec3d(x / l, y / l, z / l);
    }
  }
}

// A ray from a uniform point of the scene's box grown by a tenth of its size on every side
// (inside or outside a closed mesh), in a uniformly random direction, over (0, inf).
inline Ray ray_from_grown_box(const Bvh& bvh, Rng& r) {
  const Aabb& b = bvh.bounds();
  Vec3f org;
  for (int k = 0; k < 3; ++k) {
    const double lo = b.lo[k], hi = b.hi[k], pad = 0.1 * (hi - lo);
    org[k] = float(r.uniform(lo - pad, hi + pad));
  }
  const Vec3d d = random_direction(r);
  return Ray{org, Vec3f(float(d[0]), float(d[1]), float(d[2])), 0.0f, INFINITY};
}

inline Vec3f to_float(const Vec3d& v) { return Vec3f(float(v[0]), float(v[1]), float(v[2])); }
inline Vec3d to_double(const Vec3f& v) { return Vec3d(v[0], v[1], v[2]); }

}  // namespace wtcheck
