// The exact side of secondary rays (docs/secondary.md): the exact primary hit point
// p* = o + t* d on the reported triangle's plane, the exact line E(s) = p* + s w a
// secondary ray should follow, and what E meets. Nothing here is rounded: every sign and
// every comparison of parameters is made with exact rationals on the float inputs.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "geometry/ray.h"
#include "geometry/triangle.h"
#include "geometry/vec3.h"

namespace wtcheck::oracle {

// What E meets, from the exact primary hit point of `primary` on `hit_tri`.
struct SecondaryTruth {
  // p* lies in the closed hit triangle (its plane is not parallel to the ray, the triangle
  // is not degenerate). When false nothing below is set.
  bool on_triangle = false;
  // sign(w . n), n = (B - A) x (C - A) of the hit triangle: the side E leaves into; 0 when
  // w lies in the plane.
  int leave_side = 0;
  // Per candidate: its closed triangle contains p* (the surface at the spawn point).
  std::vector<char> at_point;
  // Per candidate: E meets the closed triangle at some s > 0 (candidates at_point excluded).
  std::vector<char> meets;
  // Per candidate: E meets it at the least such s (every candidate at that s).
  std::vector<char> first;
  bool any_first = false;
};

// `candidates` must hold every triangle E may meet (the caller prunes with a margin).
SecondaryTruth secondary_truth(const Ray& primary, const Triangle& hit_tri, const Vec3f& w,
                               std::span<const Triangle> candidates);

// Whether `tri` meets the start path of `spawned`: from p* (of `primary` on `hit_tri`) to
// the spawned origin o', then on to o' + tnear w, the stretch of the ideal secondary ray
// the policy moves the start past. Exact, on closed segments.
bool meets_start_path(const Ray& primary, const Triangle& hit_tri, const Triangle& tri, const Ray& spawned);

// sign((p - A) . n), n = (B - A) x (C - A): the side of the triangle's plane p lies on.
int plane_side(const Triangle& tri, const Vec3f& p);

// p* rounded to double coordinate by coordinate (for pruning); nullopt when the ray is
// parallel to the plane or the triangle is degenerate.
std::optional<Vec3d> exact_hit_point_estimate(const Ray& primary, const Triangle& tri);

// Whether p* lies in the box [p_hat - delta, p_hat + delta] (exact), and the largest
// |p_hat_k - p*_k| / delta_k over the axes (rounded; +inf when some delta_k is 0 and the
// error is not). nullopt when p* does not exist (parallel or degenerate).
struct HitPointCheck {
  bool inside = false;
  double ratio = 0.0;
};
std::optional<HitPointCheck> check_hit_point(const Ray& primary, const Triangle& tri, const Vec3f& p_hat,
                                             const Vec3d& delta);

}  // namespace wtcheck::oracle
