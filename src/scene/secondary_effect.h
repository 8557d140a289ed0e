// The secondary_visibility effect (docs/secondary.md): primary rays from uniform points of
// the scene's box (inside or outside a closed mesh) in random directions; from each hit a
// tracer reports, a secondary ray in each declared direction, spawned with each declared
// policy (scene/spawn.h) and traced by the same tracer. The exact oracle judges every
// secondary ray against the exact line from the exact primary hit point p*.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bvh/bvh.h"
#include "oracle/secondary.h"
#include "scene/spawn.h"
#include "scene/tracer.h"

namespace wtcheck {

struct SecondaryDirection {
  enum class Kind { reflect, hemisphere, towards } kind = Kind::reflect;
  Vec3d point{0, 0, 0};  // towards
  std::string text;      // as written: "towards:0,10,0"
};
// "reflect", "hemisphere" or "towards:X,Y,Z"; throws InputError(source, field) otherwise.
SecondaryDirection parse_secondary_direction(const std::string& text, const std::string& source, const std::string& field);

// What secondary_visibility uses when a scene does not say (and `wtcheck peers`).
inline constexpr const char* kDefaultPolicies[] = {"none", "tmin:1e-4", "tmin_scaled:1e-6", "normal_bound", "ulps:256"};
inline constexpr const char* kDefaultDirections[] = {"reflect", "hemisphere"};
std::vector<SpawnPolicy> default_policies();
std::vector<SecondaryDirection> default_directions();

// What one secondary ray is, as judged.
enum class SecondaryFinding {
  none,         // judged correct
  self_hit,     // the tracer hit a triangle whose closed surface holds p* (the surface at the spawn point)
  skipped_hit,  // the exact line's first hit lies on the path from p* to the spawned ray's start: unreachable
  missed_hit,   // the tracer reports nothing although the spawned ray robustly meets the line's first hit
  false_hit,    // the line meets nothing, the tracer reports a triangle the spawned ray robustly misses
};
const char* to_string(SecondaryFinding f);

// What does not depend on the policy: the primary hit, the computed point, the normal,
// the secondary direction and the exact side's answer for the line from p*.
struct SecondaryLine {
  bool judged = false;  // the primary hit is valid, p* is on its closed triangle, w leaves the plane
  Ray primary;
  std::uint32_t triangle = 0;  // the Bvh::triangles index of the tracer's primary hit
  Vec3f p{0, 0, 0}, normal{0, 0, 0}, dir{0, 0, 0};
  std::optional<Vec3d> bound;               // the kernel's hit-point bound, if it claims one
  std::vector<std::uint32_t> candidates;    // Bvh::triangles indices the exact side looked at
  oracle::SecondaryTruth truth;
};

struct SecondarySample {
  bool spawned = false;      // the policy gave a ray (normal_bound needs the kernel's bound)
  bool origin_inside = false;
  bool invalid_hit = false;  // the secondary answer could not be a hit (judged as a miss)
  SecondaryFinding finding = SecondaryFinding::none;
  Ray secondary;
  std::optional<TraceResult> hit;  // the tracer's secondary answer (input triangle index)
  double seconds = 0.0;            // the tracer's time on the secondary ray
  // What is saved and replayed: the finding, else "origin_inside" when the origin is on
  // the wrong side, else "" (a correct answer).
  std::string verdict() const;
};

// The primary ray i of the effect (its own stream, "secondary_visibility").
Ray secondary_primary_ray(const Bvh& bvh, std::uint64_t seed, std::uint64_t i);

// `bvh_index[input triangle]` is its Bvh::triangles index. `hit` is the tracer's answer on
// `primary` (traced once per tracer and ray); the hemisphere direction comes from ray i's
// stream, or `w_override` (a replay's recorded direction).
SecondaryLine secondary_line(const Bvh& bvh, const std::vector<std::uint32_t>& bvh_index, const SceneTracer& tracer,
                             const Ray& primary, const std::optional<TraceResult>& hit,
                             const SecondaryDirection& dir_spec, std::uint64_t seed, std::uint64_t i,
                             const std::optional<Vec3f>& w_override = std::nullopt);

// The one judge of a secondary ray: spawned from `line` with `policy`, traced by `tracer`.
SecondarySample judge_spawn(const Bvh& bvh, const std::vector<std::uint32_t>& bvh_index, const SceneTracer& tracer,
                            const SecondaryLine& line, const SpawnPolicy& policy);

}  // namespace wtcheck
