// Closest-hit traversals of a Bvh, each usable with every registered kernel (the
// kernel is called through its prepared-ray interface; it never sees the BVH):
//  - standard: slab test with a precomputed reciprocal direction;
//  - conservative: Woop et al. 2013, Section 3.3 and Appendix B: the origin moved by the
//    per-ray error bound of the scene box, towards the near and away from the far planes,
//    and reciprocals rounded down (near) and up (far) by two ulps;
//  - ize: far slab distances scaled by 1 + 2 gamma(3) (Ize, "Robust BVH Ray Traversal",
//    JCGT 2013, as pbrt does).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "bvh/bvh.h"
#include "geometry/case.h"
#include "geometry/ray.h"
#include "kernels/kernel.h"

namespace wtcheck {

enum class TraversalKind { standard, conservative, ize };
inline constexpr TraversalKind kTraversals[] = {TraversalKind::standard, TraversalKind::conservative,
                                                TraversalKind::ize};
std::string_view to_string(TraversalKind t);
std::optional<TraversalKind> traversal_from_string(std::string_view s);

struct TraversalStats {
  std::uint64_t box_tests = 0;
  std::uint64_t triangle_tests = 0;
};

struct SceneHit {
  std::uint32_t triangle = 0;  // index into Bvh::triangles
  KernelHit hit;
};

std::optional<SceneHit> trace(const Bvh& bvh, const Ray& ray, const Kernel& kernel, TraversalKind kind,
                              KernelStats& kstats, TraversalStats& tstats);

// Every hit in the ray's (tnear, tfar): the same traversal with tfar never shrunk, each
// hit appended to `out` (which is cleared first) in the order the leaves are reached.
void trace_all(const Bvh& bvh, const Ray& ray, const Kernel& kernel, TraversalKind kind, std::vector<SceneHit>& out,
               KernelStats& kstats, TraversalStats& tstats);

// One box test of a traversal, with the per-ray terms it would use in `scene_bounds`
// (the verifier checks Appendix B's claim with it, box by box).
bool box_passes(TraversalKind kind, const Ray& ray, const Aabb& scene_bounds, const Aabb& box, float tfar);

// Replays a traversal over the leaves saved in a case (geometry/case.h): every leaf
// whose box passes `kind`'s slab test, with the error terms of `scene_bounds`, has its
// triangles tested; the closest hit, as an index into `triangles`.
std::optional<SceneHit> trace_leaves(std::span<const CaseLeaf> leaves, std::span<const Triangle> triangles,
                                     const Aabb& scene_bounds, const Ray& ray, const Kernel& kernel,
                                     TraversalKind kind, KernelStats& kstats, TraversalStats& tstats);

}  // namespace wtcheck
