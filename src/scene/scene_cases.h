// A failing scene ray as a replayable case: the ray, the triangles of the BVH leaves it
// reaches near the failure (the leaves holding any candidate that is not a robust miss,
// and the leaf of the reported hit), and a SceneRecord with those leaves' boxes and the
// scene bounds, so `wtcheck replay` can re-run both the kernel and the traversal.
#pragma once

#include <optional>

#include "bvh/bvh.h"
#include "geometry/case.h"
#include "scene/ray_oracle.h"

namespace wtcheck {

// `reported` is the Bvh::triangles index of the tracer's hit, if any. `record` carries
// the provenance (scene, effect, kernel, traversal, finding, ray index); its bounds and
// leaves are filled here.
Case scene_case(const Bvh& bvh, const Ray& ray, const RayAnalysis& a, std::optional<std::uint32_t> reported,
                SceneRecord record);

}  // namespace wtcheck
