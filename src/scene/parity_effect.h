// The hit_parity effect (docs/scenes.md): rays from random points inside and outside a
// closed mesh, each tracer asked for every hit in (tnear, tfar). For a closed mesh the
// number of crossings from a point to infinity is odd exactly when the point is inside,
// so a tracer that reports every crossing once has a hit count of that parity. A
// crossing counted twice (two triangles at a shared edge) or lost flips it. A
// silhouette, where the ray touches the surface without crossing it, must count 0 or 2.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "bvh/bvh.h"
#include "scene/ray_oracle.h"

namespace wtcheck {

struct ParityVerdict {
  // False when the point is within the tolerance band of the surface (some candidate's
  // depth decision may flip) or its side cannot be decided: nothing is counted.
  bool judged = false;
  bool inside = false;
  // The exact number of crossings, when the ray is in general position (every candidate
  // it meets, it meets in a triangle's interior).
  std::optional<std::uint64_t> crossings;
  std::uint64_t hits = 0;
  bool parity_error = false;  // the hit count's parity is not the point's side
  bool extra = false;         // more hits than exact crossings
  bool missing = false;       // fewer
};

// The one judge of a hit_parity ray: `a` is the oracle's analysis of `ray` on `bvh`,
// `hits` the Bvh::triangles indices of the tracer's valid hits (one entry per reported
// hit, repeats included).
ParityVerdict judge_parity(const Bvh& bvh, const Ray& ray, const RayAnalysis& a, std::span<const std::uint32_t> hits,
                           oracle::Stats& stats);

}  // namespace wtcheck
