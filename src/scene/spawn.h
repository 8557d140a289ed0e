// Spawn policies: where a secondary ray starts from a primary hit (docs/secondary.md).
//  - none: the origin at the computed hit point p, tnear 0;
//  - tmin:X: the origin at p, tnear X;
//  - tmin_scaled:X: the origin at p, tnear X (1 + max_k |p_k|);
//  - normal_bound: p moved along the unit geometric normal, towards the side the ray
//    leaves into, by sum_k |n_k| delta_k (delta: the kernel's hit-point bound), each
//    moved coordinate then rounded one float further away (pbrt-v4's rule); tnear 0;
//  - ulps:N: each coordinate moved by int(N n_k) units in the last place of its integer
//    representation, or by n_k / 65536 when |p_k| < 1/32 (Wachter and Binder); tnear 0.
// Parsing errors are InputErrors naming the file and field.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "geometry/ray.h"
#include "geometry/vec3.h"

namespace wtcheck {

struct SpawnPolicy {
  enum class Kind { none, tmin, tmin_scaled, normal_bound, ulps } kind = Kind::none;
  double x = 0.0;        // tmin, tmin_scaled: the offset (finite, >= 0)
  std::uint32_t n = 0;   // ulps: the integer offset scale
  std::string text;      // as written: "tmin:1e-4"
  bool needs_bound() const { return kind == Kind::normal_bound; }
};

// "none", "tmin:X", "tmin_scaled:X", "normal_bound", "ulps:N"; throws InputError(source,
// field) for an unknown policy, an offset that is negative, not finite or does not parse.
SpawnPolicy parse_spawn_policy(std::string_view text, const std::string& source, const std::string& field);

// What a renderer knows at the hit: the computed point, the unit geometric normal in
// float (any orientation), the secondary direction, and the kernel's bound (normal_bound).
struct SpawnInput {
  Vec3f p;
  Vec3f normal;
  Vec3f dir;
  std::optional<Vec3d> bound;
};

// The secondary ray over (tnear, +inf); nullopt when the policy needs a bound the kernel
// did not give, or the offset is not finite.
std::optional<Ray> spawn_ray(const SpawnPolicy& policy, const SpawnInput& in);

}  // namespace wtcheck
