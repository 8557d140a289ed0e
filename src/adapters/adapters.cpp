#include "adapters/adapters.h"

#include "adapters/cgal_aabb.h"
#ifdef WTCHECK_HAVE_BULLET
#include "adapters/bullet.h"
#endif
#ifdef WTCHECK_HAVE_OSG
#include "adapters/osg.h"
#endif
#ifdef WTCHECK_HAVE_THREEJS
#include "adapters/threejs.h"
#endif

namespace wtcheck {
namespace {

constexpr AdapterInfo kAdapters[] = {
    {"cgal_aabb", "CGAL AABB_tree (Epick), first_intersection", &make_cgal_aabb_tracer},
#ifdef WTCHECK_HAVE_BULLET
    {"bullet", "Bullet btBvhTriangleMeshShape through btCollisionWorld::rayTest", &make_bullet_tracer},
#endif
#ifdef WTCHECK_HAVE_OSG
    {"osg", "OpenSceneGraph LineSegmentIntersector over a kd-tree, float precision hint", &make_osg_tracer},
    {"osg_double", "OpenSceneGraph LineSegmentIntersector over a kd-tree, double precision hint", &make_osg_double_tracer},
#endif
#ifdef WTCHECK_HAVE_THREEJS
    {"threejs", "three.js Mesh raycast over three-mesh-bvh, through the process protocol", &make_threejs_tracer},
#endif
};

}  // namespace

std::span<const AdapterInfo> adapters() { return kAdapters; }

const AdapterInfo* find_adapter(std::string_view name) {
  for (const AdapterInfo& a : kAdapters)
    if (name == a.name) return &a;
  return nullptr;
}

}  // namespace wtcheck
