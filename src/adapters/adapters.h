// Adapters for ray casters that real products use, each a SceneTracer over a scene's
// indexed mesh, named as a scene kernel (its rows are NAME+native) and compiled in when its
// package is found: `cgal_aabb` (CGAL's AABB_tree with the Epick kernel, as a
// geometry-processing user writes it), `bullet` (Bullet Physics, libbullet-dev), `osg` and
// `osg_double` (OpenSceneGraph's LineSegmentIntersector, libopenscenegraph-dev). docs/peers.md says what each library promises and how
// our float ray is mapped to its API.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "geometry/indexed_mesh.h"
#include "scene/tracer.h"

namespace wtcheck {

struct AdapterInfo {
  const char* name;
  const char* description;
  std::unique_ptr<SceneTracer> (*make)(const IndexedMesh& mesh);  // the mesh must outlive the tracer
};

// The adapters this build has, in a fixed order.
std::span<const AdapterInfo> adapters();
const AdapterInfo* find_adapter(std::string_view name);

}  // namespace wtcheck
