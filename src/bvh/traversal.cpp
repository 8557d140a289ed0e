#include "bvh/traversal.h"

#include <cmath>
#include <utility>
#include <vector>

#include "geometry/shear_axes.h"

namespace wtcheck {
namespace {

// Slab distances of a box: tnear = max over axes of (near plane - o) * rn, tfar = min of
// (far plane - of) * rf, each with its own origin and reciprocal per axis. fmax and fmin
// ignore the NaN of 0 * inf (an origin on a slab plane of an axis-parallel ray).
struct SlabRay {
  float org_near[3], org_far[3];
  float rdir_near[3], rdir_far[3];
  int near_is_hi[3];  // the near plane of axis k is the box's upper plane (dir[k] < 0)
  float tnear, tfar_scale;
};

// The entry distance of the box, or +inf when the box is missed.
inline float slab_entry(const SlabRay& s, const Aabb& b, float tfar) {
  float t0 = s.tnear, t1 = tfar;
  for (int k = 0; k < 3; ++k) {
    const float pn = s.near_is_hi[k] ? b.hi[k] : b.lo[k];
    const float pf = s.near_is_hi[k] ? b.lo[k] : b.hi[k];
    // As fmax and fmin (a NaN operand loses), without the library calls.
    const float a = (pn - s.org_near[k]) * s.rdir_near[k];
    const float b = (pf - s.org_far[k]) * s.rdir_far[k] * s.tfar_scale;
    t0 = a > t0 ? a : t0;
    t1 = b < t1 ? b : t1;
  }
  return t0 <= t1 ? t0 : INFINITY;
}

bool slab_hit(const SlabRay& s, const Aabb& b, float tfar) { return slab_entry(s, b, tfar) != INFINITY || (s.tnear == INFINITY); }

SlabRay standard_slabs(const Ray& r) {
  SlabRay s;
  for (int k = 0; k < 3; ++k) {
    const float rd = 1.0f / r.dir[k];
    s.org_near[k] = s.org_far[k] = r.org[k];
    s.rdir_near[k] = s.rdir_far[k] = rd;
    s.near_is_hi[k] = r.dir[k] < 0.0f;
  }
  s.tnear = r.tnear;
  s.tfar_scale = 1.0f;
  return s;
}

// Ize: 1 + 2 gamma(3), gamma(n) = n eps / (1 - n eps), eps = 2^-24, rounded up.
SlabRay ize_slabs(const Ray& r) {
  SlabRay s = standard_slabs(r);
  const double g3 = 3 * 0x1p-24 / (1 - 3 * 0x1p-24);
  s.tfar_scale = std::nextafter(float(1 + 2 * g3), 2.0f);
  return s;
}

// Appendix B: conservative origins and reciprocals from the scene bounds.
SlabRay conservative_slabs(const Ray& r, const Aabb& scene) {
  constexpr float p = 1.0f + 0x1p-23f, m = 1.0f - 0x1p-23f;
  auto up = [](float a) { return a > 0.0f ? a * p : a * m; };
  auto dn = [](float a) { return a > 0.0f ? a * m : a * p; };
  auto Up = [](float a) { return a * p; };  // for non-negative a
  auto Dn = [](float a) { return a * m; };
  const float eps = 5.0f * 0x1p-24f;
  const ShearAxes ax = shear_axes(r.dir);
  const int kx = ax.kx, ky = ax.ky, kz = ax.kz;
  float lower[3], upper[3];
  for (int k = 0; k < 3; ++k) {
    lower[k] = Dn(std::fabs(r.org[k] - scene.lo[k]));
    upper[k] = Up(std::fabs(r.org[k] - scene.hi[k]));
  }
  const float max_z = std::fmax(lower[kz], upper[kz]);
  // Error bounds per Section 3.3 for the shear axes, rounded up.
  const float err_near_x = Up(lower[kx] + max_z), err_near_y = Up(lower[ky] + max_z);
  const float err_far_x = Up(upper[kx] + max_z), err_far_y = Up(upper[ky] + max_z);
  float org_near_x = up(r.org[kx] + Up(eps * err_near_x));
  float org_near_y = up(r.org[ky] + Up(eps * err_near_y));
  float org_far_x = dn(r.org[kx] - Up(eps * err_far_x));
  float org_far_y = dn(r.org[ky] - Up(eps * err_far_y));
  if (r.dir[kx] < 0.0f) std::swap(org_near_x, org_far_x);
  if (r.dir[ky] < 0.0f) std::swap(org_near_y, org_far_y);
  SlabRay s;
  s.org_near[kx] = org_near_x;
  s.org_near[ky] = org_near_y;
  s.org_near[kz] = r.org[kz];
  s.org_far[kx] = org_far_x;
  s.org_far[ky] = org_far_y;
  s.org_far[kz] = r.org[kz];
  // Reciprocals one extra ulp each way, to also round the subtraction in the loop.
  for (int k = 0; k < 3; ++k) {
    const float rd = 1.0f / r.dir[k];
    s.rdir_near[k] = Dn(Dn(rd));
    s.rdir_far[k] = Up(Up(rd));
    s.near_is_hi[k] = r.dir[k] < 0.0f;
  }
  s.tnear = r.tnear;
  s.tfar_scale = 1.0f;
  return s;
}

}  // namespace

std::string_view to_string(TraversalKind t) {
  switch (t) {
    case TraversalKind::standard: return "standard";
    case TraversalKind::conservative: return "conservative";
    case TraversalKind::ize: return "ize";
  }
  return "standard";
}

std::optional<TraversalKind> traversal_from_string(std::string_view s) {
  for (TraversalKind t : kTraversals)
    if (to_string(t) == s) return t;
  return std::nullopt;
}

namespace {

SlabRay slabs_for(TraversalKind kind, const Ray& ray, const Aabb& scene) {
  return kind == TraversalKind::conservative ? conservative_slabs(ray, scene)
         : kind == TraversalKind::ize        ? ize_slabs(ray)
                                             : standard_slabs(ray);
}

}  // namespace

bool box_passes(TraversalKind kind, const Ray& ray, const Aabb& scene_bounds, const Aabb& box, float tfar) {
  return slab_hit(slabs_for(kind, ray, scene_bounds), box, tfar);
}

std::optional<SceneHit> trace_leaves(std::span<const CaseLeaf> leaves, std::span<const Triangle> triangles,
                                     const Aabb& scene_bounds, const Ray& ray, const Kernel& kernel,
                                     TraversalKind kind, KernelStats& kstats, TraversalStats& tstats) {
  const SlabRay s = slabs_for(kind, ray, scene_bounds);
  PreparedRay pr;
  kernel.prepare(ray, pr);
  float tfar = ray.tfar;
  std::optional<SceneHit> best;
  for (const CaseLeaf& leaf : leaves) {
    ++tstats.box_tests;
    Aabb box;
    box.lo = leaf.lo;
    box.hi = leaf.hi;
    if (!slab_hit(s, box, tfar)) continue;
    for (std::uint32_t i = leaf.first; i < leaf.first + leaf.count && i < triangles.size(); ++i) {
      ++tstats.triangle_tests;
      const auto h = kernel.test(pr, triangles[i], kstats);
      if (h && h->t < tfar) {
        tfar = h->t;
        kernel.set_tfar(pr, tfar);
        best = SceneHit{i, *h};
      }
    }
  }
  return best;
}

std::optional<SceneHit> trace(const Bvh& bvh, const Ray& ray, const Kernel& kernel, TraversalKind kind,
                              KernelStats& kstats, TraversalStats& tstats) {
  if (bvh.nodes.empty() || bvh.triangles.empty()) return std::nullopt;
  const SlabRay s = slabs_for(kind, ray, bvh.bounds());
  PreparedRay pr;
  kernel.prepare(ray, pr);
  float tfar = ray.tfar;
  std::optional<SceneHit> best;
  // Nodes to visit with the entry distance their box test gave; a node whose entry lies
  // beyond a hit found since is skipped: exactly what testing its box again would decide.
  struct Pending {
    std::uint32_t node;
    float entry;
  };
  thread_local std::vector<Pending> stack;
  stack.clear();
  ++tstats.box_tests;
  const float root = slab_entry(s, bvh.nodes[0].box, tfar);
  if (root == INFINITY) return std::nullopt;
  stack.push_back({0, root});
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    if (p.entry > tfar) continue;
    const BvhNode& node = bvh.nodes[p.node];
    if (node.count > 0) {
      for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
        ++tstats.triangle_tests;
        const auto h = kernel.test(pr, bvh.triangles[i], kstats);
        if (h && h->t < tfar) {
          tfar = h->t;
          kernel.set_tfar(pr, tfar);
          best = SceneHit{i, *h};
        }
      }
      continue;
    }
    // Both children; the nearer is visited first (pushed last), so that its hits shrink
    // tfar before the farther one is reached.
    tstats.box_tests += 2;
    const std::uint32_t l = node.index, r = node.index + 1;
    const float el = slab_entry(s, bvh.nodes[l].box, tfar);
    const float er = slab_entry(s, bvh.nodes[r].box, tfar);
    if (el != INFINITY && er != INFINITY) {
      const bool left_first = el <= er;
      stack.push_back(left_first ? Pending{r, er} : Pending{l, el});
      stack.push_back(left_first ? Pending{l, el} : Pending{r, er});
    } else if (el != INFINITY) {
      stack.push_back({l, el});
    } else if (er != INFINITY) {
      stack.push_back({r, er});
    }
  }
  return best;
}

void trace_all(const Bvh& bvh, const Ray& ray, const Kernel& kernel, TraversalKind kind, std::vector<SceneHit>& out,
               KernelStats& kstats, TraversalStats& tstats) {
  out.clear();
  if (bvh.nodes.empty() || bvh.triangles.empty()) return;
  const SlabRay s = slabs_for(kind, ray, bvh.bounds());
  PreparedRay pr;
  kernel.prepare(ray, pr);
  thread_local std::vector<std::uint32_t> stack;
  stack.clear();
  ++tstats.box_tests;
  if (slab_entry(s, bvh.nodes[0].box, ray.tfar) == INFINITY) return;
  stack.push_back(0);
  while (!stack.empty()) {
    const BvhNode& node = bvh.nodes[stack.back()];
    stack.pop_back();
    if (node.count > 0) {
      for (std::uint32_t i = node.index; i < node.index + node.count; ++i) {
        ++tstats.triangle_tests;
        if (const auto h = kernel.test(pr, bvh.triangles[i], kstats)) out.push_back(SceneHit{i, *h});
      }
      continue;
    }
    tstats.box_tests += 2;
    for (const std::uint32_t c : {node.index, node.index + 1})
      if (slab_entry(s, bvh.nodes[c].box, ray.tfar) != INFINITY) stack.push_back(c);
  }
}

}  // namespace wtcheck
