// Shared by the scene tests: observations printed, double/float points, rays just above a UV sphere's pole,
// and our kernels as BVH tracers.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <memory>
#include <utility>
#include <vector>

#include "bvh/bvh.h"
#include "bvh/traversal.h"
#include "kernels/registry.h"
#include "scene/tracer.h"

#include "generators/rng.h"
#include "geometry/ray.h"
#include "geometry/vec3.h"

namespace wtcheck::scene_test {

// Numbers the tests observe, printed so a run documents them.
inline void observe(const std::string& what) { std::cout << "[ observed ] " << what << "\n"; }
inline Vec3d d(const Vec3f& v) { return Vec3d(v); }
inline double norm(const Vec3d& v) { return std::sqrt(dot(v, v)); }

inline Vec3f f(const Vec3d& v) { return Vec3f(float(v[0]), float(v[1]), float(v[2])); }

// Rays one to four float ulps above the north pole of a UV sphere at the origin, nearly
// horizontal: above every box (so candidate_leaves, which only has to keep the
// triangles the ray meets, keeps nothing), yet inside the band of the pole's fan.
inline std::vector<Ray> rays_over_the_pole(int n) {
  Rng r(3);
  std::vector<Ray> rays;
  for (int i = 0; i < n; ++i) {
    const float z = 1.0f + float(r.integer(1, 4)) * 0x1p-23f;
    const double ang = r.uniform(0, 2 * M_PI);
    const Vec3f dir(float(std::cos(ang)), float(std::sin(ang)), float(r.uniform(-1e-7, 1e-7)));
    rays.push_back(Ray{Vec3f(-dir[0], -dir[1], z), dir, 0.0f, INFINITY});
  }
  return rays;
}

struct Tracers {
  std::vector<std::unique_ptr<SceneTracer>> owned;
  std::vector<const SceneTracer*> list;
};

inline Tracers tracers(const Bvh& bvh, const std::vector<std::pair<const char*, TraversalKind>>& which) {
  Tracers t;
  for (const auto& [k, kind] : which) {
    const KernelInfo* info = find_kernel(k);
    EXPECT_NE(info, nullptr) << k;
    t.owned.push_back(make_bvh_tracer(bvh, *info, kind));
    t.list.push_back(t.owned.back().get());
  }
  return t;
}

}  // namespace wtcheck::scene_test
