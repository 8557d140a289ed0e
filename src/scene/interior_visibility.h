// The `interior_visibility` effect: rays from a point inside a closed mesh in uniformly
// random directions; every ray must hit, and a miss is a leak (the paper's Table 2
// false negatives). Ray i comes from its own RNG, so counts do not depend on threads.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene_results.h"
#include "scene/tracer.h"

namespace wtcheck {

struct VisibilityConfig {
  Vec3f origin;
  std::uint64_t rays = 0;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::vector<const SceneTracer*> tracers;
};

// Rows in the order of `tracers` (the scene name is left for the caller).
std::vector<SceneRow> run_interior_visibility(const VisibilityConfig& cfg);

}  // namespace wtcheck
