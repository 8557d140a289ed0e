// OpenSceneGraph as a visualisation user writes picking: the mesh in an osg::Geometry
// (float Vec3Array vertices, DrawElementsUInt triangles), a kd-tree built over it by
// osg::KdTreeBuilder (what osgDB does for loaded models), and an
// osgUtil::LineSegmentIntersector through an osgUtil::IntersectionVisitor per ray, with the
// float or the double precision hint.
//
// OSG's query is a segment from `o + tnear dir` to `o + L dir`, computed in osg::Vec3d
// (double), as its users do, with L the ray's tfar when finite and otherwise twice the
// distance from the origin to the farthest corner of the mesh's bounding box over |dir|. The
// first intersection (OSG sorts them by ratio) gives the triangle (`primitiveIndex`) and
// t = tnear + ratio (L - tnear), rounded to float; a hit counts when tnear < t < tfar. All hits are every
// intersection the intersector collected. Each call builds its own
// intersector and visitor; the scene graph and its kd-tree are only read.
#include "adapters/osg.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/KdTree>
#include <osg/Version>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include <algorithm>
#include <cmath>

namespace wtcheck {
namespace {

class OsgTracer final : public SceneTracer {
 public:
  OsgTracer(const IndexedMesh& mesh, bool use_double) : double_(use_double) {
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    for (const Vec3f& p : mesh.vertices) v->push_back(osg::Vec3(p[0], p[1], p[2]));
    osg::ref_ptr<osg::DrawElementsUInt> tris = new osg::DrawElementsUInt(GL_TRIANGLES);
    for (const auto& f : mesh.faces)
      for (std::uint32_t i : f) tris->push_back(i);
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setVertexArray(v.get());
    g->addPrimitiveSet(tris.get());
    geode_ = new osg::Geode;
    geode_->addDrawable(g.get());
    osg::ref_ptr<osg::KdTreeBuilder> kd = new osg::KdTreeBuilder;
    geode_->accept(*kd);
    lo_ = hi_ = mesh.vertices.empty() ? Vec3f() : mesh.vertices[0];
    for (const Vec3f& p : mesh.vertices)
      for (int k = 0; k < 3; ++k) lo_[k] = std::min(lo_[k], p[k]), hi_[k] = std::max(hi_[k], p[k]);
  }
  std::string kernel() const override { return double_ ? "osg_double" : "osg"; }
  std::string traversal() const override { return kNativeTraversal; }
  bool counts_tests() const override { return false; }
  std::string library() const override {
    return std::string("OpenSceneGraph ") + osgGetVersion() + " LineSegmentIntersector (kd-tree, " +
           (double_ ? "USE_DOUBLE_CALCULATIONS)" : "USE_FLOAT_CALCULATIONS)");
  }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats&, KernelStats&) const override {
    double length;
    const auto line = intersect(ray, length);
    if (!line->containsIntersections()) return std::nullopt;
    const osgUtil::LineSegmentIntersector::Intersection& first = line->getFirstIntersection();
    const float t = float(double(ray.tnear) + first.ratio * (length - double(ray.tnear)));
    if (!(t > ray.tnear && t < ray.tfar)) return std::nullopt;
    return TraceResult{t, first.primitiveIndex};
  }
  // Every intersection the intersector collected (it keeps them all, sorted by ratio).
  bool all_hits(const Ray& ray, std::vector<TraceResult>& out) const override {
    out.clear();
    double length;
    const auto line = intersect(ray, length);
    for (const auto& hit : line->getIntersections()) {
      const float t = float(double(ray.tnear) + hit.ratio * (length - double(ray.tnear)));
      if (t > ray.tnear && t < ray.tfar) out.push_back(TraceResult{t, hit.primitiveIndex});
    }
    return true;
  }

 private:
  // The segment query of one ray; `length` receives L.
  osg::ref_ptr<osgUtil::LineSegmentIntersector> intersect(const Ray& ray, double& length) const {
    const osg::Vec3d org(ray.org[0], ray.org[1], ray.org[2]), dir(ray.dir[0], ray.dir[1], ray.dir[2]);
    length = std::isfinite(ray.tfar) ? double(ray.tfar) : reach(ray);
    // From o + tnear d, so that a surface behind tnear does not hide what lies beyond it.
    const double near = ray.tnear;
    osg::ref_ptr<osgUtil::LineSegmentIntersector> line =
        new osgUtil::LineSegmentIntersector(org + dir * near, org + dir * length);
    line->setPrecisionHint(double_ ? osgUtil::Intersector::USE_DOUBLE_CALCULATIONS
                                   : osgUtil::Intersector::USE_FLOAT_CALCULATIONS);
    osgUtil::IntersectionVisitor visitor(line.get());
    geode_->accept(visitor);
    return line;
  }
  // Twice the distance from the origin to the farthest box corner, over |dir|, in double.
  double reach(const Ray& ray) const {
    double d2 = 0, l2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double e = std::max(std::fabs(double(lo_[k]) - ray.org[k]), std::fabs(double(hi_[k]) - ray.org[k]));
      d2 += e * e;
      l2 += double(ray.dir[k]) * ray.dir[k];
    }
    return 2 * std::sqrt(d2 / l2);
  }

  bool double_;
  osg::ref_ptr<osg::Geode> geode_;
  Vec3f lo_, hi_;
};

}  // namespace

std::unique_ptr<SceneTracer> make_osg_tracer(const IndexedMesh& mesh) { return std::make_unique<OsgTracer>(mesh, false); }
std::unique_ptr<SceneTracer> make_osg_double_tracer(const IndexedMesh& mesh) {
  return std::make_unique<OsgTracer>(mesh, true);
}

}  // namespace wtcheck
