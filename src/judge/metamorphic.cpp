#include "judge/metamorphic.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace wtcheck {
namespace {

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

Vec3f relabel(const Vec3f& v) { return Vec3f(v[2], v[0], v[1]); }

// Whether any triangle's answer changed, and whether one whose pair is outside the band did.
struct Diff {
  bool any = false, outside = false;
};

// `differs(i)` for every triangle i; most cases have no difference, and the band is read
// only when there is one.
template <class Differs>
Diff compare(std::size_t n, std::span<const char> in_band, Differs differs) {
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) any |= differs(i);
  if (!any) return {};
  Diff d{true, false};
  for (std::size_t i = 0; i < n; ++i) d.outside |= differs(i) && in_band[i] == 0;
  return d;
}

}  // namespace

std::string_view to_string(Relation r) {
  constexpr std::string_view names[kRelationCount] = {"cyclic", "winding", "scale", "relabel"};
  return names[int(r)];
}

void MetamorphicChecker::start(const Case& c, const TriangleColumns& columns) {
  case_ = &c;
  // The same transformations of the columns: vertex v of the copy is vertex from[v].
  columns_ = columns;
  cyclic_columns_ = columns.with_vertices(1, 2, 0);
  winding_columns_ = columns.with_vertices(0, 2, 1);
  relabel_columns_ = columns.with_axes(2, 0, 1);
  const std::size_t n = c.triangles.size();
  cyclic_.resize(n);
  winding_.resize(n);
  relabel_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Triangle& t = c.triangles[i];
    // Cyclic permutation of every triangle's vertices.
    cyclic_[i] = Triangle{{t[1], t[2], t[0]}};
    // Reversed winding (two-sided kernels only).
    winding_[i] = Triangle{{t[0], t[2], t[1]}};
    // Axes relabelled x -> y -> z (an even permutation: windings are kept).
    relabel_[i] = Triangle{{relabel(t[0]), relabel(t[1]), relabel(t[2])}};
  }
  relabel_ray_ = c.ray;
  relabel_ray_.org = relabel(c.ray.org);
  relabel_ray_.dir = relabel(c.ray.dir);
  // Direction scaled by a power of two, when the scaled direction is exact.
  scaled_ray_.reset();
  for (const float s : {2.0f, 0.5f}) {
    Ray r = c.ray;
    r.dir = s * c.ray.dir;
    bool exact = true;
    for (int k = 0; k < 3; ++k) exact = exact && std::isfinite(r.dir[k]) && r.dir[k] / s == c.ray.dir[k];
    // The range scales too: t' = t / s covers the same segment.
    r.tnear = c.ray.tnear / s;
    r.tfar = c.ray.tfar / s;
    exact = exact && r.tnear * s == c.ray.tnear && (std::isinf(c.ray.tfar) || r.tfar * s == c.ray.tfar);
    if (!exact) continue;
    scaled_ray_ = r;
    scale_ = s;
    break;
  }
}

MetamorphicResult MetamorphicChecker::check_relations(const KernelInfo& kernel,
                                                      std::span<const std::optional<KernelHit>> hits,
                                                      std::span<const char> in_band) {
  const Case& c = *case_;
  const std::size_t n = c.triangles.size();
  MetamorphicResult res;
  auto record = [&](Relation rel, const Diff& d) {
    if (d.any) res.violated |= 1u << int(rel);
    if (d.outside) res.outside_band |= 1u << int(rel);
  };
  out_.resize(n);
  KernelStats stats;
  auto run = [&](const Ray& ray, const std::vector<Triangle>& tris, const TriangleColumns& columns) {
    kernel.impl->intersect_batch(ray, {tris, &columns}, out_, stats);
  };

  // The decisions alone.
  const auto decisions = [&](std::size_t i) { return hits[i].has_value() != out_[i].has_value(); };
  run(c.ray, cyclic_, cyclic_columns_);
  record(Relation::cyclic, compare(n, in_band, decisions));

  if (!kernel.culls_backfaces) {
    run(c.ray, winding_, winding_columns_);
    record(Relation::winding, compare(n, in_band, decisions));
  }

  if (scaled_ray_) {
    const float s = scale_;
    kernel.impl->intersect_batch(*scaled_ray_, {c.triangles, &columns_}, out_, stats);
    record(Relation::scale, compare(n, in_band, [&](std::size_t i) {
             if (decisions(i)) return true;
             if (!hits[i] || !std::isfinite(hits[i]->t) || !std::isfinite(out_[i]->t)) return false;
             return !same_bits(out_[i]->t * s, hits[i]->t) || out_[i]->t * s / s != out_[i]->t;
           }));
  }

  run(relabel_ray_, relabel_, relabel_columns_);
  record(Relation::relabel, compare(n, in_band, [&](std::size_t i) {
           if (decisions(i)) return true;
           if (!hits[i]) return false;
           return !same_bits(hits[i]->t, out_[i]->t) || !same_bits(hits[i]->u, out_[i]->u) ||
                  !same_bits(hits[i]->v, out_[i]->v);
         }));
  return res;
}

}  // namespace wtcheck
