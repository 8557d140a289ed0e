#include "scene/ray_oracle.h"

#include <algorithm>
#include <cmath>

namespace wtcheck {
namespace {

// Every triangle that is not a robust miss has a perturbation inside the tolerance band
// (docs/band.md) that the ray meets. The band moves each sheared coordinate of a vertex v
// by at most (5 eps + 7 u)(|v_k - o_k| + |v_kz - o_kz|) + 2^-148 (1 + 2 |v_kz - o_kz|),
// eps = 2^-24, u = 2^-53, and shearing moves x and y only (with |Sx|, |Sy| <= 1), so the
// perturbed triangle lies in its float box widened by that much in world space. Below,
// every box is widened by m_k = 2^-20 (A_k + A) + 2^-120, where A_k is the box's largest
// |coordinate - o_k| and A the largest over the axes: three times the band's relative term
// and more than its floor. Each axis's slab test is then evaluated in double, with an
// error of a few units of 2^-52 |plane - o| / |d|, far below the widening, so the computed
// slab interval contains the exact t of every point of the band-widened box. Hence no
// triangle that is hit, or in band, is pruned.
bool widened_box_meets(const Aabb& b, const Ray& r, double t0, double t1) {
  double reach[3], far_reach = 0;
  for (int k = 0; k < 3; ++k) {
    reach[k] = std::max(std::fabs(double(b.lo[k]) - r.org[k]), std::fabs(double(b.hi[k]) - r.org[k]));
    far_reach = std::max(far_reach, reach[k]);
  }
  for (int k = 0; k < 3; ++k) {
    const double o = r.org[k], d = r.dir[k];
    const double m = 0x1p-20 * (reach[k] + far_reach) + 0x1p-120;
    const double lo = double(b.lo[k]) - m, hi = double(b.hi[k]) + m;
    if (d == 0.0) {
      if (o < lo || o > hi) return false;
      continue;
    }
    double a = (lo - o) / d, c = (hi - o) / d;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

void candidate_leaves(const Bvh& bvh, const Ray& ray, std::vector<std::uint32_t>& leaves) {
  leaves.clear();
  if (bvh.nodes.empty()) return;
  const double t0 = ray.tnear, t1 = ray.tfar;
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const std::uint32_t n = stack.back();
    stack.pop_back();
    const BvhNode& node = bvh.nodes[n];
    if (!widened_box_meets(node.box, ray, t0, t1)) continue;
    if (node.count > 0) {
      leaves.push_back(n);
    } else {
      stack.push_back(node.index + 1);
      stack.push_back(node.index);
    }
  }
  std::sort(leaves.begin(), leaves.end());
}

void analyze_ray(const Bvh& bvh, const Ray& ray, oracle::Stats& stats, RayAnalysis& out) {
  candidate_leaves(bvh, ray, out.leaves);
  out.triangles.clear();
  out.results.clear();
  out.closest_t.reset();
  for (std::uint32_t n : out.leaves) {
    const BvhNode& node = bvh.nodes[n];
    for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
      out.triangles.push_back(i);
      out.results.push_back(oracle::classify(ray, bvh.triangles[i], stats));
      const oracle::PairResult& r = out.results.back();
      // Rounding to nearest is monotone, so the least rounded t is the rounded least t.
      if (oracle::is_hit(r.category) && (!out.closest_t || r.t < *out.closest_t)) out.closest_t = r.t;
    }
  }
}

bool robust_hit(const oracle::PairResult& r, bool cull) {
  if (!oracle::is_hit(r.category)) return false;
  return cull ? r.facing > 0 && !r.in_band_cull : !r.in_band;
}

bool robust_miss(const oracle::PairResult& r, bool cull) {
  const bool hit = oracle::is_hit(r.category) && (!cull || r.facing > 0);
  return !hit && !(cull ? r.in_band_cull : r.in_band);
}

RayObligation obligation(const RayAnalysis& a, bool cull) {
  RayObligation o;
  o.must_miss = true;
  for (const oracle::PairResult& r : a.results) {
    if (robust_hit(r, cull)) o.must_hit = true;
    if (!robust_miss(r, cull)) o.must_miss = false;
  }
  return o;
}

bool acceptable_closest(const RayAnalysis& a, std::uint32_t tri, bool cull) {
  const auto it = std::find(a.triangles.begin(), a.triangles.end(), tri);
  if (it == a.triangles.end()) return false;
  const oracle::PairResult& j = a.results[std::size_t(it - a.triangles.begin())];
  if (robust_miss(j, cull)) return false;
  // Without an enclosure of the reported t, fall back to the exact t (hits only).
  const double j_lo = j.t_bounded ? j.t_lo : oracle::is_hit(j.category) ? double(j.t) : -INFINITY;
  for (const oracle::PairResult& r : a.results) {
    if (!robust_hit(r, cull)) continue;
    const double r_hi = r.t_bounded ? r.t_hi : double(r.t);
    if (r_hi < j_lo) return false;
  }
  return true;
}

std::optional<bool> inside_by_parity(const Bvh& bvh, const Vec3f& p, const Vec3f& dir, oracle::Stats& stats) {
  const Ray ray{p, dir, 0.0f, INFINITY};
  RayAnalysis a;
  analyze_ray(bvh, ray, stats, a);
  std::uint64_t crossings = 0;
  for (std::size_t i = 0; i < a.results.size(); ++i) {
    switch (a.results[i].category) {
      case oracle::Category::interior: ++crossings; break;
      case oracle::Category::outside: break;
      case oracle::Category::out_of_range:
        // Behind the point, or at it (t = 0 exactly: the point is on the surface).
        if (oracle::exact_plane_t(ray, bvh.triangles[a.triangles[i]]) == std::optional<std::string>("0"))
          return std::nullopt;
        break;
      default: return std::nullopt;  // edge, vertex, parallel, degenerate
    }
  }
  return crossings % 2 == 1;
}

}  // namespace wtcheck
