#include "scene/parity_effect.h"

#include <iterator>

namespace wtcheck {
namespace {

// Directions tried, in order, to decide the side of a point whose own ray is not in
// general position (fixed, so that a replay decides the same way).
constexpr float kSideDirections[][3] = {{0.6f, 0.48f, 0.64f},     {-0.36f, 0.8f, 0.48f}, {0.28f, -0.96f, 0.0f},
                                        {-0.48f, -0.36f, 0.8f},   {0.8f, 0.0f, -0.6f},   {0.0f, 0.6f, -0.8f},
                                        {-0.64f, 0.48f, -0.6f},   {0.352f, 0.936f, 0.0f}};

}  // namespace

ParityVerdict judge_parity(const Bvh& bvh, const Ray& ray, const RayAnalysis& a, std::span<const std::uint32_t> hits,
                           oracle::Stats& stats) {
  ParityVerdict v;
  v.hits = hits.size();
  // A depth decision that may flip inside the band: the point is (nearly) on the surface.
  bool general = true;
  std::uint64_t crossings = 0;
  for (const oracle::PairResult& r : a.results) {
    if (!robust_miss(r, false) && !r.range_robust) return v;
    if (r.category == oracle::Category::interior) ++crossings;
    else if (oracle::is_hit(r.category) || r.category == oracle::Category::parallel ||
             r.category == oracle::Category::degenerate)
      general = false;
  }
  std::optional<bool> inside;
  if (general) {
    v.crossings = crossings;
    inside = crossings % 2 == 1;
  }
  for (std::size_t d = 0; !inside && d < std::size(kSideDirections); ++d)
    inside = inside_by_parity(bvh, ray.org, Vec3f(kSideDirections[d][0], kSideDirections[d][1], kSideDirections[d][2]),
                              stats);
  if (!inside) return v;
  v.judged = true;
  v.inside = *inside;
  v.parity_error = (v.hits % 2 == 1) != v.inside;
  if (v.crossings) {
    v.extra = v.hits > *v.crossings;
    v.missing = v.hits < *v.crossings;
  }
  return v;
}

}  // namespace wtcheck
