// The exact answer for one ray against a whole BVH scene: the BVH is pruned with boxes
// widened by more than the tolerance band and every rounding of a double slab test (so
// no triangle the ray meets, or that is in band, is pruned), and every remaining
// triangle is classified by the exact oracle.
// Nothing here is a float kernel or a float traversal: this is the truth side.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "bvh/bvh.h"
#include "oracle/oracle.h"

namespace wtcheck {

// Leaves (node indices) whose widened boxes the ray's (tnear, tfar) segment may meet.
// Every triangle the exact ray meets in (tnear, tfar), and every triangle in band, is in
// one of them.
void candidate_leaves(const Bvh& bvh, const Ray& ray, std::vector<std::uint32_t>& leaves);

struct RayAnalysis {
  std::vector<std::uint32_t> leaves;         // from candidate_leaves
  std::vector<std::uint32_t> triangles;      // Bvh::triangles indices of the candidates
  std::vector<oracle::PairResult> results;   // the oracle on each candidate
  // The exact closest hit's t rounded to float, when any candidate is hit.
  std::optional<float> closest_t;
};

void analyze_ray(const Bvh& bvh, const Ray& ray, oracle::Stats& stats, RayAnalysis& out);

// Robustness of one pair for a kernel that culls back faces or not (docs/verdicts.md):
// a robust hit is hit for every vertex perturbation inside the band, a robust miss for none.
bool robust_hit(const oracle::PairResult& r, bool cull);
bool robust_miss(const oracle::PairResult& r, bool cull);

// The answer for "what must a kernel report", from an analysis:
//  must_hit: some candidate is a robust hit; must_miss: every candidate is a robust miss.
struct RayObligation {
  bool must_hit = false, must_miss = false;
};
RayObligation obligation(const RayAnalysis& a, bool cull);

// Whether a reported closest hit on Bvh triangle `tri` is acceptable: the triangle is not
// a robust miss, and no robustly hit candidate lies before it beyond both t enclosures
// (docs/scenes.md). A triangle outside the candidates is never acceptable.
bool acceptable_closest(const RayAnalysis& a, std::uint32_t tri, bool cull);

// Strict interior of a closed mesh by exact ray parity: the number of triangles crossed
// through their interiors from `p` along `dir`; nullopt when the ray meets an edge, a
// vertex, a parallel or degenerate triangle (the caller tries another direction).
std::optional<bool> inside_by_parity(const Bvh& bvh, const Vec3f& p, const Vec3f& dir, oracle::Stats& stats);

}  // namespace wtcheck
