// `cgal_aabb`: CGAL's AABB_tree over the mesh's triangles (Epick: exact predicates, double
// constructions), queried with `first_intersection` (closest) and `all_intersections`.
#pragma once

#include <memory>

#include "geometry/indexed_mesh.h"
#include "scene/tracer.h"

namespace wtcheck {

std::unique_ptr<SceneTracer> make_cgal_aabb_tracer(const IndexedMesh& mesh);

}  // namespace wtcheck
