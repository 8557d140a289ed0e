// Hard cases for testing the oracle itself: exponent gaps, subnormals, exact
// vertex and edge hits, parallel and coplanar rays, degenerate triangles and
// range boundaries, mixed with the campaign generators. Test-only.
#pragma once

#include <cmath>
#include <cstdint>

#include "generators/generator.h"
#include "generators/rng.h"
#include "geometry/case.h"

namespace wtcheck::testing {

inline Vec3f grid(Rng& r, int range, int exp) {
  auto g = [&] { return std::ldexp(float(r.integer(-range, range)), exp); };
  return Vec3f(g(), g(), g());
}

inline Vec3f nonzero_grid(Rng& r, int range, int exp) {
  Vec3f v;
  do v = grid(r, range, exp);
  while (v == Vec3f());
  return v;
}

inline Vec3f uniform(Rng& r, double lo, double hi) {
  return Vec3f(float(r.uniform(lo, hi)), float(r.uniform(lo, hi)), float(r.uniform(lo, hi)));
}

inline constexpr int kRecipes = 10;

inline Case adversarial_case(std::uint64_t seed, std::uint64_t index) {
  Rng r = case_rng(seed, "adversarial", index);
  const int recipe = int(index % kRecipes);
  Case c;
  c.generator = "adversarial";
  c.seed = seed;
  c.index = index;
  Triangle t;
  switch (recipe) {
    case 0:
      return all_generators()[0].make(seed, index);
    case 1:
      return all_generators()[1].make(seed, index);
    case 2: {  // exponent gaps: the triangle and the origin live at unrelated scales
      const int ks = int(r.integer(-120, 120)), ko = int(r.integer(-120, 120));
      const Vec3f off = std::ldexp(1.0f, ko) * uniform(r, -1, 1);
      for (int v = 0; v < 3; ++v) t[v] = off + std::ldexp(1.0f, ks) * uniform(r, -1, 1);
      c.ray.org = std::ldexp(1.0f, int(r.integer(-120, 120))) * uniform(r, -1, 1);
      c.ray.dir = (t[0] + t[1]) - c.ray.org;
      if (!all_finite(c.ray.dir) || c.ray.dir == Vec3f()) c.ray.dir = uniform(r, -1, 1);
      break;
    }
    case 3: {  // subnormals: everything on the grid 2^-149 Z, or mixed with O(1) values
      for (int v = 0; v < 3; ++v) t[v] = grid(r, 64, -149);
      c.ray.org = r.coin() ? grid(r, 64, -149) : uniform(r, -1, 1);
      c.ray.dir = r.coin() ? nonzero_grid(r, 64, -149) : (t[0] - c.ray.org);
      if (c.ray.dir == Vec3f()) c.ray.dir = Vec3f(0, 0, 1);
      break;
    }
    case 4: {  // a ray exactly through a vertex
      for (int v = 0; v < 3; ++v) t[v] = grid(r, 256, -8);
      const Vec3f dir = nonzero_grid(r, 256, -8);
      c.ray.org = t[int(r.integer(0, 2))] - std::ldexp(1.0f, int(r.integer(0, 3))) * dir;
      c.ray.dir = dir;
      break;
    }
    case 5: {  // exactly parallel, sometimes coplanar
      for (int v = 0; v < 3; ++v) t[v] = grid(r, 256, -8);
      c.ray.dir = t[1] - t[0];
      if (c.ray.dir == Vec3f()) c.ray.dir = Vec3f(1, 0, 0);
      c.ray.org = r.coin() ? t[2] - c.ray.dir : grid(r, 256, -8);
      break;
    }
    case 6: {  // degenerate: coincident or exactly collinear vertices
      t[0] = grid(r, 256, -8);
      const Vec3f e = grid(r, 64, -8);
      t[1] = t[0] + e;
      t[2] = r.coin() ? t[0] : t[0] + float(r.integer(-3, 3)) * e;
      c.ray.org = grid(r, 256, -8);
      c.ray.dir = t[1] - c.ray.org;
      if (c.ray.dir == Vec3f()) c.ray.dir = Vec3f(0, 1, 0);
      break;
    }
    case 7: {  // huge and tiny coordinates side by side
      for (int v = 0; v < 3; ++v)
        for (int k = 0; k < 3; ++k) t[v][k] = float(r.uniform(-1, 1) * (r.coin() ? 1e30 : 1e-30));
      c.ray.org = Vec3f(float(r.uniform(-1, 1) * 1e30), float(r.uniform(-1, 1) * 1e-30),
                        float(r.uniform(-1, 1)));
      c.ray.dir = t[int(r.integer(0, 2))] - c.ray.org;
      if (!all_finite(c.ray.dir) || c.ray.dir == Vec3f()) c.ray.dir = Vec3f(1, 1, 1);
      break;
    }
    case 8: {  // range boundaries: the hit is exactly at t = 2
      for (int v = 0; v < 3; ++v) t[v] = grid(r, 256, -8);
      const Vec3f p = std::ldexp(1.0f, -2) * (t[0] + t[1] + t[2] + t[0]);  // inside, on the grid
      c.ray.dir = nonzero_grid(r, 256, -8);
      c.ray.org = p - 2.0f * c.ray.dir;
      const int w = int(r.integer(0, 3));
      c.ray.tnear = w == 1 ? 2.0f : w == 2 ? 1.5f : 0.0f;
      c.ray.tfar = w == 0 ? 2.0f : w == 3 ? 2.5f : INFINITY;
      break;
    }
    default: {  // the origin exactly in the triangle's plane (t = 0)
      for (int v = 0; v < 3; ++v) t[v] = grid(r, 256, -8);
      c.ray.org = t[0] + (t[1] - t[0]) + (t[2] - t[0]);
      c.ray.dir = nonzero_grid(r, 256, -8);
      break;
    }
  }
  c.triangles.push_back(t);
  return c;
}

}  // namespace wtcheck::testing
