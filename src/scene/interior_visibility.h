// The `interior_visibility` effect: rays from a point inside a closed mesh in uniformly
// random directions; every ray must hit, and a miss is a leak (the paper's Table 2
// false negatives). Ray i comes from its own RNG, so counts do not depend on threads.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "bvh/bvh.h"
#include "bvh/traversal.h"
#include "kernels/registry.h"
#include "scene/scene_results.h"

namespace wtcheck {

struct VisibilityConfig {
  Vec3f origin;
  std::uint64_t rays = 0;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::vector<std::pair<const KernelInfo*, TraversalKind>> configs;
};

// Rows in the order of `configs` (scene and effect names left for the caller).
std::vector<SceneRow> run_interior_visibility(const Bvh& bvh, const VisibilityConfig& cfg);

}  // namespace wtcheck
