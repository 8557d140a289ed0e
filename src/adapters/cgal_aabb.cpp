// CGAL's AABB tree as a geometry-processing user would write it: Epick triangles built from
// the float vertices (exact in double), a Ray_3 from the float origin and direction (exact
// in double), `first_intersection` for the closest hit. CGAL returns the intersection as a
// constructed double point (or a segment when the ray lies in a triangle's plane); t is
// recovered from it as ((p - o) . d) / (d . d) in double and rounded to float. The ray's
// range is applied to that t: a hit counts when tnear < t < tfar (CGAL's ray starts at its
// origin and has no far end). The query ray starts at o + tnear d.
#include "adapters/cgal_aabb.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/version.h>

#include <iterator>
#include <vector>

namespace wtcheck {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Tri3 = K::Triangle_3;
using Iterator = std::vector<Tri3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(const Vec3f& v) { return K::Point_3(v[0], v[1], v[2]); }

class CgalAabbTracer final : public SceneTracer {
 public:
  explicit CgalAabbTracer(const IndexedMesh& mesh) {
    tris_.reserve(mesh.faces.size());
    for (const auto& f : mesh.faces)
      tris_.emplace_back(point(mesh.vertices[f[0]]), point(mesh.vertices[f[1]]), point(mesh.vertices[f[2]]));
    tree_.insert(tris_.begin(), tris_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  std::string kernel() const override { return "cgal_aabb"; }
  std::string traversal() const override { return kNativeTraversal; }
  bool counts_tests() const override { return false; }
  std::string library() const override { return std::string("CGAL ") + CGAL_VERSION_STR + " AABB_tree (Epick)"; }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats&, KernelStats&) const override {
    const K::Vector_3 d(ray.dir[0], ray.dir[1], ray.dir[2]);
    const auto hit = tree_.first_intersection(K::Ray_3(start(ray), d));
    if (!hit) return std::nullopt;
    return judged(ray, hit->first, hit->second);
  }
  // `all_intersections` over the same ray.
  bool all_hits(const Ray& ray, std::vector<TraceResult>& out) const override {
    out.clear();
    const K::Vector_3 d(ray.dir[0], ray.dir[1], ray.dir[2]);
    std::vector<Tree::Intersection_and_primitive_id<K::Ray_3>::Type> hits;
    tree_.all_intersections(K::Ray_3(start(ray), d), std::back_inserter(hits));
    for (const auto& h : hits)
      if (const auto r = judged(ray, h.first, h.second)) out.push_back(*r);
    return true;
  }

 private:
  // Where the query starts: o + tnear d, constructed in double (o itself when tnear is 0),
  // so that a surface behind tnear does not hide what lies beyond it.
  K::Point_3 start(const Ray& ray) const {
    return point(ray.org) + double(ray.tnear) * K::Vector_3(ray.dir[0], ray.dir[1], ray.dir[2]);
  }
  // The intersection as a hit: a point, or the segment of a ray in the triangle's plane
  // (its nearer end); t from it, in the ray's range.
  template <class Object>
  std::optional<TraceResult> judged(const Ray& ray, const Object& what, Iterator triangle) const {
    const K::Point_3 o = point(ray.org);
    const K::Vector_3 d(ray.dir[0], ray.dir[1], ray.dir[2]);
    K::Point_3 p;
    if (const K::Point_3* q = boost::get<K::Point_3>(&what)) {
      p = *q;
    } else if (const K::Segment_3* s = boost::get<K::Segment_3>(&what)) {
      p = (s->source() - o) * d < (s->target() - o) * d ? s->source() : s->target();
    } else {
      return std::nullopt;
    }
    const float t = float(((p - o) * d) / (d * d));
    if (!(t > ray.tnear && t < ray.tfar)) return std::nullopt;
    return TraceResult{t, std::uint32_t(triangle - tris_.begin())};
  }

  std::vector<Tri3> tris_;
  Tree tree_;
};

}  // namespace

std::unique_ptr<SceneTracer> make_cgal_aabb_tracer(const IndexedMesh& mesh) {
  return std::make_unique<CgalAabbTracer>(mesh);
}

}  // namespace wtcheck
